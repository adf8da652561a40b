// Fuzz target: the integer numerics (numerics.hpp) on arbitrary integers:
// sin_q30, cos_q30, sincos_q30, atan2_angle, isqrt32, isqrt64, exp_neg_q30,
// udiv64_32, div64_round, div_round.
// Properties, each the header's own statement: the square roots are exactly
// floor(sqrt(n)); the divisions exactly the floor / the rounding to nearest
// with ties toward +infinity (computed here in 128 bits), with their statuses
// (division_by_zero, overflow, invalid_argument) exactly where they say and the
// output untouched then; sin, cos and exp within 2^-28 of libm (long double);
// atan2 within 1e-6 deg of it, domain_error only at (0, 0); sincos equal to sin
// and cos.
#include <cmath>
#include <cstdint>

#include "fuzz_input.hpp"
#include "turf/numerics.hpp"

namespace {

using namespace turf;
using i128 = __int128;

// round(n / d) to nearest, ties toward +infinity, d != 0.
i128 round_div(i128 n, i128 d) {
  if (d < 0) n = -n, d = -d;
  i128 q = n / d, r = n % d;
  if (r < 0) q -= 1, r += d;  // floor
  if (2 * r >= d) q += 1;
  return q;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Input in(data, size);
  const std::uint32_t a = in.u32(), b = in.u32(), c = in.u32();
  const std::uint64_t n64 = (std::uint64_t{b} << 32) | c;

  const std::uint32_t r32 = isqrt32(a);
  FUZZ_CHECK(std::uint64_t{r32} * r32 <= a && (std::uint64_t{r32} + 1) * (std::uint64_t{r32} + 1) > a);
  const std::uint32_t r64 = isqrt64(n64);
  FUZZ_CHECK(static_cast<unsigned __int128>(r64) * r64 <= n64 &&
             (static_cast<unsigned __int128>(r64) + 1) * (static_cast<unsigned __int128>(r64) + 1) > n64);

  const long double turn = a * (2.0L * 3.14159265358979323846L / 4294967296.0L);
  const long double s = std::sin(turn), co = std::cos(turn);
  const q30 sv = sin_q30(Angle{a}), cv = cos_q30(Angle{a});
  FUZZ_CHECK(std::fabs(sv / 1073741824.0L - s) < 0x1p-28L && std::fabs(cv / 1073741824.0L - co) < 0x1p-28L);
  const SinCos sc = sincos_q30(Angle{a});
  FUZZ_CHECK(sc.sin == sv && sc.cos == cv);

  const std::int32_t y = static_cast<std::int32_t>(b), x = static_cast<std::int32_t>(c);
  Angle phi{0xABCDEF01u};
  const Status st = atan2_angle(y, x, &phi);
  if (x == 0 && y == 0) {
    FUZZ_CHECK(st == Status::domain_error && phi.bam == 0xABCDEF01u);
  } else {
    FUZZ_CHECK(st == Status::ok);
    // The angle itself (2^32 units a turn), not its q16-degree reading (1.5e-5 deg steps).
    long double d = phi.signed_bam() * (360.0L / 4294967296.0L) -
                    std::atan2(static_cast<long double>(y), static_cast<long double>(x)) * 180.0L / 3.14159265358979323846L;
    while (d > 180) d -= 360;
    while (d <= -180) d += 360;
    FUZZ_CHECK(std::fabs(d) < 1e-6L);
  }
  FUZZ_CHECK(atan2_angle(y, x, nullptr) == Status::invalid_argument);

  const uq16 e = static_cast<uq16>(a & 0x1FFFFFFFu) % (65536u * 65536u + 1u);
  FUZZ_CHECK(std::fabs(exp_neg_q30(e) / 1073741824.0L - std::exp(-static_cast<long double>(e) / 65536.0L)) < 0x1p-28L);

  // udiv64_32: floor and remainder, or its statuses.
  std::uint32_t q = 0x5555u, rem = 0x6666u;
  const Status us = udiv64_32(n64, a, &q, &rem);
  if (a == 0) {
    FUZZ_CHECK(us == Status::division_by_zero && q == 0x5555u && rem == 0x6666u);
  } else if (n64 / a > 0xFFFFFFFFull) {
    FUZZ_CHECK(us == Status::overflow && q == 0x5555u && rem == 0x6666u);
  } else {
    FUZZ_CHECK(us == Status::ok && q == n64 / a && rem == n64 % a);
  }
  // div64_round and div_round: rounding to nearest, ties up, or overflow.
  const auto num = static_cast<std::int64_t>(n64);
  const auto den = static_cast<std::int32_t>(a);
  std::int32_t out = 0x77777777;
  const Status ds = div64_round(num, den, &out);
  if (den == 0) {
    FUZZ_CHECK(ds == Status::division_by_zero && out == 0x77777777);
  } else {
    const i128 want = round_div(num, den);
    if (want < INT32_MIN || want > INT32_MAX) {
      FUZZ_CHECK(ds == Status::overflow && out == 0x77777777);
    } else {
      FUZZ_CHECK(ds == Status::ok && out == want);
    }
  }
  const int frac = static_cast<int>(in.u8() % 40) - 4;  // -4 .. 35: out of range too
  out = 0x77777777;
  const Status rs = div_round(static_cast<std::int32_t>(c), den, frac, &out);
  if (frac < 0 || frac > 31) {
    FUZZ_CHECK(rs == Status::invalid_argument && out == 0x77777777);
  } else if (den == 0) {
    FUZZ_CHECK(rs == Status::division_by_zero && out == 0x77777777);
  } else {
    const i128 want = round_div(static_cast<i128>(static_cast<std::int32_t>(c)) * (i128{1} << frac), den);
    if (want < INT32_MIN || want > INT32_MAX) {
      FUZZ_CHECK(rs == Status::overflow && out == 0x77777777);
    } else {
      FUZZ_CHECK(rs == Status::ok && out == want);
    }
  }
  return 0;
}
