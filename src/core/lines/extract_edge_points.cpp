// Thesis sec. 2.3.1-2.3.2 and 2.3.3 (1): where the border of the field's
// dark-green region crosses a pixel row or column, to 1/16 px, and which
// accumulator each point votes in. The rules and their reasons: docs/lines.md.
#include <cstdint>

#include "core/numerics/bits.hpp"
#include "turf/lines.hpp"

namespace turf {

namespace {

constexpr int kW = kImageWidth, kH = kImageHeight;

// The one sub-pixel step of eq. 2.3.2-2.3.3, measured from the correct side
// (spec sec. 2.2 NOTE): with the edge pixel's luminance `centre` a mix of its
// dark-side neighbour's `dark` and its bright-side neighbour's `bright`
// (bright - dark >= 1), the dark fraction a = (bright - centre) / (bright -
// dark), clamped to [0, 1], puts the edge a from the pixel's dark border:
// (a - 1/2) px from its centre toward the bright side. Returned in 1/16 px,
// round(16 a) - 8 in [-8, 8] (ties toward the bright side):
// round(16 n / d) = floor((32 n + d) / (2 d)), a quotient of 0..16 found in
// five restoring steps rather than with a 37-cycle divide.
constexpr std::int32_t offset_toward_bright_q4(std::int32_t dark, std::int32_t centre, std::int32_t bright) noexcept {
  const std::int32_t n = bright - centre, d = bright - dark;
  if (n <= 0) return -8;
  if (n >= d) return 8;
  std::int32_t num = 32 * n + d, step = 32 * d, quotient = 0;  // num < 33 d: quotient <= 16
  for (std::int32_t bit = 16; bit >= 1; bit >>= 1, step >>= 1) {
    if (num >= step) {
      num -= step;
      quotient += bit;
    }
  }
  return quotient - 8;
}

struct Image {
  const Frame& f;
  bool field(int x, int y) const { return (f.c[y][x] & kCdtDarkGreen) != 0; }
  std::int32_t lum(int x, int y) const { return f.y[y][x]; }
};

// Row y's boundary pixels of the field (thesis sec. 2.3.1), 32 at a time:
// dark green, with a 4-neighbour inside the image that is not. Neighbours
// outside the image count as dark green (for the right neighbour of x = 87:
// the bits past it are set).
void boundary_words(const FieldMask& field, int y, std::uint32_t (&out)[kFieldMaskWords]) {
  constexpr std::uint32_t kAll = 0xFFFFFFFFu;
  constexpr std::uint32_t kPast = ~bits::low_bits(kImageWidth - 32 * (kFieldMaskWords - 1));
  const std::uint32_t* row = field.bits[y];
  for (int w = 0; w < kFieldMaskWords; ++w) {
    const bool last = w + 1 == kFieldMaskWords;
    const std::uint32_t here = row[w];
    const std::uint32_t left = here << 1 | (w > 0 ? row[w - 1] >> 31 : 1u);
    const std::uint32_t right = (here | (last ? kPast : 0u)) >> 1 | (last ? kAll : row[w + 1]) << 31;
    const std::uint32_t up = y > 0 ? field.bits[y - 1][w] : kAll;
    const std::uint32_t down = y + 1 < kH ? field.bits[y + 1][w] : kAll;
    out[w] = here & ~(left & right & up & down);
  }
}

// The axis through the boundary pixel that the edge crosses: of the axes
// whose two neighbours are in the image and whose brighter neighbour is off
// the field, the one with the larger luminance difference (ties:
// horizontal). *step is +1 or -1, toward the brighter neighbour.
bool crossing_axis(const Image& im, int x, int y, EdgeAxis* axis, int* step) {
  std::int32_t best = 0;
  bool found = false;
  if (x > 0 && x < kW - 1) {
    const std::int32_t d = im.lum(x + 1, y) - im.lum(x - 1, y);
    const int s = d > 0 ? 1 : -1;
    if (d != 0 && !im.field(x + s, y)) {
      best = d > 0 ? d : -d;
      *axis = EdgeAxis::horizontal;
      *step = s;
      found = true;
    }
  }
  if (y > 0 && y < kH - 1) {
    const std::int32_t d = im.lum(x, y + 1) - im.lum(x, y - 1);
    const int s = d > 0 ? 1 : -1;
    if (d != 0 && !im.field(x, y + s) && (d > 0 ? d : -d) > best) {
      *axis = EdgeAxis::vertical;
      *step = s;
      found = true;
    }
  }
  return found;
}

Polarity polarity_at(const Image& im, int x, int y, PolarityRule rule) {
  // Neighbours outside the image count as the pixel itself.
  const std::int32_t here = im.lum(x, y);
  const std::int32_t gx = (x < kW - 1 ? im.lum(x + 1, y) : here) - (x > 0 ? im.lum(x - 1, y) : here);
  if (rule == PolarityRule::thesis) return gx > 0 ? Polarity::right : Polarity::left;
  const std::int32_t gy = (y < kH - 1 ? im.lum(x, y + 1) : here) - (y > 0 ? im.lum(x, y - 1) : here);
  return gy > 0 || (gy == 0 && gx > 0) ? Polarity::right : Polarity::left;
}

}  // namespace

Status extract_edge_points(const Frame& frame, const FieldMask& field, const LineParams& params,
                           EdgeWorkspace* workspace, EdgePoints* out) noexcept {
  if (workspace == nullptr || out == nullptr || check_line_params(params) != Status::ok) {
    return Status::invalid_argument;
  }
  for (auto& plane : workspace->taken) {
    for (std::uint32_t& word : plane) word = 0;
  }
  const Image im{frame};
  std::int32_t count = 0, dropped = 0;
  for (int y = 0; y < kH; ++y) {
    std::uint32_t boundary[kFieldMaskWords];
    boundary_words(field, y, boundary);
    for (int w = 0; w < kFieldMaskWords; ++w) {
      for (std::uint32_t b = boundary[w]; b != 0; b &= b - 1) {  // raster order: the lowest bit first
        const int x = 32 * w + 31 - clz32(b & (0u - b));
        EdgeAxis axis = EdgeAxis::horizontal;
        int step = 1;
        if (!crossing_axis(im, x, y, &axis, &step)) continue;
        const int dx = axis == EdgeAxis::horizontal ? step : 0, dy = axis == EdgeAxis::vertical ? step : 0;
        // The edge pixel: the boundary pixel, or (EdgePixelRule::mixed) its
        // bright-side neighbour when that one is further from its own bright
        // neighbour than the boundary pixel is from its dark one: the C-image
        // calls a mixed pixel dark green only when it is nearly all carpet.
        int cx = x, cy = y;
        const int fx = x + 2 * dx, fy = y + 2 * dy;
        if (params.edge_pixel == EdgePixelRule::mixed && fx >= 0 && fx < kW && fy >= 0 && fy < kH &&
            im.lum(fx, fy) - im.lum(x + dx, y + dy) > im.lum(x, y) - im.lum(x - dx, y - dy)) {
          cx = x + dx;
          cy = y + dy;
        }
        // Thesis sec. 2.3.1: the edge pixel differs strongly from its neighbours.
        const std::int32_t dark = im.lum(cx - dx, cy - dy), bright = im.lum(cx + dx, cy + dy);
        if (bright - dark < params.edge_contrast) continue;
        const Polarity polarity = polarity_at(im, x, y, params.polarity);
        const int p = static_cast<int>(polarity), pixel = cy * kW + cx;
        std::uint32_t& taken = workspace->taken[p][pixel >> 5];
        const std::uint32_t bit = 1u << (pixel & 31);
        if ((taken & bit) != 0) continue;  // one point per pixel and polarity
        taken |= bit;
        if (count == kMaxEdgePoints) {
          ++dropped;
          continue;
        }
        const std::int32_t offset = step * offset_toward_bright_q4(dark, im.lum(cx, cy), bright) * kEdgeSubpxStep;
        EdgePoint& e = out->points[count++];
        e.x = static_cast<subpx_q8_16>(cx * kSubpxOne + (axis == EdgeAxis::horizontal ? offset : 0));
        e.y = static_cast<subpx_q8_16>(cy * kSubpxOne + (axis == EdgeAxis::vertical ? offset : 0));
        e.px = static_cast<std::uint8_t>(cx);
        e.py = static_cast<std::uint8_t>(cy);
        e.axis = axis;
        e.bright = static_cast<std::int8_t>(step);
        e.polarity = polarity;
      }
    }
  }
  out->count = count;
  out->dropped = dropped;
  return Status::ok;
}

}  // namespace turf
