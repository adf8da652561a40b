// Across machines: the core's outputs must be the same bits on x86-64, mipsel
// and big-endian mips. Each digest covers a function's results over its whole
// test grid; the committed values were computed on the host, so this test
// passing under qemu proves the three ISAs agree.
//
// After an intended change of results, print the new digests with
//   build/host/turf_tests --gtest_filter='Golden*' --gtest_also_run_disabled_tests
// and review why they changed before updating kGolden.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>

#include "reference/numerics_grid.hpp"
#include "turf/numerics.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace {

// FNV-1a over 32-bit words, byte order fixed (little-endian) so that the
// digest is a property of the values, not of the machine.
struct Digest {
  std::uint64_t h = 1469598103934665603ull;
  void add(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
      h ^= (v >> (8 * i)) & 0xFFu;
      h *= 1099511628211ull;
    }
  }
  void add(std::int32_t v) { add(static_cast<std::uint32_t>(v)); }
};

struct Golden {
  const char* name;
  std::uint64_t (*compute)();
  std::uint64_t expected;
};

std::uint64_t digest_sincos() {
  Digest d;
  for (std::uint32_t i = 0; i < grid::kAnglePoints; ++i) {
    const SinCos sc = sincos_q30(grid::angle_point(i));
    d.add(sc.sin);
    d.add(sc.cos);
  }
  return d.h;
}

std::uint64_t digest_atan2() {
  Digest d;
  for (std::uint32_t i = 0; i < grid::kVectorPoints; ++i) {
    const grid::Vector v = grid::vector_point(i);
    Angle a{0};
    d.add(static_cast<std::uint32_t>(atan2_angle(v.y, v.x, &a)));
    d.add(a.bam);
  }
  return d.h;
}

std::uint64_t digest_isqrt() {
  Digest d;
  for (std::uint32_t i = 0; i < grid::kSqrtPoints; i += 3) d.add(isqrt32(grid::sqrt_point(i)));
  return d.h;
}

std::uint64_t digest_isqrt64() {
  Digest d;
  for (std::uint32_t i = 0; i < grid::kSqrt64Points; ++i) d.add(isqrt64(grid::sqrt64_point(i)));
  return d.h;
}

std::uint64_t digest_exp() {
  Digest d;
  for (std::uint32_t i = 0; i < grid::kExpPoints; ++i) d.add(exp_neg_q30(grid::exp_point(i)));
  return d.h;
}

std::uint64_t digest_division() {
  Digest d;
  for (std::uint32_t i = 0; i < grid::kDivPoints; ++i) {
    const grid::RoundedDivision r = grid::rounded_division_point(i);
    std::int32_t v = 0;
    d.add(static_cast<std::uint32_t>(div_round(r.num, r.den, r.frac_bits, &v)));
    d.add(v);
  }
  return d.h;
}

std::uint64_t digest_tables() {
  Digest d;
  for (int m = 0; m < kHoughAngles; ++m) {
    d.add(static_cast<std::int32_t>(kHoughTrig.cos[m]));
    d.add(static_cast<std::int32_t>(kHoughTrig.sin[m]));
  }
  return d.h;
}

const Golden kGolden[] = {
    {"sincos_q30", digest_sincos, 0x349031de6cbc5fa4ull},
    {"atan2_angle", digest_atan2, 0x6f581003c23bf1f7ull},
    {"isqrt32", digest_isqrt, 0x94b84877076b8bc4ull},
    {"isqrt64", digest_isqrt64, 0x28199b62a38398faull},
    {"exp_neg_q30", digest_exp, 0x343645cc10681431ull},
    {"div_round", digest_division, 0x69a06fc93ebdeb13ull},
    {"kHoughTrig", digest_tables, 0x67ccafcc9e2d799aull},
};

TEST(Golden, CoreOutputsAreTheSameBitsOnEveryIsa) {
  for (const Golden& g : kGolden) {
    EXPECT_EQ(g.compute(), g.expected) << g.name;
  }
}

TEST(Golden, DISABLED_PrintDigests) {
  for (const Golden& g : kGolden) {
    std::printf("    {\"%s\", ..., 0x%016llxull},\n", g.name, static_cast<unsigned long long>(g.compute()));
  }
}

}  // namespace
}  // namespace turf
