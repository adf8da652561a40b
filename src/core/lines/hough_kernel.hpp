// Internal: the voting machinery of vote_windows, the pass loop both Houghs
// run (hough_transform, hough_transform_windowed; defined in
// hough_transform_windowed.cpp), and the gradient row's rule (nearest_row,
// also behind gradient_row). Voting order and cost: docs/lines.md ("Hough
// transform", "The windowed Hough").
#ifndef TURF_CORE_HOUGH_KERNEL_HPP
#define TURF_CORE_HOUGH_KERNEL_HPP

#include <cstdint>

#include "turf/lines.hpp"

namespace turf {
namespace hough_kernel {

using Table = HoughWorkspace::Table;
using Terms = HoughWorkspace::PointTerms;
constexpr int kPairs = kHoughPairsPerPass;
constexpr int kOffsets = kHoughOffsets / 2;  // sub-pixel offsets -8 .. 8 (1/16 px)
static_assert(kHoughOffsets == 2 * kOffsets + 1 && kOffsets == kSubpxOne / kEdgeSubpxStep / 2, "offsets");
// Distance in int32 words between the same entry of consecutive pairs'
// tables, and between an offset term of the angle m and of 90 - m.
constexpr int kStride = static_cast<int>(sizeof(Table) / sizeof(std::int32_t));
constexpr int kMirror = 2 * kHoughOffsets;
static_assert(sizeof(Table) == kStride * sizeof(std::int32_t), "tables are plain int32 arrays");

// The passes: pairs (m, 90 - m) for m = 1..44, kPairs a pass; then m = 0 and
// m = 45 alone (their mirrors, 90 and 45, are not other rows).
constexpr int kPairPasses = (kHoughAngles / 2 - 1) / kPairs;
static_assert(kPairPasses * kPairs == kHoughAngles / 2 - 1, "whole passes of pairs");
constexpr int kPasses = kPairPasses + 2;
struct Pass {
  int m0;       // first angle; a pair pass holds m0 .. m0 + kPairs - 1 and their mirrors
  int pairs;    // pairs in the pass (1 for the lone angles)
  bool mirror;  // whether 90 - m is voted too
};
constexpr Pass pass_of(int p) noexcept {
  return p < kPairPasses ? Pass{1 + p * kPairs, kPairs, true}
                         : Pass{p == kPairPasses ? 0 : kHoughAngles / 2, 1, false};
}
// The pass that votes row m.
constexpr int pass_of_row(int m) noexcept {
  return m == 0 ? kPairPasses : m == kHoughAngles / 2 ? kPairPasses + 1
                              : ((m < kHoughAngles / 2 ? m : kHoughAngles - m) - 1) / kPairs;
}

// rho of a point (x, y) in 1/16 px is (x c + y s) / 2^18 with c, s in q14.
constexpr int kRhoShift = kEdgeSubpxShift + kQ14Shift;  // 18
// The rounding (half up), the shift to cell 0 and the row's place among the
// pass's contiguous rows of its angle group, folded into the offset terms:
// a cell's offset from the group's first cell is one shift of a sum of
// three terms, (16 X c + 16 Y s + e c + 2^17 + (k 194 - kHoughRhoMin) 2^18) >> 18.
constexpr std::int32_t row_bias(int k) noexcept {
  return (1 << (kRhoShift - 1)) + (k * kHoughRhoCells - kHoughRhoMin) * (1 << kRhoShift);
}

// e[i] = v + i step for i < n, n a multiple of 4: four stores to one add.
inline void fill_terms(std::int32_t* e, int n, std::int32_t v, std::int32_t step) {
  const std::int32_t step2 = 2 * step, step3 = 3 * step, step4 = 4 * step;
  for (int i = 0; i < n; i += 4, v += step4) {
    e[i] = v;
    e[i + 1] = v + step;
    e[i + 2] = v + step2;
    e[i + 3] = v + step3;
  }
}

// The offset terms e v + bias for e = -8 .. 8.
inline void fill_offsets(std::int32_t* e, std::int32_t v, std::int32_t bias) {
  fill_terms(e, 2 * kOffsets, bias - kOffsets * v, v);
  e[2 * kOffsets] = bias + kOffsets * v;
}

// |x c| + |y s| <= 1400 * 16384 + 952 * 16384 < 2^26 and the bias < 2^28:
// every term and sum below fits int32. The angle m's rows are the pass's
// first group (k = 0, 1, ... from m0), the mirrors 90 - m the second
// (90 - m0 - kPairs + 1 upward, so pair k is at kPairs - 1 - k).
__attribute__((noinline)) inline void fill_tables(const Pass& pass, Table* tables) {
  static_assert(kImageWidth % 4 == 0 && kImageHeight % 4 == 0, "whole groups of four terms");
  for (int k = 0; k < pass.pairs; ++k) {
    const std::int32_t c = kHoughTrig.cos[pass.m0 + k], s = kHoughTrig.sin[pass.m0 + k];
    Table& t = tables[k];
    fill_terms(t.column, kImageWidth, 0, c * (1 << kEdgeSubpxShift));  // x = 16 X
    fill_terms(t.row, kImageHeight, 0, s * (1 << kEdgeSubpxShift));    // y = 16 Y
    fill_offsets(t.offset[0][0], c, row_bias(k));
    fill_offsets(t.offset[0][1], s, row_bias(k));
    fill_offsets(t.offset[1][0], -c, row_bias(pass.pairs - 1 - k));  // cos(180 - theta) = -cos(theta)
    fill_offsets(t.offset[1][1], s, row_bias(pass.pairs - 1 - k));
  }
}

// Contiguous rows: word stores, eight to a loop, where aligned.
__attribute__((noinline)) inline void clear_rows(HoughCount* cells, int count) {
  while (count > 0 && (reinterpret_cast<std::uintptr_t>(cells) & 3u) != 0) {
    *cells++ = 0;
    --count;
  }
  auto* words = reinterpret_cast<std::uint32_t*>(cells);
  for (; count >= 32; count -= 32, words += 8) {
    words[0] = words[1] = words[2] = words[3] = words[4] = words[5] = words[6] = words[7] = 0;
  }
  for (; count >= 4; count -= 4) *words++ = 0;
  cells = reinterpret_cast<HoughCount*>(words);
  while (count-- > 0) *cells++ = 0;
}

// Votes points in a pass's rows: kVoteAngle the angle group from `first`,
// kVoteMirror the mirror group from `second`. A cell's count grows by one, so
// the first time any cell reaches `*want` it equals it: one comparison a
// vote raises *want past every count of the pass that reaches it (the caller
// starts it at the largest count of the earlier passes, to see ties). A
// pair's two sums share their column and row terms: x c' + y s' = -x c + y s
// for the mirror. Each pair's two counts are loaded before either is stored
// (two rows: never one cell).
// Out of line: each form once in the code, called once a run of points.
template <int kPassPairs, bool kVoteAngle, bool kVoteMirror>
__attribute__((noinline)) void vote(const Terms* begin, const Terms* end, HoughCount* first, HoughCount* second,
                                    std::int32_t* want) {
  static_assert(kVoteAngle || kVoteMirror, "a group to vote");
  std::int32_t next = *want;
  for (const Terms* p = begin; p != end; ++p) {
    const std::int32_t* column = p->column;
    const std::int32_t* row = p->row;
    const std::int32_t* offset = p->offset;
#pragma GCC unroll 8
    for (int k = 0; k < kPassPairs; ++k) {
      const std::int32_t xc = column[k * kStride], ys = row[k * kStride];
      if constexpr (kVoteAngle && kVoteMirror) {
        HoughCount* a = first + ((ys + xc + offset[k * kStride]) >> kRhoShift);
        HoughCount* b = second + ((ys - xc + offset[k * kStride + kMirror]) >> kRhoShift);
        const std::int32_t na = *a + 1, nb = *b + 1;
        *a = static_cast<HoughCount>(na);
        *b = static_cast<HoughCount>(nb);
        // Rare (at most the pass's top count times): a branch, not a set-on-equal.
        if (__builtin_expect(na == next, 0)) ++next;
        if (__builtin_expect(nb == next, 0)) ++next;
      } else {
        HoughCount* a = kVoteAngle ? first + ((ys + xc + offset[k * kStride]) >> kRhoShift)
                               : second + ((ys - xc + offset[k * kStride + kMirror]) >> kRhoShift);
        const std::int32_t n = *a + 1;
        *a = static_cast<HoughCount>(n);
        if (__builtin_expect(n == next, 0)) ++next;
      }
    }
  }
  *want = next;
}

// A point as extract_edge_points makes it (on the grid, inside its pixel,
// the non-axis coordinate at the pixel centre) and the first of its pixel
// and polarity: then marked in w->seen.
__attribute__((noinline)) inline bool take_point(const EdgePoint& e, HoughWorkspace* w) {
  if (e.px >= kImageWidth || e.py >= kImageHeight) return false;
  const std::int32_t ox = e.x - e.px * kSubpxOne, oy = e.y - e.py * kSubpxOne;
  const std::int32_t o = e.axis == EdgeAxis::horizontal ? ox : oy;
  const bool well_formed = (e.axis == EdgeAxis::horizontal || e.axis == EdgeAxis::vertical) &&
                           (e.polarity == Polarity::left || e.polarity == Polarity::right) &&
                           (e.axis == EdgeAxis::horizontal ? oy : ox) == 0 && o % kEdgeSubpxStep == 0 &&
                           o >= -kOffsets * kEdgeSubpxStep && o <= kOffsets * kEdgeSubpxStep;
  if (!well_formed) return false;
  const int pixel = e.py * kImageWidth + e.px;
  std::uint32_t& seen = w->seen[static_cast<int>(e.polarity)][pixel >> 5];
  const std::uint32_t bit = 1u << (pixel & 31);
  if ((seen & bit) != 0) return false;
  seen |= bit;
  return true;
}

inline void clear_seen(HoughWorkspace* w) {
  for (auto& plane : w->seen) {
    for (std::uint32_t& word : plane) word = 0;
  }
}

// A point's three terms in the first pair's tables (any pass's).
inline Terms terms_of(const EdgePoint& e, HoughWorkspace* w) {
  const int axis = e.axis == EdgeAxis::horizontal ? 0 : 1;
  const int j = kOffsets + ((axis == 0 ? e.x - e.px * kSubpxOne : e.y - e.py * kSubpxOne) >> kEdgeSubpxShift);
  Table& t = w->tables[0];
  return Terms{&t.column[e.px], &t.row[e.py], &t.offset[0][axis][j]};
}

// The row m whose (kHoughTrig.cos[m], sin[m]) is most nearly parallel to g
// (the largest |g . (cos, sin)|, the smallest m on a tie), for g != 0 with
// |gx|, |gy| <= kSobelMax (every product < 2^25). With g turned into the
// upper half-plane, its 45 deg sector and the ratio t = min / max of its
// components give the angle within 0.12 row (atan t ~ 45 t + 15.65 t (1 - t)
// deg, within 0.22 deg); of the three rows around that estimate, the largest
// |g . (cos, sin)| is the nearest row of all 90.
inline int nearest_row(std::int32_t gx, std::int32_t gy) {
  if (gy < 0 || (gy == 0 && gx < 0)) gx = -gx, gy = -gy;
  const std::int32_t ax = gx < 0 ? -gx : gx;
  const bool steep = gy > ax;
  const auto t = static_cast<std::int32_t>((static_cast<std::uint32_t>(steep ? ax : gy) << 12) /
                                           static_cast<std::uint32_t>(steep ? gy : ax));  // q12, [0, 1]
  // In 1/64 row: 45 deg is 22.5 rows (1440), 15.65 deg 7.8 rows (500).
  constexpr std::int32_t kQuarter = 64 * kHoughAngles / 4;
  const std::int32_t v = (kQuarter * t + 500 * ((t * (4096 - t)) >> 12)) >> 12;  // [0, kQuarter]
  const std::int32_t angle =
      gx >= 0 ? (steep ? 2 * kQuarter - v : v) : (steep ? 2 * kQuarter + v : 4 * kQuarter - v);
  const int estimate = (angle + 32) >> 6;  // 0 .. 90
  int best = 0;
  std::int32_t top = -1;
  for (int k = -1; k <= 1; ++k) {
    int m = estimate + k;
    m = m < 0 ? m + kHoughAngles : m >= kHoughAngles ? m - kHoughAngles : m;
    const std::int32_t dot = kHoughTrig.cos[m] * gx + kHoughTrig.sin[m] * gy;
    const std::int32_t size = dot < 0 ? -dot : dot;
    if (size > top || (size == top && m < best)) top = size, best = m;
  }
  return best;
}


// The first cell of row m holding `votes`, as a peak; false if none does.
inline bool peak_in_row(const HoughAccumulator& acc, int m, std::int32_t votes, HoughPeak* peak) {
  const HoughCount* row = acc.cells[m];
  for (int r = 0; r < kHoughRhoCells; ++r) {
    if (row[r] == votes) {
      *peak = HoughPeak{votes, m, r + kHoughRhoMin};
      return true;
    }
  }
  return false;
}

// The first cell in raster order holding `best` (> 0), among the rows whose
// pass's level is best (level[pass] as the callers keep it).
__attribute__((noinline)) inline HoughPeak first_peak(const HoughAccumulator& acc, const std::int32_t* level,
                                                      std::int32_t best) {
  HoughPeak peak{best, 0, 0};
  for (int m = 0; m < kHoughAngles; ++m) {
    if (level[pass_of_row(m)] == best && peak_in_row(acc, m, best, &peak)) break;
  }
  return peak;
}

// Both Houghs' votes and peaks (hough_transform_windowed.cpp): with a frame,
// the windowed Hough; with none, every point in every window and no
// refinement: the full Hough, each pass's pairs of angles voted together.
Status vote_windows(const Frame* frame, const EdgePoints& points, HoughWorkspace* workspace,
                    HoughPeak peaks[kPolarities]) noexcept;

}  // namespace hough_kernel
}  // namespace turf

#endif  // TURF_CORE_HOUGH_KERNEL_HPP
