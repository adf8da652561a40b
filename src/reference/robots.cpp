#include "reference/robots.hpp"

#include <algorithm>
#include <cmath>

namespace turf {
namespace ref {

namespace {

bool inside(int x, int y) { return x >= 0 && x < kImageWidth && y >= 0 && y < kImageHeight; }
int clampi(int v, int lo, int hi) { return v < lo ? lo : v > hi ? hi : v; }

}  // namespace

Planes median_filter(const Frame& frame) {
  Planes out(kImageHeight, std::vector<std::uint8_t>(kImageWidth, 0));
  const std::uint8_t bits[3] = {kCdtRed, kCdtDarkBlue, kCdtDarkGreen};
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      for (std::uint8_t bit : bits) {
        int n = 0;  // of the 9 pixels around (x, y), the image's border repeated outside it
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int u = clampi(x + dx, 0, kImageWidth - 1), v = clampi(y + dy, 0, kImageHeight - 1);
            n += (frame.c[v][u] & bit) != 0;
          }
        }
        if (n >= 5) out[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] |= bit;
      }
    }
  }
  return out;
}

Planes from_core(const RobotPlanes& planes) {
  Planes out(kImageHeight, std::vector<std::uint8_t>(kImageWidth, 0));
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) out[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = planes.c[y][x];
  }
  return out;
}

namespace {

constexpr std::uint8_t kTeamBits[kTeams] = {kCdtRed, kCdtDarkBlue};

// A team's runs: the rows' stretches of its sticker pixels.
int runs_of(const Planes& planes, int team) {
  int runs = 0;
  for (int y = 0; y < kImageHeight; ++y) {
    const std::vector<std::uint8_t>& row = planes[static_cast<std::size_t>(y)];
    for (int x = 0; x < kImageWidth; ++x) {
      const bool on = (row[static_cast<std::size_t>(x)] & kTeamBits[team]) != 0;
      runs += on && (x == 0 || (row[static_cast<std::size_t>(x - 1)] & kTeamBits[team]) == 0) ? 1 : 0;
    }
  }
  return runs;
}

}  // namespace

int sticker_runs_dropped(const Planes& planes) {
  int dropped = 0;
  for (int team = 0; team < kTeams; ++team) dropped += std::max(0, runs_of(planes, team) - kMaxStickerRuns);
  return dropped;
}

std::vector<BlobD> find_stickers(const Planes& planes) {
  std::vector<BlobD> out;
  for (int team = 0; team < kTeams; ++team) {
    const auto on = [&](int x, int y) {
      return (planes[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] & kTeamBits[team]) != 0;
    };
    // More runs than the core holds: no blob (robots.hpp).
    if (runs_of(planes, team) > kMaxStickerRuns) continue;
    // Flood fill: sticker pixels within kStickerGapPx (Chebyshev) are one robot.
    std::vector<int> label(kImageWidth * kImageHeight, -1);
    struct Group {
      std::vector<int> xs, ys;  // its pixels
    };
    std::vector<Group> groups;
    for (int y = 0; y < kImageHeight; ++y) {
      for (int x = 0; x < kImageWidth; ++x) {
        if (!on(x, y) || label[static_cast<std::size_t>(y * kImageWidth + x)] >= 0) continue;
        const int id = static_cast<int>(groups.size());
        groups.emplace_back();
        std::vector<int> stack = {y * kImageWidth + x};
        label[static_cast<std::size_t>(stack[0])] = id;
        while (!stack.empty()) {
          const int p = stack.back();
          stack.pop_back();
          const int px = p % kImageWidth, py = p / kImageWidth;
          groups[static_cast<std::size_t>(id)].xs.push_back(px);
          groups[static_cast<std::size_t>(id)].ys.push_back(py);
          for (int v = py - kStickerGapPx; v <= py + kStickerGapPx; ++v) {
            for (int u = px - kStickerGapPx; u <= px + kStickerGapPx; ++u) {
              if (!inside(u, v) || !on(u, v) || label[static_cast<std::size_t>(v * kImageWidth + u)] >= 0) continue;
              label[static_cast<std::size_t>(v * kImageWidth + u)] = id;
              stack.push_back(v * kImageWidth + u);
            }
          }
        }
      }
    }
    // The largest groups (ties: the first found, i.e. first in raster order).
    std::vector<int> order;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (static_cast<int>(groups[g].xs.size()) >= kMinStickerPixels) order.push_back(static_cast<int>(g));
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return groups[static_cast<std::size_t>(a)].xs.size() > groups[static_cast<std::size_t>(b)].xs.size();
    });
    for (std::size_t k = 0; k < order.size() && k < static_cast<std::size_t>(kMaxRobotsPerTeam); ++k) {
      Group g = groups[static_cast<std::size_t>(order[k])];
      std::sort(g.xs.begin(), g.xs.end());
      std::sort(g.ys.begin(), g.ys.end());
      const std::size_t n = g.xs.size();
      // The lines splitting the pixels into equal halves: the median, or the
      // middle of the two middle ones.
      const std::size_t lower = (n + 1) / 2 - 1, upper = n / 2;
      out.push_back(BlobD{static_cast<Team>(team), static_cast<int>(n), g.xs.front(), g.ys.front(), g.xs.back(),
                          g.ys.back(), (g.xs[lower] + g.xs[upper]) / 2.0, (g.ys[lower] + g.ys[upper]) / 2.0});
    }
  }
  return out;
}

SearchD search_foot(const Frame& frame, const Planes& planes, double centre_x, double centre_y, double phi_deg) {
  SearchD s{};
  // phi to the nearest 2 deg (half up), cos and sin from the Hough's table.
  int k = static_cast<int>(std::floor(phi_deg / 2.0 + 0.5));
  if (k == -kHoughAngles) k = kHoughAngles;
  s.phi_step = k;
  const int m = std::abs(k);
  const double c = m >= kHoughAngles ? -1.0 : kHoughTrig.cos[m] / 16384.0;
  const double sn = m >= kHoughAngles ? 0.0 : (k < 0 ? -1 : 1) * kHoughTrig.sin[m] / 16384.0;
  s.step_x = -sn;
  s.step_y = c;
  const auto pixel = [](double v) { return static_cast<int>(std::floor(v + 0.5)); };
  int best_found = -1, best_border = -1;
  for (int i = 0; i < kFootSearches; ++i) {
    const int u = i - kFootSearchHalfWidth;
    const double x0 = centre_x + u * c, y0 = centre_y + u * sn;  // eq. 2.4.1
    s.start_x[i] = x0;
    s.start_y[i] = y0;
    if (!inside(pixel(x0), pixel(y0))) {
      s.result[i] = SearchResult::outside;
      continue;
    }
    s.result[i] = SearchResult::border;
    for (int t = 0;; ++t) {  // along (-sin phi, cos phi)
      const double x = x0 - t * sn, y = y0 + t * c;
      if (!inside(pixel(x), pixel(y))) break;
      s.pixel_x[i] = pixel(x);
      s.pixel_y[i] = pixel(y);
      s.distance[i] = t;
      if (planes[static_cast<std::size_t>(pixel(y))][static_cast<std::size_t>(pixel(x))] & kCdtDarkGreen) {
        s.result[i] = SearchResult::found;
        break;
      }
    }
    int& best = s.result[i] == SearchResult::found ? best_found : best_border;
    if (best < 0 || s.distance[i] > s.distance[best]) best = i;
  }
  s.found = best_found >= 0;
  s.chosen = s.found ? best_found : best_border;
  s.foot_x = s.pixel_x[s.chosen];  // u = 0, the centre, was searched
  s.foot_y = s.pixel_y[s.chosen];
  // Where the carpet begins in the unfiltered C-image, going back up the search.
  int t = s.distance[s.chosen];
  while (s.found && t > 0) {
    const int x = pixel(s.start_x[s.chosen] + (t - 1) * s.step_x), y = pixel(s.start_y[s.chosen] + (t - 1) * s.step_y);
    if (!inside(x, y) || !(frame.c[y][x] & kCdtDarkGreen)) break;
    --t;
  }
  s.carpet_distance = t;
  return s;
}

FootObservationD observe_foot(const SearchD& search, FootRule rule, const Transform& transform,
                          const CameraConstants& camera, CameraKind kind) {
  // The first dark-green pixel's centre, or (FootRule::edge) the point half
  // a step before the carpet's first sample in the unfiltered C-image, where
  // the carpet begins; the image point on the core's 1/256 px grid.
  double x = search.foot_x, y = search.foot_y;
  if (rule == FootRule::edge && search.found) {
    const int i = search.chosen;
    const auto grid = [](double v) { return std::floor(v * 256.0 + 0.5) / 256.0; };
    x = grid(search.start_x[i] + (search.carpet_distance - 0.5) * search.step_x);
    y = grid(search.start_y[i] + (search.carpet_distance - 0.5) * search.step_y);
  }
  FootObservationD o{Status::ok, 0, 0, 0};
  o.status = ground_point(transform, camera, kind, x, y, &o.x_mm, &o.y_mm);
  if (o.status == Status::ok) o.distance_mm = std::hypot(o.x_mm, o.y_mm);
  return o;
}

}  // namespace ref
}  // namespace turf
