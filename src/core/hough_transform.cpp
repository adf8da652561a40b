// Thesis sec. 2.3.3 (2)-(4): two accumulators, 90 angles x 1 px, each point
// voting once per angle; the maximum cell of each. Voting order and cost:
// docs/lines.md ("Hough transform").
#include <cstdint>

#include "turf/lines.hpp"

namespace turf {

namespace {

using Table = HoughWorkspace::Table;
using Terms = HoughWorkspace::PointTerms;
constexpr int kRows = kHoughRowsPerPass;
// Distance in int32 words between the same entry of consecutive passes' rows.
constexpr int kStride = static_cast<int>(sizeof(Table) / sizeof(std::int32_t));
static_assert(sizeof(Table) == kStride * sizeof(std::int32_t), "tables are plain int32 arrays");
constexpr int kOffsets = 8;  // sub-pixel offsets -8 .. 8 (1/16 px)

// rho of a point (x, y) in 1/16 px is (x c + y s) / 2^18 with c, s in q14.
constexpr int kRhoShift = kEdgeSubpxShift + kQ14Shift;  // 18
// The rounding (half up), the shift to the first cell and the distance of
// the k-th row of a pass from its first, folded into the column term, so
// that a cell's offset from the pass's first cell is one shift of a sum of
// three terms: (x c + y s + 2^17 + (k 194 - kHoughRhoMin) 2^18) >> 18.
constexpr std::int32_t row_bias(int k) {
  return (1 << (kRhoShift - 1)) + (k * kHoughRhoCells - kHoughRhoMin) * (1 << kRhoShift);
}

// |x c| + |y s| <= 1400 * 16384 + 952 * 16384 < 2^26 and the bias < 2^28:
// every term and sum below fits int32.
void fill_tables(int m0, Table* tables) {
  for (int k = 0; k < kRows; ++k) {
    const std::int32_t c = kHoughTrig.cos[m0 + k], s = kHoughTrig.sin[m0 + k];
    Table& t = tables[k];
    std::int32_t v = row_bias(k);
    for (std::int32_t& e : t.column) {  // x = 16 X
      e = v;
      v += c * (1 << kEdgeSubpxShift);
    }
    v = 0;
    for (std::int32_t& e : t.row) {  // y = 16 Y
      e = v;
      v += s * (1 << kEdgeSubpxShift);
    }
    for (int j = 0; j <= 2 * kOffsets; ++j) {
      t.offset_x[j] = (j - kOffsets) * c;
      t.offset_y[j] = (j - kOffsets) * s;
    }
  }
}

void clear_rows(HoughCount* cells, int count) {
  // Word stores where aligned; the rows of one pass are contiguous.
  while (count > 0 && (reinterpret_cast<std::uintptr_t>(cells) & 3u) != 0) {
    *cells++ = 0;
    --count;
  }
  auto* words = reinterpret_cast<std::uint32_t*>(cells);
  for (; count >= 4; count -= 4) *words++ = 0;
  cells = reinterpret_cast<HoughCount*>(words);
  while (count-- > 0) *cells++ = 0;
}

// Votes one polarity's points in the pass's kRows rows (contiguous from
// first_row). A cell's count can
// only grow by one, so the first time any cell exceeds the largest count so
// far it equals `next` (= that count + 1): one comparison a vote keeps the
// maximum; *best_pass records the pass in which it was last raised.
void vote(const Terms* begin, const Terms* end, HoughCount* first_row, int pass, std::int32_t* next,
          int* best_pass) {
  std::int32_t want = *next;
  for (const Terms* p = begin; p != end; ++p) {
    const std::int32_t* column = p->column;
    const std::int32_t* row = p->row;
    const std::int32_t* offset = p->offset;
#pragma GCC unroll 8
    for (int k = 0; k < kRows; ++k) {
      const std::int32_t rho = column[k * kStride] + row[k * kStride] + offset[k * kStride];
      HoughCount* cell = first_row + (rho >> kRhoShift);
      const std::int32_t n = *cell + 1;
      *cell = static_cast<HoughCount>(n);
      if (n == want) {
        ++want;
        *best_pass = pass;
      }
    }
  }
  *next = want;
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
  // At most one point per pixel and polarity: what bounds a cell's count
  // below 256 (docs/lines.md).
  for (auto& plane : w.seen) {
    for (std::uint32_t& word : plane) word = 0;
  }
  for (std::int32_t i = 0; i < points.count; ++i) {
    const EdgePoint& e = points.points[i];
    if (!well_formed(e)) return Status::invalid_argument;
    const int pixel = e.py * kImageWidth + e.px;
    std::uint32_t& seen = w.seen[static_cast<int>(e.polarity)][pixel >> 5];
    const std::uint32_t bit = 1u << (pixel & 31);
    if ((seen & bit) != 0) return Status::invalid_argument;
    seen |= bit;
  }
  // Each point's three terms in the pass's first row: left points from the
  // front of `terms`, right points from the back.
  Terms* left_end = w.terms;
  Terms* right_begin = w.terms + kMaxEdgePoints;
  for (std::int32_t i = 0; i < points.count; ++i) {
    const EdgePoint& e = points.points[i];
    const bool horizontal = e.axis == EdgeAxis::horizontal;
    const int j = kOffsets + ((horizontal ? e.x - e.px * kSubpxOne : e.y - e.py * kSubpxOne) >> kEdgeSubpxShift);
    const Terms t{&w.tables[0].column[e.px], &w.tables[0].row[e.py],
                  horizontal ? &w.tables[0].offset_x[j] : &w.tables[0].offset_y[j]};
    if (e.polarity == Polarity::left) {
      *left_end++ = t;
    } else {
      *--right_begin = t;
    }
  }
  const Terms* const lists[kPolarities][2] = {{w.terms, left_end}, {right_begin, w.terms + kMaxEdgePoints}};

  std::int32_t next[kPolarities] = {1, 1};
  int best_pass[kPolarities] = {0, 0};
  for (int pass = 0; pass < kHoughAngles / kRows; ++pass) {
    const int m0 = pass * kRows;
    fill_tables(m0, w.tables);
    for (int p = 0; p < kPolarities; ++p) {
      HoughCount* first = &w.acc[p].cells[m0][0];
      clear_rows(first, kRows * kHoughRhoCells);
      vote(lists[p][0], lists[p][1], first, pass, &next[p], &best_pass[p]);
    }
  }

  // The maximum first appeared in best_pass: no earlier row reaches it, so
  // the first such cell of that pass in raster order is the peak.
  for (int p = 0; p < kPolarities; ++p) {
    const std::int32_t votes = next[p] - 1;
    HoughPeak peak{votes, 0, 0};
    const HoughCount* cell = &w.acc[p].cells[best_pass[p] * kRows][0];
    if (votes > 0) {
      while (*cell != votes) ++cell;  // it is there
      const auto index = static_cast<std::int32_t>(cell - &w.acc[p].cells[0][0]);
      peak.m = index / kHoughRhoCells;
      peak.rho = index % kHoughRhoCells + kHoughRhoMin;
    }
    peaks[p] = peak;
  }
  return Status::ok;
}

}  // namespace turf
