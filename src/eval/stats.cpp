#include "eval/stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace turf {
namespace eval {

double Stat::mean() const {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? kNaN : s / static_cast<double>(v.size());
}

double Stat::sd() const {
  if (v.size() < 2) return kNaN;
  const double m = mean();
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double Stat::rms() const {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? kNaN : std::sqrt(s / static_cast<double>(v.size()));
}

double Stat::quantile(double p) const {
  if (v.empty()) return kNaN;
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  const double at = p * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(at));
  if (below + 1 >= sorted.size()) return sorted.back();
  return sorted[below] + (at - static_cast<double>(below)) * (sorted[below + 1] - sorted[below]);
}

Json num(double x) { return std::isfinite(x) ? number(std::round(x * 1e4) / 1e4) : Json(); }

Json number(double x) {
  return x == std::floor(x) && std::fabs(x) < 9007199254740992.0 ? Json(static_cast<long long>(x)) : Json(x);
}

Json stat_json(const Stat& s) { return Json{{"n", s.n()}, {"mean", num(s.mean())}, {"sd", num(s.sd())}}; }

std::string fmt(double x, int decimals) {
  if (!std::isfinite(x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s = s.substr(1);  // "-0.00" -> "0.00"
  return s;
}

std::string percent(int a, int b, int decimals) { return b == 0 ? "-" : fmt(100.0 * a / b, decimals) + "%"; }

Json share(int a, int b) { return b > 0 ? num(static_cast<double>(a) / b) : Json(); }

std::string goal(bool met) { return met ? "met" : "**missed**"; }

}  // namespace eval
}  // namespace turf
