// The constant tables (tables.hpp) against libm.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "eval/numerics_accuracy.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace {

TEST(HoughTable, EveryEntryIsTheRoundedLibmValue) {
  const eval::Accuracy a = eval::hough_table_accuracy();
  std::printf("  kHoughTrig: %llu of %llu angles differ from round(16384 cos/sin(2m deg))\n",
              static_cast<unsigned long long>(a.mismatches), static_cast<unsigned long long>(a.points));
  EXPECT_EQ(a.points, 90u);
  EXPECT_EQ(a.mismatches, 0u) << "worst at " << a.worst_at;
}

TEST(HoughTable, KnownEntries) {
  EXPECT_EQ(kHoughTrig.cos[0], 16384);
  EXPECT_EQ(kHoughTrig.sin[0], 0);
  EXPECT_EQ(kHoughTrig.cos[45], 0);  // 90 deg
  EXPECT_EQ(kHoughTrig.sin[45], 16384);
  EXPECT_EQ(kHoughTrig.cos[30], 8192);    // cos 60 deg = 1/2
  EXPECT_EQ(kHoughTrig.cos[60], -8192);   // cos 120 deg
}

}  // namespace
}  // namespace turf
