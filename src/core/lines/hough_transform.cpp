// Thesis sec. 2.3.3 (2)-(4): two accumulators, 90 angles x 1 px, each point
// voting once per angle; the maximum cell of each. Voting order and cost:
// docs/lines.md ("Hough transform").
#include <cstdint>

#include "turf/lines.hpp"

namespace turf {

namespace {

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
void fill_terms(std::int32_t* e, int n, std::int32_t v, std::int32_t step) {
  const std::int32_t step2 = 2 * step, step3 = 3 * step, step4 = 4 * step;
  for (int i = 0; i < n; i += 4, v += step4) {
    e[i] = v;
    e[i + 1] = v + step;
    e[i + 2] = v + step2;
    e[i + 3] = v + step3;
  }
}

// The offset terms e v + bias for e = -8 .. 8.
void fill_offsets(std::int32_t* e, std::int32_t v, std::int32_t bias) {
  fill_terms(e, 2 * kOffsets, bias - kOffsets * v, v);
  e[2 * kOffsets] = bias + kOffsets * v;
}

// |x c| + |y s| <= 1400 * 16384 + 952 * 16384 < 2^26 and the bias < 2^28:
// every term and sum below fits int32. The angle m's rows are the pass's
// first group (k = 0, 1, ... from m0), the mirrors 90 - m the second
// (90 - m0 - kPairs + 1 upward, so pair k is at kPairs - 1 - k).
void fill_tables(const Pass& pass, Table* tables) {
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
void clear_rows(HoughCount* cells, int count) {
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

// Votes one polarity's points in a pass's rows: the angle group from
// `first`, the mirror group from `second`. A cell's count grows by one, so
// the first time any cell reaches `*want` it equals it: one comparison a
// vote raises *want past every count of the pass that reaches it (the caller
// starts it at the largest count of the earlier passes, to see ties). A
// pair's two sums share their column and row terms: x c' + y s' = -x c + y s
// for the mirror. Each pair's two counts are loaded before either is stored
// (two rows: never one cell).
template <int kPassPairs, bool kWithMirror>
void vote(const Terms* begin, const Terms* end, HoughCount* first, HoughCount* second, std::int32_t* want) {
  std::int32_t next = *want;
  for (const Terms* p = begin; p != end; ++p) {
    const std::int32_t* column = p->column;
    const std::int32_t* row = p->row;
    const std::int32_t* offset = p->offset;
#pragma GCC unroll 8
    for (int k = 0; k < kPassPairs; ++k) {
      const std::int32_t xc = column[k * kStride], ys = row[k * kStride];
      HoughCount* a = first + ((ys + xc + offset[k * kStride]) >> kRhoShift);
      if constexpr (kWithMirror) {
        HoughCount* b = second + ((ys - xc + offset[k * kStride + kMirror]) >> kRhoShift);
        const std::int32_t na = *a + 1, nb = *b + 1;
        *a = static_cast<HoughCount>(na);
        *b = static_cast<HoughCount>(nb);
        // Rare (at most the pass's top count times): a branch, not a set-on-equal.
        if (__builtin_expect(na == next, 0)) ++next;
        if (__builtin_expect(nb == next, 0)) ++next;
      } else {
        const std::int32_t n = *a + 1;
        *a = static_cast<HoughCount>(n);
        if (__builtin_expect(n == next, 0)) ++next;
      }
    }
  }
  *want = next;
}

// A point as extract_edge_points makes it: on the grid, inside its pixel,
// the non-axis coordinate at the pixel centre.
bool well_formed(const EdgePoint& e) {
  if (e.px >= kImageWidth || e.py >= kImageHeight) return false;
  const std::int32_t ox = e.x - e.px * kSubpxOne, oy = e.y - e.py * kSubpxOne;
  const std::int32_t o = e.axis == EdgeAxis::horizontal ? ox : oy;
  return (e.axis == EdgeAxis::horizontal || e.axis == EdgeAxis::vertical) &&
         (e.polarity == Polarity::left || e.polarity == Polarity::right) &&
         (e.axis == EdgeAxis::horizontal ? oy : ox) == 0 && o % kEdgeSubpxStep == 0 &&
         o >= -kOffsets * kEdgeSubpxStep && o <= kOffsets * kEdgeSubpxStep;
}

}  // namespace

Status hough_transform(const EdgePoints& points, HoughWorkspace* workspace, HoughPeak peaks[kPolarities]) noexcept {
  if (workspace == nullptr || peaks == nullptr || points.count < 0 || points.count > kMaxEdgePoints) {
    return Status::invalid_argument;
  }
  HoughWorkspace& w = *workspace;
  // Each point checked, and its three terms in the pass's first pair: left
  // points from the front of `terms`, right points from the back. At most
  // one point per pixel and polarity: what bounds a cell's count below 256
  // (docs/lines.md).
  for (auto& plane : w.seen) {
    for (std::uint32_t& word : plane) word = 0;
  }
  Terms* left_end = w.terms;
  Terms* right_begin = w.terms + kMaxEdgePoints;
  for (std::int32_t i = 0; i < points.count; ++i) {
    const EdgePoint& e = points.points[i];
    if (!well_formed(e)) return Status::invalid_argument;
    const int pixel = e.py * kImageWidth + e.px;
    std::uint32_t& seen = w.seen[static_cast<int>(e.polarity)][pixel >> 5];
    const std::uint32_t bit = 1u << (pixel & 31);
    if ((seen & bit) != 0) return Status::invalid_argument;
    seen |= bit;
    const int axis = e.axis == EdgeAxis::horizontal ? 0 : 1;
    const int j = kOffsets + ((axis == 0 ? e.x - e.px * kSubpxOne : e.y - e.py * kSubpxOne) >> kEdgeSubpxShift);
    const Terms t{&w.tables[0].column[e.px], &w.tables[0].row[e.py], &w.tables[0].offset[0][axis][j]};
    if (e.polarity == Polarity::left) {
      *left_end++ = t;
    } else {
      *--right_begin = t;
    }
  }
  const Terms* const lists[kPolarities][2] = {{w.terms, left_end}, {right_begin, w.terms + kMaxEdgePoints}};

  // best[p]: the largest count so far; level[p][pass]: the largest count of
  // the pass when it reached best (ties included), else 0.
  std::int32_t best[kPolarities] = {0, 0};
  std::int32_t level[kPolarities][kPasses];
  for (int pass = 0; pass < kPasses; ++pass) {
    const Pass ps = pass_of(pass);
    fill_tables(ps, w.tables);
    for (int p = 0; p < kPolarities; ++p) {
      HoughCount* first = &w.acc[p].cells[ps.m0][0];
      clear_rows(first, ps.pairs * kHoughRhoCells);
      const std::int32_t start = best[p] > 0 ? best[p] : 1;
      std::int32_t want = start;
      if (ps.mirror) {
        HoughCount* second = &w.acc[p].cells[kHoughAngles - ps.m0 - ps.pairs + 1][0];
        clear_rows(second, ps.pairs * kHoughRhoCells);
        vote<kPairs, true>(lists[p][0], lists[p][1], first, second, &want);
      } else {
        vote<1, false>(lists[p][0], lists[p][1], first, nullptr, &want);
      }
      level[p][pass] = want > start ? want - 1 : 0;
      if (level[p][pass] > best[p]) best[p] = level[p][pass];
    }
  }

  // The peak: the first cell, in raster order, with the largest count; it is
  // in a pass whose level is that count.
  for (int p = 0; p < kPolarities; ++p) {
    HoughPeak peak{best[p], 0, 0};
    bool found = best[p] == 0;
    for (int m = 0; !found && m < kHoughAngles; ++m) {
      if (level[p][pass_of_row(m)] != best[p]) continue;
      const HoughCount* row = w.acc[p].cells[m];
      for (int r = 0; !found && r < kHoughRhoCells; ++r) {
        found = row[r] == best[p];
        if (found) peak = HoughPeak{best[p], m, r + kHoughRhoMin};
      }
    }
    peaks[p] = peak;
  }
  return Status::ok;
}

}  // namespace turf
