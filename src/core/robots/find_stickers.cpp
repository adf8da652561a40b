// Thesis sec. 2.4.3, "the robot's centre": the team stickers of the filtered
// C-image grouped into robots, and each robot's centre by the equal-halves
// rule. The grouping (the thesis assumes one robot of a colour): pixels
// within kStickerGapPx of each other (Chebyshev) belong to one robot; the
// kMaxRobotsPerTeam largest groups of kMinStickerPixels or more are robots.
// A team with more than kMaxStickerRuns runs gives none (robots.hpp).
#include <cstdint>

#include "turf/robots.hpp"

namespace turf {

namespace {

using Run = StickerWorkspace::Run;
constexpr int kWords = kImageWidth / 4;
constexpr std::uint8_t kTeamBit[kTeams] = {kCdtRed, kCdtDarkBlue};

// The runs of a team's sticker pixels, in raster order; one scan of the
// planes for both teams, four pixels at a time where none starts or ends a
// run: where every pixel has exactly the teams of the runs open.
struct RunLists {
  Run* runs[kTeams];
  std::int32_t count[kTeams];
  std::int32_t dropped[kTeams];

  void add(int team, int y, int x0, int x1) {
    if (count[team] == kMaxStickerRuns) {
      ++dropped[team];
      return;
    }
    const auto index = static_cast<std::uint16_t>(count[team]);
    runs[team][count[team]++] = Run{static_cast<std::uint8_t>(y), static_cast<std::uint8_t>(x0),
                                    static_cast<std::uint8_t>(x1), index};
  }
};

void scan_runs(const RobotPlanes& planes, RunLists* lists) {
  constexpr std::uint8_t kStickerBits = kCdtRed | kCdtDarkBlue;
  constexpr std::uint32_t kStickers = 0x01010101u * kStickerBits;
  for (int y = 0; y < kImageHeight; ++y) {
    const std::uint8_t* row = planes.c[y];
    int start[kTeams] = {-1, -1};  // the open run's first pixel, or -1
    std::uint8_t open = 0;         // the open runs' team bits
    std::uint32_t open_four = 0;   // the same in four bytes
    for (int w = 0; w < kWords; ++w) {
      std::uint32_t four = 0;
      __builtin_memcpy(&four, __builtin_assume_aligned(row + 4 * w, 4), sizeof four);
      if ((four & kStickers) == open_four) continue;  // as the open runs: nothing starts or ends
      for (int x = 4 * w; x < 4 * w + 4; ++x) {
        const auto here = static_cast<std::uint8_t>(row[x] & kStickerBits);
        if (here == open) continue;
        for (int team = 0; team < kTeams; ++team) {
          const bool on = (here & kTeamBit[team]) != 0;
          if (on && start[team] < 0) start[team] = x;
          if (!on && start[team] >= 0) {
            lists->add(team, y, start[team], x - 1);
            start[team] = -1;
          }
        }
        open = here;
      }
      open_four = 0x01010101u * open;
    }
    for (int team = 0; team < kTeams; ++team) {
      if (start[team] >= 0) lists->add(team, y, start[team], kImageWidth - 1);
    }
  }
}

int find(Run* runs, int i) {
  while (runs[i].parent != i) {
    runs[i].parent = runs[runs[i].parent].parent;  // path halving
    i = runs[i].parent;
  }
  return i;
}

// Groups a team's runs: two runs within kStickerGapPx rows whose columns come
// within kStickerGapPx of each other. The root of a group is its first run.
void group(Run* runs, int n) {
  int first_near = 0;  // the first run within the gap's rows of run i
  for (int i = 0; i < n; ++i) {
    while (runs[first_near].y + kStickerGapPx < runs[i].y) ++first_near;
    for (int j = first_near; j < i; ++j) {
      if (runs[i].x0 > runs[j].x1 + kStickerGapPx || runs[j].x0 > runs[i].x1 + kStickerGapPx) continue;
      const int a = find(runs, i), b = find(runs, j);
      if (a == b) continue;
      runs[a < b ? b : a].parent = static_cast<std::uint16_t>(a < b ? a : b);
    }
  }
}

// The k-th (1-based) smallest coordinate of a histogram's pixels.
int kth(const std::int16_t* histogram, int k) {
  int v = 0;
  for (int seen = histogram[0]; seen < k; seen += histogram[++v]) {
  }
  return v;
}

// A group's bounding box and centre: the median column and row (sec. 2.4.3:
// the lines that split its pixels into equal halves), between the two middle
// pixels when their number is even: on the half-pixel grid.
StickerBlob blob_of(Run* runs, int n, int root, Team team, std::int32_t pixels, StickerWorkspace* ws) {
  for (std::int16_t& v : ws->column) v = 0;
  for (std::int16_t& v : ws->row) v = 0;
  StickerBlob b{team, pixels, kImageWidth, kImageHeight, -1, -1, 0, 0};
  for (int i = root; i < n; ++i) {
    const Run& r = runs[i];
    if (find(runs, i) != root) continue;
    ws->row[r.y] = static_cast<std::int16_t>(ws->row[r.y] + r.x1 - r.x0 + 1);
    ++ws->column[r.x0];
    --ws->column[r.x1 + 1];
    b.x_min = r.x0 < b.x_min ? r.x0 : b.x_min;
    b.x_max = r.x1 > b.x_max ? r.x1 : b.x_max;
    b.y_min = r.y < b.y_min ? r.y : b.y_min;
    b.y_max = r.y > b.y_max ? r.y : b.y_max;
  }
  // The differences summed: the runs over each column (at most 60, a run a row).
  for (int x = 1; x < kImageWidth; ++x) ws->column[x] = static_cast<std::int16_t>(ws->column[x] + ws->column[x - 1]);
  const int lower = (pixels + 1) / 2, upper = pixels / 2 + 1;  // the middle one, or the two middle ones
  b.centre_x = (kth(ws->column, lower) + kth(ws->column, upper)) * (kSubpxOne / 2);
  b.centre_y = (kth(ws->row, lower) + kth(ws->row, upper)) * (kSubpxOne / 2);
  return b;
}

}  // namespace

Status find_stickers(const RobotPlanes& planes, StickerWorkspace* workspace, StickerBlobs* out) noexcept {
  if (workspace == nullptr || out == nullptr) return Status::invalid_argument;
  StickerWorkspace& ws = *workspace;
  RunLists lists{{ws.runs[0], ws.runs[1]}, {0, 0}, {0, 0}};
  scan_runs(planes, &lists);
  std::int32_t count = 0;
  for (int team = 0; team < kTeams; ++team) {
    if (lists.dropped[team] > 0) continue;  // too many runs to be a robot's stickers (robots.hpp)
    Run* runs = ws.runs[team];
    const int n = lists.count[team];
    group(runs, n);
    std::int32_t* pixels = ws.pixels[team];
    for (int i = 0; i < n; ++i) pixels[i] = 0;
    for (int i = 0; i < n; ++i) pixels[find(runs, i)] += runs[i].x1 - runs[i].x0 + 1;
    // The largest groups, ties by their first pixel in raster order.
    int chosen[kMaxRobotsPerTeam];
    int k = 0;
    for (; k < kMaxRobotsPerTeam; ++k) {
      int best = -1;
      for (int i = 0; i < n; ++i) {
        if (pixels[i] < kMinStickerPixels || (best >= 0 && pixels[i] <= pixels[best])) continue;
        bool taken = false;
        for (int c = 0; c < k; ++c) taken = taken || chosen[c] == i;
        if (!taken) best = i;
      }
      if (best < 0) break;
      chosen[k] = best;
    }
    for (int c = 0; c < k; ++c) {
      out->blobs[count++] = blob_of(runs, n, chosen[c], static_cast<Team>(team), pixels[chosen[c]], &ws);
    }
  }
  out->count = count;
  out->runs_dropped = lists.dropped[0] + lists.dropped[1];
  return Status::ok;
}

}  // namespace turf
