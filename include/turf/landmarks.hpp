// turf: the six two-colour landmark pillars from one frame (thesis sec. 4.3,
// 6.3: "+ landmarks"): which pillar, how far and in which direction.
//
//   frame --find_colour_blobs--> ColourBlobs (runs of each landmark colour,
//                                 union-find, statistics in one pass)
//         --pair_landmarks (image tilt phi)--> LandmarkSightings (a pink blob
//                                 stacked on or under one of sky blue, green
//                                 or yellow, named by kLandmarks)
//         --measure_landmark (camera geometry)--> LandmarkReading (distance, bearing)
//
// extract_landmarks runs them all. As the other stages: plain fixed-size
// structs, the caller's workspace, nothing allocated or kept. Definitions,
// rules and the reasons for them: docs/landmarks.md.
#ifndef TURF_LANDMARKS_HPP
#define TURF_LANDMARKS_HPP

#include <cstdint>

#include "turf/angle.hpp"
#include "turf/camera.hpp"
#include "turf/field.hpp"
#include "turf/fixed.hpp"
#include "turf/frame.hpp"
#include "turf/localization.hpp"
#include "turf/status.hpp"

namespace turf {

// ------------------------------------------------------------------ colour blobs

// The C-image bits the landmark step reads (docs/formats.md): the pillars'
// band colours. A pixel may carry several; it then counts for each.
constexpr int kLandmarkColours = 4;
constexpr CdtBit kLandmarkColour[kLandmarkColours] = {kCdtPink, kCdtSkyBlue, kCdtGreen, kCdtYellow};
constexpr std::uint8_t kLandmarkColourBits = kCdtPink | kCdtSkyBlue | kCdtGreen | kCdtYellow;

// Runs of one colour in one row, all colours together (scratch capacity; a
// pillar band is one run a row, so six pillars in view take about 200).
constexpr int kMaxColourRuns = 512;
// Groups of runs kept as blobs (the rest are counted, not kept).
constexpr int kMaxColourBlobs = 32;
// A group of fewer pixels is noise (a misclassified pixel or two), not a blob.
constexpr int kMinBlobPixels = 4;

// One 8-connected region of one colour, with the statistics of its pixel
// centres gathered in one pass (CMVision's region statistics): the count, the
// bounding box and the sums of x, y, x^2, y^2 and x y.
struct ColourBlob {
  CdtBit colour;
  std::int32_t pixels;
  std::int32_t x_min, y_min, x_max, y_max;
  std::int32_t sum_x, sum_y;
  std::int32_t sum_xx, sum_yy, sum_xy;
};

struct ColourBlobs {
  std::int32_t count;          // blobs[0 .. count), in raster order of their first pixel
  std::int32_t runs_dropped;   // runs beyond kMaxColourRuns (their pixels are in no blob)
  std::int32_t blobs_dropped;  // groups of kMinBlobPixels or more beyond kMaxColourBlobs
  ColourBlob blobs[kMaxColourBlobs];
};

// Scratch of find_colour_blobs.
struct ColourWorkspace {
  struct Run {
    std::uint8_t y, x0, x1;  // row y, pixels x0 .. x1
    std::uint8_t colour;     // index into kLandmarkColour
    std::uint16_t parent;    // union-find
    std::int16_t blob;       // the group's index in ColourBlobs, or -1
  };
  Run runs[kMaxColourRuns];
};

// Statuses: invalid_argument (null pointers).
Status find_colour_blobs(const Frame& frame, ColourWorkspace* workspace, ColourBlobs* out) noexcept;

// ------------------------------------------------------------------ pairs

// At most this many empty rows or columns between the bounding boxes of two
// bands of one pillar (where the two colours meet, a mixed pixel may carry
// neither bit).
constexpr int kStackGapPx = 2;
// A band of fewer pixels is too small to measure (at 3 m a band is about 3 x 3).
constexpr int kMinBandPixels = 8;
// Bands whose widths or heights differ by more than this ratio (9/4 in
// squared extents) are not one pillar seen whole (one is occluded, e.g. by a
// robot or wall in front of its lower band, or has clutter of its colour attached).
constexpr int kWidthRatioNum = 3, kWidthRatioDen = 2;
// Pillars reported from one frame (the field has six).
constexpr int kMaxLandmarkSightings = kLandmarkCount;

// A pink blob stacked on or under a blob of another pillar colour.
struct LandmarkSighting {
  std::int32_t landmark;              // index into kLandmarks
  std::int32_t top_blob, bottom_blob;  // indices into the ColourBlobs
  std::int32_t pixels;                // both bands
  // The pillar's axis in the image from each band's pixel moments, q8
  // pixels: the outer edges of the two bands and the point where they meet.
  subpx_q8 top_x, top_y, bottom_x, bottom_y, centre_x, centre_y;
  bool clipped;  // a band's bounding box touches the image border
  // ok (usable), clipped_by_border, too_few_pixels, bands_disagree, or the
  // geometry's reason (measure_landmark).
  Status status;
  LandmarkReading reading;  // meaningful when status is ok
};

struct LandmarkSightings {
  std::int32_t count;    // sightings[0 .. count), in the order of their pink blobs
  std::int32_t dropped;  // pairs beyond kMaxLandmarkSightings
  Status tilt;           // image_tilt's status; not ok: no pair was made
  LandmarkSighting sightings[kMaxLandmarkSightings];
};

// Pairs by docs/landmarks.md ("Pairs"): a pink blob and a blob of another
// pillar colour are one pillar when their bounding boxes are at most
// kStackGapPx apart and their centroids lie along the image's vertical
// (|along| >= 2 |across| with the axis (-sin phi, cos phi) of the image tilt
// phi, eq. 3.6.7), the larger partner winning; the order along the axis
// says which is on top. Each sighting's status is set (measure_landmark
// has not run: a usable one has status ok and a zero reading).
// Statuses: invalid_argument (a null pointer, a count outside 0 ..
// kMaxColourBlobs, a blob find_colour_blobs cannot make: no pixels, more
// than the image, sums of x or y outside what its pixels can give; *out
// untouched).
Status pair_landmarks(const ColourBlobs& blobs, Angle phi, LandmarkSightings* out) noexcept;

// ------------------------------------------------------------------ measurement

// The pillar's dimensions (docs/synthetic_camera.md): radius 50 mm, two
// colour bands of 100 mm from 200 to 400 mm above the field.
constexpr mm_q4 kLandmarkRadius = 50 * kMmOne;
constexpr mm_q4 kLandmarkBandsHeight = 200 * kMmOne;
// An image column at x mm from the axis sees the front at sqrt(R^2 - x^2)
// before it; the bands' moments average the columns: pi R / 4 = 39.27 mm.
constexpr mm_q4 kLandmarkFrontDepth = 628;  // 39.25 mm

// The distance and bearing of a usable sighting (docs/landmarks.md,
// "Distance"): the rays of the bands' outer edges meet the pillar's front
// 200 mm apart in height, d = 200 mm / (tan e_top - tan e_bottom) from the
// lens; the pillar's axis is kLandmarkFrontDepth behind, in the horizontal
// direction of the ray where the bands meet. The reading is from the robot's origin, the
// bearing counter-clockwise from the forward axis. A sighting that is not ok
// is left as it is. Statuses (also in sighting->status): ok, overflow or
// domain_error (the edges' elevations give no distance), outside_image,
// invalid_argument (a null pointer).
Status measure_landmark(const CameraTransform& transform, const CameraModel& camera,
                        LandmarkSighting* sighting) noexcept;

// ------------------------------------------------------------------ all of it

struct LandmarkResult {
  ColourBlobs blobs;
  LandmarkSightings sightings;
};

// The whole landmark step of one frame. Statuses: invalid_argument (null
// pointers). A sighting that cannot be measured is not a failure: see its
// status (and sightings.tilt).
Status extract_landmarks(const Frame& frame, const CameraTransform& transform, const CameraModel& camera,
                         ColourWorkspace* workspace, LandmarkResult* out) noexcept;

}  // namespace turf

#endif  // TURF_LANDMARKS_HPP
