// Thesis sec. 2.4.3: from 41 start points on the field-parallel line
// through a robot's centre, down the image along (-sin phi, cos phi) to the
// first dark-green pixel; the farthest one is where the robot stands.
#include <cstdint>

#include "core/camera/tilt_trig_kernel.hpp"
#include "turf/robots.hpp"
#include "turf/tables.hpp"

namespace turf {

namespace {

constexpr px_q14 kHalf = px_q14{1} << (kPxQ14Shift - 1);
constexpr int kSubpxToQ14 = kPxQ14Shift - kSubpxShift;  // 6

// The pixel holding a point in 1/16384 px, rounded half up, from the point
// plus half a pixel; false outside the image (one unsigned compare a side).
bool pixel_of_shifted(px_q14 x_plus_half, px_q14 y_plus_half, int* px, int* py) {
  *px = x_plus_half >> kPxQ14Shift;
  *py = y_plus_half >> kPxQ14Shift;
  return static_cast<unsigned>(*px) < unsigned{kImageWidth} && static_cast<unsigned>(*py) < unsigned{kImageHeight};
}
bool pixel_of(px_q14 x, px_q14 y, int* px, int* py) { return pixel_of_shifted(x + kHalf, y + kHalf, px, py); }

}  // namespace

Status search_foot(const Frame& frame, const RobotPlanes& planes, const StickerBlob& blob, Angle phi,
                   FootSearch* out) noexcept {
  if (out == nullptr || blob.centre_x < 0 || blob.centre_x > (kImageWidth - 1) * kSubpxOne || blob.centre_y < 0 ||
      blob.centre_y > (kImageHeight - 1) * kSubpxOne) {
    return Status::invalid_argument;
  }
  FootSearch& f = *out;
  const int k = tilt::step_of(phi);
  f.phi_step = k;
  std::int32_t c = 0, s = 0;
  tilt::trig_of_step(k, &c, &s);
  // Eq. 2.4.1 with (c, s) in q14 and the centre in 1/16384 px: exact sums.
  const px_q14 cx = blob.centre_x * (1 << kSubpxToQ14), cy = blob.centre_y * (1 << kSubpxToQ14);
  const px_q14 step_x = -s, step_y = c;
  f.step_x = step_x;
  f.step_y = step_y;
  int best_found = -1, best_border = -1;
  for (int i = 0; i < kFootSearches; ++i) {
    const int u = i - kFootSearchHalfWidth;
    px_q14 x = cx + u * c, y = cy + u * s;  // |u c| <= 20 * 16384
    f.start_x[i] = x;
    f.start_y[i] = y;
    f.pixel_x[i] = f.pixel_y[i] = 0;
    f.distance[i] = 0;
    int px = 0, py = 0;
    if (!pixel_of(x, y, &px, &py)) {
      f.result[i] = SearchResult::outside;
      continue;
    }
    // Steps of 1 px (|(c, s)| = 1 to 2^-14) until dark green or the border:
    // at most 106, the image's diagonal.
    px_q14 xh = x + kHalf, yh = y + kHalf;
    int t = 0;
    SearchResult result = SearchResult::border;
    for (;;) {
      if ((planes.c[py][px] & kCdtDarkGreen) != 0) {
        result = SearchResult::found;
        break;
      }
      xh += step_x;
      yh += step_y;
      if (!pixel_of_shifted(xh, yh, &px, &py)) break;
      ++t;
    }
    if (result == SearchResult::border) pixel_of_shifted(xh - step_x, yh - step_y, &px, &py);  // the last one inside
    f.result[i] = result;
    f.pixel_x[i] = static_cast<std::uint8_t>(px);
    f.pixel_y[i] = static_cast<std::uint8_t>(py);
    f.distance[i] = static_cast<std::int16_t>(t);
    int& best = result == SearchResult::found ? best_found : best_border;
    if (best < 0 || t > f.distance[best]) best = i;
  }
  // The farthest success (the others may be the body's lower edge), else the
  // farthest border pixel: the robot is nearer than it.
  f.found = best_found >= 0;
  f.chosen = f.found ? best_found : best_border;  // u = 0 was searched: one of them is set
  f.foot_x = f.pixel_x[f.chosen];
  f.foot_y = f.pixel_y[f.chosen];
  // Back from the found sample while the unfiltered C-image is dark green.
  int t = f.distance[f.chosen];
  if (f.found) {
    const px_q14 x0 = f.start_x[f.chosen], y0 = f.start_y[f.chosen];
    int px = 0, py = 0;
    while (t > 0 && pixel_of(x0 + (t - 1) * step_x, y0 + (t - 1) * step_y, &px, &py) &&
           (frame.c[py][px] & kCdtDarkGreen) != 0) {
      --t;
    }
  }
  f.carpet_distance = static_cast<std::int16_t>(t);
  return Status::ok;
}

}  // namespace turf
