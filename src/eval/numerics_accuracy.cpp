#include "eval/numerics_accuracy.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "reference/numerics_grid.hpp"
#include "reference/text.hpp"
#include "turf/numerics.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace eval {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kQ30 = 1073741824.0;

double radians(Angle a) { return static_cast<double>(a.bam) * (2.0 * kPi / 4294967296.0); }

// Keeps the largest error and where it happened.
struct Worst {
  double value = 0.0;
  std::string at;
  std::uint64_t points = 0;
  std::uint64_t mismatches = 0;
  template <class Describe>
  void see(double error, Describe describe) {
    ++points;
    if (error > value) {
      value = error;
      at = describe();
    }
  }
  // An exact function's point: right or a mismatch.
  template <class Describe>
  void see_exact(bool exact, Describe describe) {
    if (!exact) ++mismatches;
    see(exact ? 0.0 : 1.0, describe);
  }
};

// A rounded division's result against the exact one: the value when it fits
// int32, overflow when it does not.
bool rounded_as_expected(Status s, std::int32_t got, std::int64_t want) {
  return want >= INT32_MIN && want <= INT32_MAX ? s == Status::ok && got == want : s == Status::overflow;
}

Accuracy make(const char* function, const char* unit, const Worst& w, double promised, double required) {
  return Accuracy{function, unit, w.points, w.value, w.at, promised, required, w.mismatches};
}

Accuracy trig_accuracy(bool sine) {
  Worst w;
  for (std::uint32_t i = 0; i < grid::kAnglePoints; ++i) {
    const Angle a = grid::angle_point(i);
    const double exact = sine ? std::sin(radians(a)) : std::cos(radians(a));
    const q30 got = sine ? sin_q30(a) : cos_q30(a);
    w.see(std::fabs(got / kQ30 - exact), [&] { return format("bam 0x%08x", static_cast<unsigned>(a.bam)); });
  }
  return make(sine ? "sin_q30" : "cos_q30", "absolute", w, std::ldexp(1.0, -28), std::ldexp(1.0, -15));
}

}  // namespace

Accuracy sin_accuracy() { return trig_accuracy(true); }
Accuracy cos_accuracy() { return trig_accuracy(false); }

Accuracy sincos_accuracy() {
  Worst w;
  for (std::uint32_t i = 0; i < grid::kAnglePoints; ++i) {
    const Angle a = grid::angle_point(i);
    const SinCos sc = sincos_q30(a);
    if (sc.sin != sin_q30(a) || sc.cos != cos_q30(a)) ++w.mismatches;  // must be the same bits
    const double error = std::fmax(std::fabs(sc.sin / kQ30 - std::sin(radians(a))),
                                   std::fabs(sc.cos / kQ30 - std::cos(radians(a))));
    w.see(error, [&] { return format("bam 0x%08x", static_cast<unsigned>(a.bam)); });
  }
  return make("sincos_q30", "absolute", w, std::ldexp(1.0, -28), std::ldexp(1.0, -15));
}

Accuracy atan2_accuracy() {
  Worst w;
  for (std::uint32_t i = 0; i < grid::kVectorPoints; ++i) {
    const grid::Vector v = grid::vector_point(i);
    Angle a{0};
    const Status s = atan2_angle(v.y, v.x, &a);
    if (v.x == 0 && v.y == 0) {
      if (s != Status::domain_error) ++w.mismatches;
      continue;
    }
    if (s != Status::ok) {
      ++w.mismatches;
      continue;
    }
    const double exact = std::atan2(static_cast<double>(v.y), static_cast<double>(v.x)) * 180.0 / kPi;
    double diff = a.signed_bam() * (360.0 / 4294967296.0) - exact;
    diff -= 360.0 * std::floor(diff / 360.0 + 0.5);  // the same direction, modulo a turn
    w.see(std::fabs(diff), [&] { return format("y %d, x %d", static_cast<int>(v.y), static_cast<int>(v.x)); });
  }
  return make("atan2_angle", "deg", w, 1e-6, 0.01);
}

Accuracy isqrt32_accuracy() {
  Worst w;
  for (std::uint32_t i = 0; i < grid::kSqrtPoints; ++i) {
    const std::uint32_t n = grid::sqrt_point(i);
    const std::uint64_t r = isqrt32(n);
    // floor(sqrt(n)) is the r with r^2 <= n < (r + 1)^2: checked exactly.
    const bool exact = r * r <= n && (r + 1) * (r + 1) > n;
    if (!exact) ++w.mismatches;
    const double error = std::fabs(static_cast<double>(r) - std::floor(std::sqrt(static_cast<double>(n))));
    w.see(exact ? 0.0 : std::max(error, 1.0), [&] { return format("n %u", static_cast<unsigned>(n)); });
  }
  return make("isqrt32", "integer", w, 0.0, 0.0);
}

Accuracy isqrt64_accuracy() {
  Worst w;
  for (std::uint32_t i = 0; i < grid::kSqrt64Points; ++i) {
    const std::uint64_t n = grid::sqrt64_point(i);
    const std::uint64_t r = isqrt64(n);
    // r^2 <= n < (r + 1)^2, exactly; (r + 1)^2 = 2^64 when r = 2^32 - 1.
    const bool exact = r * r <= n && (r == 0xFFFFFFFFu || (r + 1) * (r + 1) > n);
    w.see_exact(exact, [&] { return format("n %llu", static_cast<unsigned long long>(n)); });
  }
  return make("isqrt64", "integer", w, 0.0, 0.0);
}

Accuracy exp_neg_accuracy() {
  Worst w;
  for (std::uint32_t i = 0; i < grid::kExpPoints; ++i) {
    const uq16 x = grid::exp_point(i);
    const double exact = std::exp(-static_cast<double>(x) / 65536.0);
    w.see(std::fabs(exp_neg_q30(x) / kQ30 - exact), [&] { return format("x %.6f", x / 65536.0); });
  }
  return make("exp_neg_q30", "absolute", w, std::ldexp(1.0, -28), std::ldexp(1.0, -16));
}

Accuracy udiv64_32_accuracy() {
  Worst w;
  for (std::uint32_t i = 0; i < grid::kDivPoints; ++i) {
    const grid::Division d = grid::division_point(i);
    std::uint32_t q = 0, r = 0;
    const Status s = udiv64_32(d.num, d.den, &q, &r);
    // Exact iff num = q * den + r with r < den (all in 64 bits: no overflow).
    const bool exact = s == Status::ok && r < d.den && std::uint64_t{q} * d.den + r == d.num;
    w.see_exact(exact, [&] { return format("num %llu, den %u", static_cast<unsigned long long>(d.num), static_cast<unsigned>(d.den)); });
  }
  return make("udiv64_32", "integer", w, 0.0, 0.0);
}

Accuracy div_round_accuracy() {
  Worst w;
  for (std::uint32_t i = 0; i < grid::kDivPoints; ++i) {
    const grid::RoundedDivision d = grid::rounded_division_point(i);
    std::int32_t got = 0;
    const Status s = div_round(d.num, d.den, d.frac_bits, &got);
    // Reference: floor((2 num 2^f + den) / (2 den)) for den > 0, in exact
    // 64-bit integers; 2 |num| 2^f < 2^63 since |num| < 2^31 and f <= 31.
    std::int64_t n = std::int64_t{d.num} * (std::int64_t{1} << d.frac_bits);
    std::int64_t den = d.den;
    if (den < 0) {
      n = -n;
      den = -den;
    }
    const std::int64_t top = 2 * n + den, bottom = 2 * den;
    std::int64_t want = top / bottom;
    if (top % bottom != 0 && top < 0) --want;  // floor, not truncation
    w.see_exact(rounded_as_expected(s, got, want), [&] { return format("num %d, den %d, frac_bits %d", static_cast<int>(d.num), static_cast<int>(d.den), d.frac_bits); });
  }
  return make("div_round", "integer", w, 0.0, 0.0);
}

Accuracy div64_round_accuracy() {
  Worst w;
  for (std::uint32_t i = 0; i < grid::kDivPoints; ++i) {
    const grid::WideDivision d = grid::wide_division_point(i);
    std::int32_t got = 0;
    const Status s = div64_round(d.num, d.den, &got);
    // The q with -1/2 <= num/den - q < 1/2, i.e. r = num - q den with
    // -den <= 2r < den (den > 0) or den < 2r <= -den (den < 0); all exact.
    const auto rounds_to = [&](std::int64_t q) {
      const std::int64_t r2 = 2 * (d.num - q * d.den);
      return d.den > 0 ? (-d.den <= r2 && r2 < d.den) : (d.den < r2 && r2 <= -d.den);
    };
    const std::int64_t q0 = d.num / d.den;
    std::int64_t want = q0;
    for (std::int64_t q = q0 - 1; q <= q0 + 1; ++q) {
      if (rounds_to(q)) want = q;
    }
    w.see_exact(rounded_as_expected(s, got, want), [&] {
      return format("num %lld, den %d", static_cast<long long>(d.num), static_cast<int>(d.den));
    });
  }
  return make("div64_round", "integer", w, 0.0, 0.0);
}

Accuracy hough_table_accuracy() {
  Worst w;
  for (int m = 0; m < kHoughAngles; ++m) {
    const double theta = 2.0 * m * kPi / 180.0;
    const double want_cos = std::floor(16384.0 * std::cos(theta) + 0.5);
    const double want_sin = std::floor(16384.0 * std::sin(theta) + 0.5);
    const double error = std::fmax(std::fabs(kHoughTrig.cos[m] - want_cos), std::fabs(kHoughTrig.sin[m] - want_sin));
    if (error != 0.0) ++w.mismatches;
    w.see(error, [&] { return format("m %d", m); });
  }
  return make("kHoughTrig (q14)", "q14 units", w, 0.0, 0.0);
}

std::vector<Accuracy> numerics_accuracy() {
  return {sin_accuracy(),       cos_accuracy(),       sincos_accuracy(),    atan2_accuracy(),
          isqrt32_accuracy(),   isqrt64_accuracy(),   exp_neg_accuracy(),   udiv64_32_accuracy(),
          div64_round_accuracy(), div_round_accuracy(), hough_table_accuracy()};
}

}  // namespace eval
}  // namespace turf
