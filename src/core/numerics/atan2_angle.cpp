#include <cstdint>

#include "series.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// atan(u) for |u| <= tan 15 deg as u (A0 + A1 u^2 + ... + A6 u^12), with
// A_k = (-1)^k (2/pi) / (2k+1): the 2/pi folds radians into binary angle units
// (theta_bam = theta_rad * 2^32 / (2 pi) = theta_q30 * 2/pi). Truncation error
// tan(15deg)^15 / 15 = 1.7e-10 rad.
constexpr auto kAtan = series::arctan_series<7>(series::kTwoOverPiQ62);
constexpr std::uint64_t kTan15Q30 = 287708255u;   // tan(pi/12)
constexpr std::uint64_t kSqrt3Q30 = 1859775393u;  // sqrt(3)
constexpr std::uint32_t kDeg30Bam = 357913941u;   // 2^32 / 12, rounded
constexpr std::uint32_t kDeg90Bam = 1u << 30;
constexpr std::uint32_t kDeg180Bam = 1u << 31;

// (num << 32) / den, a q32 ratio, for 0 <= num < den / 2.
std::int32_t ratio_q32(std::uint32_t num, std::uint32_t den) noexcept {
  std::uint32_t quot = 0;
  // Cannot fail: den != 0 and num < den keep the quotient below 2^32.
  (void)udiv64_32(std::uint64_t{num} << 32, den, &quot, nullptr);
  return static_cast<std::int32_t>(quot);
}

// atan(num / den) in binary angle units, 0 <= num <= den, den in [2^29, 2^30).
std::uint32_t atan_first_octant(std::uint32_t num, std::uint32_t den) noexcept {
  std::int32_t u = 0;  // q32, |u| <= tan 15 deg
  std::uint32_t base = 0;
  if ((std::uint64_t{num} << 30) <= kTan15Q30 * den) {
    u = ratio_q32(num, den);
  } else {
    // atan t = 30 deg + atan((sqrt3 t - 1) / (sqrt3 + t)) with t = num/den,
    // written over num and den so that one division suffices.
    // sqrt3 * num < 2^31 and sqrt3 * den + num < 2^32: no overflow.
    const auto s3num = static_cast<std::uint32_t>((num * kSqrt3Q30) >> 30);
    const auto s3den = static_cast<std::uint32_t>((den * kSqrt3Q30) >> 30);
    const std::uint32_t denom = s3den + num;
    u = s3num >= den ? ratio_q32(s3num - den, denom) : -ratio_q32(den - s3num, denom);
    base = kDeg30Bam;
  }
  const q30 atan_u = series::mul_hi(series::horner_q30(kAtan, series::mul_hi(u, u)), u);
  return base + static_cast<std::uint32_t>(atan_u);  // wraps exactly for atan_u < 0
}

}  // namespace

Status atan2_angle(std::int32_t y, std::int32_t x, Angle* out) noexcept {
  if (out == nullptr) return Status::invalid_argument;
  if (x == 0 && y == 0) return Status::domain_error;
  const std::uint32_t ax = abs_u32(x);
  const std::uint32_t ay = abs_u32(y);
  const bool steep = ay > ax;
  std::uint32_t num = steep ? ax : ay;
  std::uint32_t den = steep ? ay : ax;
  // Scale so that den is in [2^29, 2^30): exact for small inputs; for large
  // ones the at most 2 bits dropped change the ratio by < 2^-28.
  const int lz = clz32(den);
  if (lz >= 2) {
    num <<= (lz - 2);
    den <<= (lz - 2);
  } else {
    num >>= (2 - lz);
    den >>= (2 - lz);
  }
  std::uint32_t bam = atan_first_octant(num, den);
  if (steep) bam = kDeg90Bam - bam;
  if (x < 0) bam = kDeg180Bam - bam;
  if (y < 0) bam = 0u - bam;
  *out = Angle{bam};
  return Status::ok;
}

}  // namespace turf
