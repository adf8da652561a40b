// Fuzz target: the landmark step (landmarks.hpp) on a frame of pillar-like
// bands and noise and a camera state in the ERS-1100's joint ranges:
// extract_landmarks, against its double reference stage by stage
// (src/reference/landmarks: blobs, pairs on the core's blobs, each pair
// measured by the height rule), as tests/test_landmarks_differential.cpp.
// Properties: null pointers (and for pair_landmarks a blob count out of
// range) give invalid_argument, extract_landmarks's result untouched;
// otherwise ok; counts within their capacities; every blob's statistics
// consistent (colour, box inside the image, pixels >= kMinBlobPixels and
// within the box and the frame's pixels of its colour, the sums within their
// extremes and a non-negative covariance, raster order); every sighting names
// kLandmarks' entry of its bands' colours, each blob in one sighting at most,
// in pink-blob order, a status from the documented set, a usable one with a
// distance > 0; extract_landmarks equal to its stages called alone; the blobs
// equal the reference's bit for bit, the pairs, axis points and statuses too,
// and a distance and bearing measured by both within the differential test's
// bounds plus what the core's 1/16 mm grid of the position adds (finding 11).
#include <cmath>
#include <cstdint>
#include <cstring>

#include "fuzz_input.hpp"
#include "reference/landmarks.hpp"
#include "turf/landmarks.hpp"

namespace {

using namespace turf;
using fuzz::is_one_of;

// tests/test_landmarks_differential.cpp's bounds: 5e-4 relative, 0.01 deg;
// and beyond them the core's grid of the position (docs/reliability.md,
// finding 11): the lens and the offset to the axis each rounded to 1/16 mm a
// coordinate (0.09 mm together), the offset's length rounded and its pi R / 4
// taken as 39.25 mm (0.05 mm), the distance floored to 1/16 mm: under 0.2 mm
// in all, which also turns the bearing of a near pillar by up to 0.2 mm /
// distance (0.04 deg at 264 mm, where the differential test's 0.01 deg fails).
constexpr double kDistanceBound = 5e-4, kBearingBoundDeg = 0.01, kPositionGridMm = 0.2;
constexpr double kDegPerRad = 180 / 3.14159265358979323846;

Frame g_frame;
ColourWorkspace g_workspace;
LandmarkResult g_result, g_sentinel;
LandmarkSightings g_pairs;

// ------------------------------------------------------------------ the frame

// A pillar: two bands of `rows` rows each, pink over or under the other colour
// (sky blue, green, yellow, or pink again), `gap` rows of background between
// them, `width` columns from x0 (the lower band `grow` px wider), slanting by
// `slant` / 8 px a row (a rolled head); `mixed`: the rows where they meet
// carry both bits.
void paint_pillar(fuzz::Input* in, std::uint8_t background) {
  const int x0 = in->u8() % kImageWidth, y0 = in->u8() % kImageHeight, width = 1 + in->u8() % 14;
  const int rows = 1 + in->u8() % 12;
  const std::uint8_t flags = in->u8();
  const int slant = static_cast<int>(in->u8() % 13) - 6, gap = (flags >> 3) % 4, grow = (flags >> 6) % 2 * 3;
  const std::uint8_t other = (flags >> 1) % 4 == 3 ? kCdtPink : kLandmarkColour[1 + (flags >> 1) % 4];
  const std::uint8_t first = flags % 2 ? kCdtPink : other, second = flags % 2 ? other : kCdtPink;
  const bool mixed = (flags >> 5) % 2 == 1;
  for (int r = 0; r < 2 * rows + gap; ++r) {
    const int y = y0 + r;
    if (y >= kImageHeight) break;
    const bool top = r < rows, bottom = r >= rows + gap;
    std::uint8_t bits = top ? first : bottom ? second : background;
    if (mixed && (r == rows - 1 || r == rows + gap)) bits = static_cast<std::uint8_t>(first | second);
    const int shift = slant * r / 8, w = bottom ? width + grow : width;
    for (int x = x0 + shift; x < x0 + shift + w; ++x) {
      if (x >= 0 && x < kImageWidth) g_frame.c[y][x] = bits;
    }
  }
}

// A box of pixels set to `bits` (clutter, a band of one colour, or the
// background again: an occluder).
void paint_box(fuzz::Input* in, std::uint8_t bits) {
  const int x0 = in->u8() % kImageWidth, y0 = in->u8() % kImageHeight;
  const int x1 = x0 + in->u8() % 24, y1 = y0 + in->u8() % 16;
  for (int y = y0; y <= y1 && y < kImageHeight; ++y) {
    for (int x = x0; x <= x1 && x < kImageWidth; ++x) g_frame.c[y][x] = bits;
  }
}

// Up to 255 pixels of the colours in `mask`, where an LCG says.
void speckle(fuzz::Input* in) {
  const std::uint8_t mask = in->u8();
  const int count = in->u8();
  std::uint32_t r = in->u32();
  for (int k = 0; k < count; ++k) {
    r = r * 1664525u + 1013904223u;
    const std::uint32_t at = (r >> 8) % (kImageWidth * kImageHeight);
    g_frame.c[at / kImageWidth][at % kImageWidth] = static_cast<std::uint8_t>(mask & (r >> 24 | r));
  }
}

// The C plane (Y, U, V are not read): raw bytes (mode >= 224), else a
// background without pillar colours and up to 24 shapes, most of them pillars.
void frame_from(fuzz::Input* in) {
  std::memset(&g_frame, 0, sizeof g_frame);
  const std::uint8_t mode = in->u8();
  if (mode >= 224) {
    in->bytes(g_frame.c, sizeof g_frame.c);
    return;
  }
  const auto background = static_cast<std::uint8_t>(mode & ~kLandmarkColourBits);
  std::memset(g_frame.c, background, sizeof g_frame.c);
  for (int shape = 0; shape < 24 && in->left() > 0; ++shape) {
    const std::uint8_t op = in->u8();
    switch (op % 8) {
      case 4: paint_box(in, in->u8()); break;
      case 5: speckle(in); break;
      case 6: paint_box(in, background); break;
      case 7: paint_box(in, kLandmarkColour[op / 8 % kLandmarkColours]); break;
      default: paint_pillar(in, background); break;
    }
  }
}

// ------------------------------------------------------------------ properties

// The frame's pixels of colour `bit` in the box of `b`.
int pixels_in_box(const ColourBlob& b, std::uint8_t bit) {
  int n = 0;
  for (int y = b.y_min; y <= b.y_max; ++y) {
    for (int x = b.x_min; x <= b.x_max; ++x) n += (g_frame.c[y][x] & bit) != 0;
  }
  return n;
}

void check_blob(const ColourBlob& b) {
  FUZZ_CHECK(b.colour == kCdtPink || b.colour == kCdtSkyBlue || b.colour == kCdtGreen || b.colour == kCdtYellow);
  FUZZ_CHECK(b.x_min >= 0 && b.x_min <= b.x_max && b.x_max < kImageWidth);
  FUZZ_CHECK(b.y_min >= 0 && b.y_min <= b.y_max && b.y_max < kImageHeight);
  const std::int64_t n = b.pixels;
  FUZZ_CHECK(n >= kMinBlobPixels && n <= pixels_in_box(b, b.colour));
  FUZZ_CHECK(b.sum_x >= n * b.x_min && b.sum_x <= n * b.x_max && b.sum_y >= n * b.y_min && b.sum_y <= n * b.y_max);
  FUZZ_CHECK(b.sum_xx >= n * b.x_min * b.x_min && b.sum_xx <= n * b.x_max * b.x_max);
  FUZZ_CHECK(b.sum_yy >= n * b.y_min * b.y_min && b.sum_yy <= n * b.y_max * b.y_max);
  FUZZ_CHECK(b.sum_xy >= n * b.x_min * b.y_min && b.sum_xy <= n * b.x_max * b.y_max);
  // The covariance matrix n^2 V is positive semi-definite.
  const __int128 vxx = n * b.sum_xx - std::int64_t{b.sum_x} * b.sum_x;
  const __int128 vyy = n * b.sum_yy - std::int64_t{b.sum_y} * b.sum_y;
  const __int128 vxy = n * b.sum_xy - std::int64_t{b.sum_x} * b.sum_y;
  FUZZ_CHECK(vxx >= 0 && vyy >= 0 && vxy * vxy <= vxx * vyy);
}

void check_blobs(const ColourBlobs& blobs) {
  FUZZ_CHECK(blobs.count >= 0 && blobs.count <= kMaxColourBlobs);
  FUZZ_CHECK(blobs.runs_dropped >= 0 && blobs.blobs_dropped >= 0);
  FUZZ_CHECK(blobs.blobs_dropped == 0 || blobs.count == kMaxColourBlobs);
  int per_colour[kLandmarkColours] = {};
  for (int k = 0; k < blobs.count; ++k) {
    const ColourBlob& b = blobs.blobs[k];
    check_blob(b);
    // Raster order of the first pixel: its row is the box's first.
    FUZZ_CHECK(k == 0 || blobs.blobs[k - 1].y_min <= b.y_min);
    for (int c = 0; c < kLandmarkColours; ++c) per_colour[c] += b.colour == kLandmarkColour[c] ? b.pixels : 0;
  }
  for (int c = 0; c < kLandmarkColours; ++c) {
    int n = 0;
    for (int y = 0; y < kImageHeight; ++y) {
      for (int x = 0; x < kImageWidth; ++x) n += (g_frame.c[y][x] & kLandmarkColour[c]) != 0;
    }
    FUZZ_CHECK(per_colour[c] <= n);
  }
}

void check_sighting(const ColourBlobs& blobs, const LandmarkSighting& s) {
  FUZZ_CHECK(s.landmark >= 0 && s.landmark < kLandmarkCount);
  FUZZ_CHECK(s.top_blob >= 0 && s.top_blob < blobs.count && s.bottom_blob >= 0 && s.bottom_blob < blobs.count &&
             s.top_blob != s.bottom_blob);
  const ColourBlob& top = blobs.blobs[s.top_blob];
  const ColourBlob& bottom = blobs.blobs[s.bottom_blob];
  FUZZ_CHECK(top.colour == kLandmarks[s.landmark].top && bottom.colour == kLandmarks[s.landmark].bottom);
  FUZZ_CHECK(s.pixels == top.pixels + bottom.pixels);
  FUZZ_CHECK(is_one_of(s.status, {Status::ok, Status::clipped_by_border, Status::too_few_pixels,
                                  Status::bands_disagree, Status::outside_image, Status::domain_error,
                                  Status::overflow}));
  FUZZ_CHECK(s.clipped == (s.status == Status::clipped_by_border));
  if (s.status == Status::too_few_pixels) FUZZ_CHECK(top.pixels < kMinBandPixels || bottom.pixels < kMinBandPixels);
  if (s.status == Status::ok) FUZZ_CHECK(s.reading.landmark == s.landmark && s.reading.distance > 0);
}

void check_sightings(const ColourBlobs& blobs, const LandmarkSightings& sightings, Status tilt) {
  FUZZ_CHECK(sightings.tilt == tilt);
  FUZZ_CHECK(sightings.count >= 0 && sightings.count <= kMaxLandmarkSightings && sightings.dropped >= 0);
  FUZZ_CHECK(sightings.dropped == 0 || sightings.count == kMaxLandmarkSightings);
  if (tilt != Status::ok) FUZZ_CHECK(sightings.count == 0 && sightings.dropped == 0);
  bool used[kMaxColourBlobs] = {};
  int last_pink = -1;
  for (int k = 0; k < sightings.count; ++k) {
    const LandmarkSighting& s = sightings.sightings[k];
    check_sighting(blobs, s);
    FUZZ_CHECK(!used[s.top_blob] && !used[s.bottom_blob]);
    used[s.top_blob] = used[s.bottom_blob] = true;
    const int pink = blobs.blobs[s.top_blob].colour == kCdtPink ? s.top_blob : s.bottom_blob;
    FUZZ_CHECK(pink > last_pink);
    last_pink = pink;
  }
}

// ------------------------------------------------------------------ the reference

double degrees(Angle a) { return a.signed_bam() * (360.0 / 4294967296.0); }

void compare_blobs(const ColourBlobs& b, const ref::ColourBlobsD& r) {
  FUZZ_CHECK(b.count == static_cast<int>(r.blobs.size()) && b.runs_dropped == r.runs_dropped &&
             b.blobs_dropped == r.blobs_dropped);
  for (int k = 0; k < b.count; ++k) {
    const ColourBlob& c = b.blobs[k];
    const ref::ColourBlobD& d = r.blobs[static_cast<std::size_t>(k)];
    FUZZ_CHECK(c.colour == d.colour && c.pixels == d.pixels && c.x_min == d.x_min && c.y_min == d.y_min &&
               c.x_max == d.x_max && c.y_max == d.y_max && c.sum_x == d.sum_x && c.sum_y == d.sum_y &&
               c.sum_xx == d.sum_xx && c.sum_yy == d.sum_yy && c.sum_xy == d.sum_xy);
  }
}

// A pair's decisions and axis points (before the measurement).
void compare_pair(const LandmarkSighting& s, const ref::SightingD& r) {
  FUZZ_CHECK(s.landmark == r.landmark && s.top_blob == r.top_blob && s.bottom_blob == r.bottom_blob &&
             s.pixels == r.pixels && s.clipped == r.clipped && s.status == r.status);
  FUZZ_CHECK(s.top_x == r.top_x * 256 && s.top_y == r.top_y * 256 && s.bottom_x == r.bottom_x * 256 &&
             s.bottom_y == r.bottom_y * 256 && s.centre_x == r.centre_x * 256 && s.centre_y == r.centre_y * 256);
}

// The measurement of one pair: the whole step's equal to measure_landmark's
// on the core's pair, its status the reference's, distance and bearing within bounds.
void compare_reading(const LandmarkSighting& whole, const LandmarkSighting& pair, ref::SightingD r,
                     const fuzz::Cameras& cams, CameraKind kind) {
  LandmarkSighting s = pair;
  FUZZ_CHECK(measure_landmark(cams.transform, cams.model, &s) == s.status);
  FUZZ_CHECK(whole.status == s.status && whole.top_x == s.top_x && whole.top_y == s.top_y &&
             whole.bottom_x == s.bottom_x && whole.bottom_y == s.bottom_y && whole.centre_x == s.centre_x &&
             whole.centre_y == s.centre_y && whole.reading.landmark == s.reading.landmark &&
             whole.reading.distance == s.reading.distance && whole.reading.bearing.bam == s.reading.bearing.bam);
  ref::measure_landmark(cams.exact, kErs1100Camera, kind, ref::LandmarkDistanceRule::height, &r);
  FUZZ_CHECK(s.status == r.status);
  if (s.status != Status::ok) return;
  FUZZ_CHECK(std::fabs(s.reading.distance / 16.0 - r.distance_mm) <=
             kDistanceBound * r.distance_mm + kPositionGridMm);
  FUZZ_CHECK(std::fabs(std::remainder(degrees(s.reading.bearing) - r.bearing_deg, 360.0)) <=
             kBearingBoundDeg + std::atan(kPositionGridMm / r.distance_mm) * kDegPerRad);
}

void check_against_reference(const LandmarkResult& result, const fuzz::Cameras& cams, CameraKind kind) {
  compare_blobs(result.blobs, ref::find_colour_blobs(g_frame));
  Angle phi{0};
  if (image_tilt(cams.transform, &phi) != Status::ok) return;
  FUZZ_CHECK(pair_landmarks(result.blobs, phi, &g_pairs) == Status::ok);
  const ref::SightingsD r = ref::pair_landmarks(ref::from_core(result.blobs), degrees(phi));
  FUZZ_CHECK(g_pairs.count == static_cast<int>(r.sightings.size()) && g_pairs.dropped == r.dropped);
  FUZZ_CHECK(result.sightings.count == g_pairs.count && result.sightings.dropped == g_pairs.dropped);
  for (int k = 0; k < g_pairs.count; ++k) {
    const ref::SightingD& rk = r.sightings[static_cast<std::size_t>(k)];
    compare_pair(g_pairs.sightings[k], rk);
    compare_reading(result.sightings.sightings[k], g_pairs.sightings[k], rk, cams, kind);
  }
}

// Null pointers and a blob count outside 0 .. kMaxColourBlobs: invalid_argument
// from every entry point (extract_landmarks's result untouched).
void check_refusals(const fuzz::Cameras& cams) {
  std::memset(&g_result, 0x5A, sizeof g_result);
  std::memset(&g_sentinel, 0x5A, sizeof g_sentinel);
  FUZZ_CHECK(extract_landmarks(g_frame, cams.transform, cams.model, nullptr, &g_result) == Status::invalid_argument);
  FUZZ_CHECK(extract_landmarks(g_frame, cams.transform, cams.model, &g_workspace, nullptr) == Status::invalid_argument);
  FUZZ_CHECK(std::memcmp(&g_result, &g_sentinel, sizeof g_result) == 0);
  FUZZ_CHECK(find_colour_blobs(g_frame, nullptr, &g_result.blobs) == Status::invalid_argument);
  FUZZ_CHECK(find_colour_blobs(g_frame, &g_workspace, nullptr) == Status::invalid_argument);
  FUZZ_CHECK(pair_landmarks(g_result.blobs, Angle{0}, nullptr) == Status::invalid_argument);
  for (const std::int32_t count : {-1, kMaxColourBlobs + 1}) {
    g_result.blobs.count = count;
    FUZZ_CHECK(pair_landmarks(g_result.blobs, Angle{0}, &g_pairs) == Status::invalid_argument);
  }
  FUZZ_CHECK(measure_landmark(cams.transform, cams.model, nullptr) == Status::invalid_argument);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Input in(data, size);
  const fuzz::CameraState camera = fuzz::camera_state(&in, &kErs1100);
  frame_from(&in);
  fuzz::Cameras cams{};
  if (!fuzz::cameras_of(camera, &cams)) return 0;
  check_refusals(cams);
  FUZZ_CHECK(extract_landmarks(g_frame, cams.transform, cams.model, &g_workspace, &g_result) == Status::ok);
  Angle phi{0};
  check_blobs(g_result.blobs);
  check_sightings(g_result.blobs, g_result.sightings, image_tilt(cams.transform, &phi));
  check_against_reference(g_result, cams, camera.kind);
  return 0;
}
