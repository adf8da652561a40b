// A study for the fast Hough (thesis sec. 7.2.2; the performance issue), on
// the host: if each edge point voted only the angles near its own edge's
// normal, how often would the frame's readings stay those of the full Hough?
//
//   build/host/hough_window_study [STRIDE [RADIUS_PX | sobel]]   (make build/host/hough_window_study)
//
// Every STRIDE-th frame of build/corpus.pack (default 1: all 2,703), the
// default rules. A point's normal is estimated from the points of its
// polarity within RADIUS_PX (default 2.5) of it: the principal axis of their
// positions (in double; no estimate from fewer than 3 points: such a point
// votes every angle); or, with `sobel`, the direction of the Sobel gradient
// of Y at its pixel (the border pixels repeated; none where it is 0). The windowed vote counts a point at angle m when m is
// within +-w of its estimate (m modulo 90, 2 deg a step), with the core's rho
// (kHoughTrig, rounded half up); its peak is the first largest cell in (m,
// rho) order, as hough_transform's. "Refined" then counts every point exactly
// at the windowed peak's angle +-2 and takes that band's peak. Each peak goes
// through segment_from_peak and observe_segment; a reading agrees with the
// full Hough's when both are unusable, or both usable with lambda within 1 mm
// and zeta within 0.1 deg (the test). Printed for each w: the share
// of peaks at the same cell, of readings that agree, of frames whose readings
// all agree, and the votes against the full Hough's 90 a point; then the same
// shares for the core's hough_transform_windowed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "frame_pack.hpp"
#include "turf/lines.hpp"
#include "turf/tables.hpp"

namespace {

using namespace turf;

constexpr int kWindows[] = {2, 4, 6, 8, 10};
constexpr int kWindowCount = sizeof kWindows / sizeof kWindows[0];
constexpr int kRefineHalf = 2;  // the refinement's angles either side of the windowed peak

// The core's rho of a point at angle m: (x c + y s) / 2^18 in 1/16 px and
// q14, rounded half up (hough_transform.cpp).
int rho_of(const EdgePoint& e, int m) {
  const long long x16 = e.x >> kEdgeSubpxShift, y16 = e.y >> kEdgeSubpxShift;
  return static_cast<int>((x16 * kHoughTrig.cos[m] + y16 * kHoughTrig.sin[m] + (1 << 17)) >> 18);
}

int row_of_deg(double deg) { return static_cast<int>(std::lround(std::fmod(deg + 360, 180) / 2)) % kHoughAngles; }

// Each point's normal from the Sobel gradient of Y at its pixel, as
// estimate_normals gives it.
std::vector<int> sobel_normals(const Frame& f, const EdgePoints& points) {
  const auto at = [&f](int x, int y) {
    return static_cast<double>(f.y[std::clamp(y, 0, kImageHeight - 1)][std::clamp(x, 0, kImageWidth - 1)]);
  };
  std::vector<int> m(static_cast<std::size_t>(points.count), -1);
  for (int i = 0; i < points.count; ++i) {
    const int x = points.points[i].px, y = points.points[i].py;
    const double gx = at(x + 1, y - 1) + 2 * at(x + 1, y) + at(x + 1, y + 1) - at(x - 1, y - 1) - 2 * at(x - 1, y) -
                      at(x - 1, y + 1);
    const double gy = at(x - 1, y + 1) + 2 * at(x, y + 1) + at(x + 1, y + 1) - at(x - 1, y - 1) - 2 * at(x, y - 1) -
                      at(x + 1, y - 1);
    if (gx != 0 || gy != 0) m[static_cast<std::size_t>(i)] = row_of_deg(std::atan2(gy, gx) * 180 / M_PI);
  }
  return m;
}

// Each point's normal as an angle index 0..89, or -1 without an estimate.
std::vector<int> estimate_normals(const EdgePoints& points, double radius) {
  std::vector<int> m(static_cast<std::size_t>(points.count), -1);
  for (int i = 0; i < points.count; ++i) {
    const EdgePoint& a = points.points[i];
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    int n = 0;
    for (int j = 0; j < points.count; ++j) {
      const EdgePoint& b = points.points[j];
      const double dx = (b.x - a.x) / 256.0, dy = (b.y - a.y) / 256.0;
      if (b.polarity != a.polarity || dx * dx + dy * dy > radius * radius) continue;
      sx += dx, sy += dy, sxx += dx * dx, syy += dy * dy, sxy += dx * dy, ++n;
    }
    if (n < 3) continue;
    const double cxx = sxx / n - sx * sx / (n * n), cyy = syy / n - sy * sy / (n * n);
    const double cxy = sxy / n - sx * sy / (n * n);
    m[static_cast<std::size_t>(i)] = row_of_deg((0.5 * std::atan2(2 * cxy, cxx - cyy) + M_PI / 2) * 180 / M_PI);
  }
  return m;
}

// The first largest cell (in (m, rho) order) of the angles m_first ..
// m_first + m_count - 1 (modulo 90), each point i of the polarity voting at m
// where admit(i, m); the votes added to *votes.
template <typename Admit>
HoughPeak peak_of(const EdgePoints& points, int polarity, int m_first, int m_count, Admit admit, long* votes) {
  std::vector<int> acc(static_cast<std::size_t>(m_count * kHoughRhoCells), 0);
  for (int i = 0; i < points.count; ++i) {
    if (static_cast<int>(points.points[i].polarity) != polarity) continue;
    for (int k = 0; k < m_count; ++k) {
      const int m = (m_first + k + kHoughAngles) % kHoughAngles;
      if (!admit(i, m)) continue;
      ++acc[static_cast<std::size_t>(k * kHoughRhoCells + rho_of(points.points[i], m) - kHoughRhoMin)];
      ++*votes;
    }
  }
  HoughPeak best{0, 0, 0};
  for (int k = 0; k < m_count; ++k) {
    const int m = (m_first + k + kHoughAngles) % kHoughAngles;
    for (int r = 0; r < kHoughRhoCells; ++r) {
      const HoughPeak c{acc[static_cast<std::size_t>(k * kHoughRhoCells + r)], m, r + kHoughRhoMin};
      const bool earlier = c.m < best.m || (c.m == best.m && c.rho < best.rho);
      if (c.votes > best.votes || (c.votes == best.votes && c.votes > 0 && earlier)) best = c;
    }
  }
  return best;
}

struct Reading {
  bool usable;
  LineObservation o;
};
Reading reading_of(const EdgePoints& points, int polarity, const HoughPeak& peak, const CameraTransform& transform,
                   const CameraModel& model) {
  Reading r{false, {}};
  LineSegment seg{};
  if (segment_from_peak(points, static_cast<Polarity>(polarity), peak, kDefaultLineParams, &seg) != Status::ok) {
    return r;
  }
  r.usable = observe_segment(seg, transform, model, kDefaultLineParams, &r.o) == Status::ok && r.o.status == Status::ok;
  return r;
}
bool agree(const Reading& a, const Reading& b) {
  if (a.usable != b.usable) return false;
  if (!a.usable) return true;
  const double dzeta = std::fabs(static_cast<double>((a.o.zeta - b.o.zeta).signed_bam())) * 360.0 / 4294967296.0;
  return std::abs(a.o.lambda - b.o.lambda) <= kMmOne && dzeta <= 0.1;
}
bool same_cell(const HoughPeak& a, const HoughPeak& b) { return a.votes == b.votes && a.m == b.m && a.rho == b.rho; }

struct Tally {
  long peaks = 0, frames = 0, points = 0;
  long cell[kWindowCount] = {}, reading[kWindowCount] = {}, frame[kWindowCount] = {};
  long refined_cell[kWindowCount] = {}, refined_reading[kWindowCount] = {}, refined_frame[kWindowCount] = {};
  long votes[kWindowCount] = {}, refine_votes[kWindowCount] = {};
};

// One frame's peaks, each window, into the tally.
void study_frame(const EdgePoints& points, const HoughPeak full[kPolarities], const CameraTransform& transform,
                 const CameraModel& model, const Frame* sobel_of, double radius, Tally* t) {
  const std::vector<int> normal = sobel_of != nullptr ? sobel_normals(*sobel_of, points) : estimate_normals(points, radius);
  bool frame_ok[kWindowCount], refined_ok[kWindowCount];
  for (int w = 0; w < kWindowCount; ++w) frame_ok[w] = refined_ok[w] = true;
  for (int p = 0; p < kPolarities; ++p) {
    if (full[p].votes == 0) continue;
    ++t->peaks;
    const Reading want = reading_of(points, p, full[p], transform, model);
    for (int w = 0; w < kWindowCount; ++w) {
      const auto in_window = [&](int i, int m) {
        const int e = normal[static_cast<std::size_t>(i)];
        const int d = std::abs(m - e);
        return e < 0 || (d < kHoughAngles - d ? d : kHoughAngles - d) <= kWindows[w];
      };
      const HoughPeak fast = peak_of(points, p, 0, kHoughAngles, in_window, &t->votes[w]);
      const HoughPeak refined = peak_of(points, p, fast.m - kRefineHalf, 2 * kRefineHalf + 1,
                                        [](int, int) { return true; }, &t->refine_votes[w]);
      const bool fast_agrees = agree(reading_of(points, p, fast, transform, model), want);
      const bool refined_agrees = agree(reading_of(points, p, refined, transform, model), want);
      t->cell[w] += same_cell(fast, full[p]);
      t->refined_cell[w] += same_cell(refined, full[p]);
      t->reading[w] += fast_agrees;
      t->refined_reading[w] += refined_agrees;
      frame_ok[w] = frame_ok[w] && fast_agrees;
      refined_ok[w] = refined_ok[w] && refined_agrees;
    }
  }
  for (int w = 0; w < kWindowCount; ++w) t->frame[w] += frame_ok[w], t->refined_frame[w] += refined_ok[w];
}

double percent(long a, long b) { return b > 0 ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0; }

void print(const Tally& t, bool sobel, double radius) {
  std::printf("%ld frames, %ld peaks, %ld edge points; normals ", t.frames, t.peaks, t.points);
  if (sobel) {
    std::printf("from the Sobel gradient of Y at the point's pixel\n");
  } else {
    std::printf("from the points within %.1f px\n", radius);
  }
  std::printf("%-8s %8s %8s %8s %8s | %8s %8s %8s %8s\n", "window", "cell", "reading", "frame", "votes", "cell",
              "reading", "frame", "votes");
  for (int w = 0; w < kWindowCount; ++w) {
    const double full = static_cast<double>(t.points) * kHoughAngles;
    std::printf("+-%-6d %7.2f%% %7.2f%% %7.2f%% %7.1f%% | %7.2f%% %7.2f%% %7.2f%% %7.1f%%\n", kWindows[w],
                percent(t.cell[w], t.peaks), percent(t.reading[w], t.peaks), percent(t.frame[w], t.frames),
                100.0 * static_cast<double>(t.votes[w]) / full, percent(t.refined_cell[w], t.peaks),
                percent(t.refined_reading[w], t.peaks), percent(t.refined_frame[w], t.frames),
                100.0 * static_cast<double>(t.votes[w] + t.refine_votes[w]) / full);
  }
  std::printf("(left: the windowed vote; right: refined at its angle +-%d, votes including the window's)\n",
              kRefineHalf);
}

}  // namespace

int main(int argc, char** argv) {
  const long stride = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 1;
  const bool sobel = argc > 2 && std::strcmp(argv[2], "sobel") == 0;
  const double radius = argc > 2 && !sobel ? std::strtod(argv[2], nullptr) : 2.5;
  if (argc > 3 || stride < 1 || !(radius > 0 && radius < 20)) {
    std::fprintf(stderr, "usage: hough_window_study [STRIDE >= 1 [RADIUS_PX in (0, 20) | sobel]]\n");
    return 2;
  }
  bench::FramePack pack;
  if (!pack.open("build/corpus.pack")) return 1;
  auto f = std::make_unique<bench::PackedFrame>();
  auto mask = std::make_unique<FieldMask>();
  auto edges = std::make_unique<EdgeWorkspace>();
  auto points = std::make_unique<EdgePoints>();
  auto hough = std::make_unique<HoughWorkspace>();
  Tally t;
  struct {
    long cell = 0, reading = 0, frame = 0;
  } core;
  for (std::uint32_t i = 0; i < pack.count(); i += static_cast<std::uint32_t>(stride)) {
    CameraModel model{};
    CameraTransform transform{};
    HoughPeak full[kPolarities];
    if (!pack.read(i, f.get()) || make_camera_model(kErs1100Camera, f->kind, &model) != Status::ok ||
        camera_transform(kErs1100, f->head(), f->legs, &transform) != Status::ok ||
        make_field_mask(f->frame, mask.get()) != Status::ok ||
        extract_edge_points(f->frame, *mask, kDefaultLineParams, edges.get(), points.get()) != Status::ok ||
        hough_transform(*points, hough.get(), full) != Status::ok) {
      std::fprintf(stderr, "build/corpus.pack: frame %u unusable\n", i);
      return 1;
    }
    ++t.frames;
    t.points += points->count;
    study_frame(*points, full, transform, model, sobel ? &f->frame : nullptr, radius, &t);
    HoughPeak windowed[kPolarities];
    if (hough_transform_windowed(f->frame, *points, hough.get(), windowed) != Status::ok) return 1;
    bool frame_same = true;
    for (int p = 0; p < kPolarities; ++p) {
      if (full[p].votes == 0) continue;
      const bool same = agree(reading_of(*points, p, windowed[p], transform, model),
                              reading_of(*points, p, full[p], transform, model));
      core.cell += same_cell(windowed[p], full[p]);
      core.reading += same;
      frame_same = frame_same && same;
    }
    core.frame += frame_same;
  }
  print(t, sobel, radius);
  std::printf("hough_transform_windowed (Sobel gradient, +-%d rows by voting group, refined +-%d): "
              "cell %.2f%%, reading %.2f%%, frame %.2f%%\n",
              kHoughWindowRows, kHoughRefineRows, percent(core.cell, t.peaks), percent(core.reading, t.peaks),
              percent(core.frame, t.frames));
  return 0;
}
