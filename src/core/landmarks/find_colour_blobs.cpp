// docs/landmarks.md, "Blobs": the pillar colours' runs, grouped by
// union-find over 8-connected runs of one colour in adjacent rows, and each
// group's statistics gathered from its runs' closed-form sums (CMVision).
#include <cstdint>

#include "turf/landmarks.hpp"

namespace turf {

namespace {

using Run = ColourWorkspace::Run;
constexpr int kWords = kImageWidth / 4;
static_assert(kImageWidth % 8 == 0, "scan_row reads a row two 4-pixel words at a time");
constexpr std::uint32_t kColourWord = 0x01010101u * kLandmarkColourBits;

struct RunStore {
  Run* runs;
  std::int32_t count;
  std::int32_t dropped;
  std::int16_t open[kLandmarkColours];  // the open run's index, -1 when it was dropped

  void start(int colour, int y, int x) {
    if (count == kMaxColourRuns) {
      ++dropped;
      open[colour] = -1;
      return;
    }
    open[colour] = static_cast<std::int16_t>(count);
    runs[count] = Run{static_cast<std::uint8_t>(y), static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(x),
                      static_cast<std::uint8_t>(colour), static_cast<std::uint16_t>(count), -1};
    ++count;
  }
  void end(int colour, int x_last) {
    if (open[colour] >= 0) runs[open[colour]].x1 = static_cast<std::uint8_t>(x_last);
  }
};

// The colours' bits changing at pixel x of row y: runs start and end there
// (in colour order, so that a row's runs are stored by x0, then colour).
void change(RunStore* store, int y, int x, std::uint8_t was, std::uint8_t now) {
  const auto flips = static_cast<std::uint8_t>(was ^ now);
  for (int k = 0; k < kLandmarkColours; ++k) {
    if ((flips & kLandmarkColour[k]) == 0) continue;
    if ((was & kLandmarkColour[k]) != 0) {
      store->end(k, x - 1);
    } else {
      store->start(k, y, x);
    }
  }
}

std::uint32_t four_pixels(const std::uint8_t* row, int w) {
  std::uint32_t four = 0;
  __builtin_memcpy(&four, __builtin_assume_aligned(row + 4 * w, 4), sizeof four);
  return four;
}

// One row's runs, four pixels at a time where none starts or ends (most
// rows have no pillar colour at all: one pass over their words says so).
void scan_row(const std::uint8_t* row, int y, RunStore* store) {
  std::uint32_t any = 0;
  for (int w = 0; w < kWords; w += 2) any |= four_pixels(row, w) | four_pixels(row, w + 1);
  if ((any & kColourWord) == 0) return;
  std::uint8_t open = 0;
  std::uint32_t open_four = 0;  // open in each byte
  for (int w = 0; w < kWords; ++w) {
    if ((four_pixels(row, w) & kColourWord) == open_four) continue;
    for (int x = 4 * w; x < 4 * w + 4; ++x) {
      const auto here = static_cast<std::uint8_t>(row[x] & kLandmarkColourBits);
      if (here != open) change(store, y, x, open, here);
      open = here;
    }
    open_four = 0x01010101u * open;
  }
  change(store, y, kImageWidth, open, 0);
}

int find(Run* runs, int i) {
  while (runs[i].parent != i) {
    runs[i].parent = runs[runs[i].parent].parent;  // path halving
    i = runs[i].parent;
  }
  return i;
}

// Unites each run with the 8-connected runs of its colour in the row above
// ([above, row) of the store); the root of a group is its first run.
void unite_rows(Run* runs, int above, int row, int end) {
  for (int i = row; i < end; ++i) {
    for (int j = above; j < row; ++j) {
      if (runs[j].colour != runs[i].colour || runs[j].x0 > runs[i].x1 + 1 || runs[i].x0 > runs[j].x1 + 1) continue;
      const int a = find(runs, i), b = find(runs, j);
      if (a != b) runs[a < b ? b : a].parent = static_cast<std::uint16_t>(a < b ? a : b);
    }
  }
}

// Sum of k^2 for k = 0 .. n (n >= -1).
constexpr std::int32_t sum_of_squares(std::int32_t n) { return n * (n + 1) * (2 * n + 1) / 6; }

void add_run(const Run& r, ColourBlob* b) {
  const std::int32_t len = r.x1 - r.x0 + 1, sx = (r.x0 + r.x1) * len / 2;
  b->pixels += len;
  b->sum_x += sx;
  b->sum_y += r.y * len;
  b->sum_xx += sum_of_squares(r.x1) - sum_of_squares(r.x0 - 1);
  b->sum_yy += r.y * r.y * len;
  b->sum_xy += r.y * sx;
  b->x_min = r.x0 < b->x_min ? r.x0 : b->x_min;
  b->x_max = r.x1 > b->x_max ? r.x1 : b->x_max;
  b->y_min = r.y < b->y_min ? r.y : b->y_min;
  b->y_max = r.y > b->y_max ? r.y : b->y_max;
}

// The groups of kMinBlobPixels or more, in the order of their roots: the
// pixel counts first (in the roots' blob fields), then each group's blob.
// A root is its group's first run (unite_rows keeps the smaller index), so
// every parent precedes its run: in index order, one step reaches the root.
void gather(Run* runs, int n, ColourBlobs* out) {
  for (int i = 0; i < n; ++i) {
    runs[i].parent = runs[runs[i].parent].parent;
    runs[i].blob = 0;
    Run& root = runs[runs[i].parent];
    root.blob = static_cast<std::int16_t>(root.blob + runs[i].x1 - runs[i].x0 + 1);
  }
  for (int i = 0; i < n; ++i) {
    const int root = runs[i].parent;
    if (root == i) {
      const bool big = runs[i].blob >= kMinBlobPixels;
      if (big && out->count == kMaxColourBlobs) ++out->blobs_dropped;
      if (!big || out->count == kMaxColourBlobs) {
        runs[i].blob = -1;
        continue;
      }
      out->blobs[out->count] = ColourBlob{kLandmarkColour[runs[i].colour], 0, kImageWidth, kImageHeight, -1, -1,
                                          0, 0, 0, 0, 0};
      runs[i].blob = static_cast<std::int16_t>(out->count++);
    } else {
      runs[i].blob = runs[root].blob;
    }
    if (runs[i].blob >= 0) add_run(runs[i], &out->blobs[runs[i].blob]);
  }
}

}  // namespace

Status find_colour_blobs(const Frame& frame, ColourWorkspace* workspace, ColourBlobs* out) noexcept {
  if (workspace == nullptr || out == nullptr) return Status::invalid_argument;
  RunStore store{workspace->runs, 0, 0, {-1, -1, -1, -1}};
  int above = 0;
  for (int y = 0; y < kImageHeight; ++y) {
    const int row = store.count;
    scan_row(frame.c[y], y, &store);
    unite_rows(store.runs, above, row, store.count);
    above = row;
  }
  out->count = 0;
  out->runs_dropped = store.dropped;
  out->blobs_dropped = 0;
  gather(store.runs, store.count, out);
  return Status::ok;
}

}  // namespace turf
