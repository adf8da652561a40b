// Sample statistics and the number formats of the experiments' tables and
// JSON (host only).
#ifndef TURF_EVAL_STATS_HPP
#define TURF_EVAL_STATS_HPP

#include <limits>
#include <string>
#include <vector>

#include "host/json.hpp"

namespace turf {
namespace eval {

using host::Json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A sample; NaN where a statistic is undefined (mean of none, sd of one).
struct Stat {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  int n() const { return static_cast<int>(v.size()); }
  double mean() const;
  double sd() const;  // sample standard deviation (n - 1)
  double rms() const;
  // The p-quantile, 0 <= p <= 1: linear between the sorted values (at
  // (n - 1) p; p 0.5 the median), NaN for none.
  double quantile(double p) const;
};

// A measurement for JSON: rounded to 1e-4 (the tables' resolution), null
// when not finite, written as number() writes it.
Json num(double x);
// A number for JSON as it is, written as an integer when it is whole (so a
// distance of 100 mm reads 100, not 100.0).
Json number(double x);
// {"n","mean","sd"}.
Json stat_json(const Stat& s);
// x with `decimals` decimals, "-" when not finite, no "-0".
std::string fmt(double x, int decimals);
// 100 a / b with `decimals` decimals and "%", "-" when b is 0.
std::string percent(int a, int b, int decimals = 0);
// a / b for JSON, null when b is 0.
Json share(int a, int b);
// "met" or "**missed**", for a goal's cell in a table.
std::string goal(bool met);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_STATS_HPP
