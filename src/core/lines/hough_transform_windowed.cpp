// Thesis sec. 7.2.2 (future work): the Hough that votes only the angles near
// each edge point's gradient direction, the peak's angle then re-voted in
// full (lines.hpp; docs/lines.md, "The windowed Hough").
#include <cstdint>

#include "hough_kernel.hpp"
#include "turf/lines.hpp"

namespace turf {

using namespace hough_kernel;

namespace {

constexpr int kNoRow = kHoughAngles;      // the bucket of points without a gradient row
constexpr int kBuckets = kHoughAngles + 1;

// The Sobel gradient of Y at (x, y), the border pixels repeated, and its
// row (hough_kernel::nearest_row); kNoRow where it is 0.
int sobel_row(const Frame& f, int x, int y) {
  const std::uint8_t* at = &f.y[y][x];
  const int l = x > 0 ? -1 : 0, r = x < kImageWidth - 1 ? 1 : 0;  // neighbours' offsets
  const int u = y > 0 ? -kImageWidth : 0, d = y < kImageHeight - 1 ? kImageWidth : 0;
  const std::int32_t gx = (at[u + r] + 2 * at[r] + at[d + r]) - (at[u + l] + 2 * at[l] + at[d + l]);
  const std::int32_t gy = (at[d + l] + 2 * at[d] + at[d + r]) - (at[u + l] + 2 * at[u] + at[u + r]);
  return gx == 0 && gy == 0 ? kNoRow : nearest_row(gx, gy);
}

// The points of polarity p to vote in the rows r0 .. r1: gradient row within
// kHoughWindowRows of them (modulo 90) or none. Bucket kNoRow follows bucket
// 89, so the part of a window that wraps below 0 runs on into it.
struct Window {
  const Terms* begin[2];
  const Terms* end[2];
  bool empty() const { return begin[0] == end[0] && begin[1] == end[1]; }
};
Window window_of(const HoughWorkspace& w, int p, int r0, int r1) {
  const std::int16_t* f = w.first[p];
  const Terms* t = w.terms;
  const int a = r0 - kHoughWindowRows, b = r1 + kHoughWindowRows + 1;  // rows [a, b)
  if (a >= 0 && b <= kHoughAngles) return Window{{t + f[a], t + f[kNoRow]}, {t + f[b], t + f[kBuckets]}};
  const int first = a < 0 ? a + kHoughAngles : a, end = b > kHoughAngles ? b - kHoughAngles : b;
  return Window{{t + f[first], t + f[0]}, {t + f[kBuckets], t + f[end]}};
}

template <int kPassPairs, bool kVoteAngle, bool kVoteMirror>
void vote_window(const Window& v, HoughCount* first, HoughCount* second, std::int32_t* want) {
  for (int k = 0; k < 2; ++k) vote<kPassPairs, kVoteAngle, kVoteMirror>(v.begin[k], v.end[k], first, second, want);
}

// Each point checked and its gradient row found (none without a frame); the
// terms sorted by polarity, then gradient row (a counting sort), into
// w->first's buckets.
bool sort_points(const Frame* frame, const EdgePoints& points, HoughWorkspace* w) {
  clear_seen(w);
  for (auto& f : w->first) {
    for (std::int16_t& n : f) n = 0;
  }
  for (std::int32_t i = 0; i < points.count; ++i) {
    const EdgePoint& e = points.points[i];
    if (!take_point(e, w)) return false;
    const int g = frame != nullptr ? sobel_row(*frame, e.px, e.py) : kNoRow;
    w->gradient_row[i] = static_cast<std::uint8_t>(g);
    ++w->first[static_cast<int>(e.polarity)][g + 1];
  }
  std::int16_t base = 0;
  for (auto& f : w->first) {
    f[0] = base;
    for (int g = 1; g <= kBuckets; ++g) f[g] = static_cast<std::int16_t>(f[g] + f[g - 1]);
    base = f[kBuckets];
  }
  for (std::int32_t i = 0; i < points.count; ++i) {
    const EdgePoint& e = points.points[i];
    w->terms[w->first[static_cast<int>(e.polarity)][w->gradient_row[i]]++] = terms_of(e, w);
  }
  // Each bucket's start moved to its end: back by one bucket.
  base = 0;
  for (auto& f : w->first) {
    for (int g = kBuckets; g > 0; --g) f[g] = f[g - 1];
    f[0] = base;
    base = f[kBuckets];
  }
  return true;
}

// A pass's two groups for polarity p (the mirror group empty for a lone angle).
struct PassWindows {
  Window group[2];
  bool empty() const { return group[0].empty() && group[1].empty(); }
};
PassWindows windows_of(const HoughWorkspace& w, const Pass& ps, int p) {
  const int m1 = kHoughAngles - ps.m0 - ps.pairs + 1;  // the mirror group's first row
  return PassWindows{{window_of(w, p, ps.m0, ps.m0 + ps.pairs - 1),
                      ps.mirror ? window_of(w, p, m1, m1 + ps.pairs - 1) : Window{{}, {}}}};
}

// One pass's windowed votes in `acc`; the pass's level, as hough_transform's.
// paired: every point in both groups (no frame), voted a pair at a time.
std::int32_t vote_pass(const Pass& ps, const PassWindows& v, bool paired, HoughAccumulator* acc, std::int32_t best) {
  HoughCount* first = &acc->cells[ps.m0][0];
  HoughCount* second = ps.mirror ? &acc->cells[kHoughAngles - ps.m0 - ps.pairs + 1][0] : nullptr;
  const std::int32_t start = best > 0 ? best : 1;
  std::int32_t want = start;
  clear_rows(first, ps.pairs * kHoughRhoCells);
  if (ps.mirror && paired) {
    clear_rows(second, ps.pairs * kHoughRhoCells);
    vote_window<kPairs, true, true>(v.group[0], first, second, &want);
  } else if (ps.mirror) {
    clear_rows(second, ps.pairs * kHoughRhoCells);
    vote_window<kPairs, true, false>(v.group[0], first, nullptr, &want);
    vote_window<kPairs, false, true>(v.group[1], nullptr, second, &want);
  } else {
    vote_window<1, true, false>(v.group[0], first, nullptr, &want);
  }
  return want > start ? want - 1 : 0;
}

// Every point of polarity p voted in full at the windowed peak's m +-
// kHoughRefineRows; the first largest cell of those rows in (m, rho) order.
HoughPeak refine(const HoughPeak& windowed, int p, HoughWorkspace* w) {
  const Terms* begin = w->terms + w->first[p][0];
  const Terms* end = w->terms + w->first[p][kBuckets];
  std::int32_t best = 0, level[2 * kHoughRefineRows + 1];
  int rows[2 * kHoughRefineRows + 1];
  for (int d = 0; d <= 2 * kHoughRefineRows; ++d) {
    const int m = (windowed.m - kHoughRefineRows + d + kHoughAngles) % kHoughAngles;
    rows[d] = m;
    fill_tables(Pass{m, 1, false}, w->tables);
    HoughCount* cells = &w->acc[p].cells[m][0];
    clear_rows(cells, kHoughRhoCells);
    const std::int32_t start = best > 0 ? best : 1;
    std::int32_t want = start;
    vote<1, true, false>(begin, end, cells, nullptr, &want);
    level[d] = want > start ? want - 1 : 0;
    if (level[d] > best) best = level[d];
  }
  int m = kHoughAngles;
  for (int d = 0; d <= 2 * kHoughRefineRows; ++d) {
    if (level[d] == best && rows[d] < m) m = rows[d];
  }
  HoughPeak peak{best, m, 0};
  (void)peak_in_row(w->acc[p], m, best, &peak);  // a row at level best holds best
  return peak;
}

}  // namespace

// Both Houghs (hough_kernel.hpp): without a frame every point is in every
// window and nothing is refined, which is the full Hough.
Status hough_kernel::vote_windows(const Frame* frame, const EdgePoints& points, HoughWorkspace* workspace,
                                  HoughPeak peaks[kPolarities]) noexcept {
  if (workspace == nullptr || peaks == nullptr || points.count < 0 || points.count > kMaxEdgePoints) {
    return Status::invalid_argument;
  }
  HoughWorkspace& w = *workspace;
  if (!sort_points(frame, points, &w)) return Status::invalid_argument;
  const bool full = frame == nullptr;  // every row cleared and voted, as the thesis's accumulators
  std::int32_t best[kPolarities] = {0, 0};
  std::int32_t level[kPolarities][kPasses];
  // As hough_transform's passes, each point only in the groups of its
  // window; a pass no point votes in is not written (its level 0).
  for (int pass = 0; pass < kPasses; ++pass) {
    const Pass ps = pass_of(pass);
    const PassWindows v[kPolarities] = {windows_of(w, ps, 0), windows_of(w, ps, 1)};
    if (full || !v[0].empty() || !v[1].empty()) fill_tables(ps, w.tables);
    for (int p = 0; p < kPolarities; ++p) {
      level[p][pass] = full || !v[p].empty() ? vote_pass(ps, v[p], full, &w.acc[p], best[p]) : 0;
      if (level[p][pass] > best[p]) best[p] = level[p][pass];
    }
  }
  for (int p = 0; p < kPolarities; ++p) {
    const HoughPeak peak = best[p] > 0 ? first_peak(w.acc[p], level[p], best[p]) : HoughPeak{0, 0, 0};
    peaks[p] = best[p] > 0 && !full ? refine(peak, p, &w) : peak;
  }
  return Status::ok;
}

Status hough_transform_windowed(const Frame& frame, const EdgePoints& points, HoughWorkspace* workspace,
                                HoughPeak peaks[kPolarities]) noexcept {
  return hough_kernel::vote_windows(&frame, points, workspace, peaks);
}

}  // namespace turf
