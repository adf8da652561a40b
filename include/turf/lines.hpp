// turf: walls and painted lines from one frame (thesis sec. 2.3) and their
// observation (lambda, zeta) in the robot frame (sec. 4.3.1).
//
//   frame --make_field_mask--> FieldMask (the dark-green plane as bits)
//   frame + mask --extract_edge_points--> EdgePoints --hough_transform--> two peaks
//         --segment_from_peak--> LineSegment (endpoints, reliability)
//         --classify_segment (with the mask)--> wall / line / unknown
//         --observe_segment (camera geometry)--> LineObservation (lambda, zeta)
//
// extract_lines runs them all. Every stage is a function over the plain
// fixed-size structs below; where a stage needs scratch space it takes a
// workspace the caller owns (place it in static storage: LineWorkspace is
// 63 KB on the target). No stage allocates, keeps state or touches anything
// but its arguments. Definitions, rules and the reasons for them:
// docs/lines.md.
#ifndef TURF_LINES_HPP
#define TURF_LINES_HPP

#include <cstdint>

#include "turf/angle.hpp"
#include "turf/camera.hpp"
#include "turf/fixed.hpp"
#include "turf/frame.hpp"
#include "turf/status.hpp"
#include "turf/tables.hpp"

namespace turf {

// ------------------------------------------------------------------ parameters

// How an edge point's polarity is decided (thesis sec. 2.3.3 (1)).
enum class PolarityRule : std::uint8_t {
  // The thesis: compare the boundary pixel's left and right neighbours
  // (right brighter: Polarity::right). A horizontal edge gets a near-random
  // polarity (spec sec. 2.2 NOTE).
  thesis,
  // The side the brighter pixels lie on, from the 2-D luminance gradient g
  // at the boundary pixel: Polarity::right when g points down the image
  // (g_y > 0, or g_y = 0 and g_x > 0). Ambiguous only for vertical edges.
  gradient,
};

// Which pixel eq. 2.3.2-2.3.3 is applied to.
enum class EdgePixelRule : std::uint8_t {
  boundary,  // the thesis: always the dark-green boundary pixel itself
  mixed,     // the boundary pixel or its neighbour across the edge, whichever is the mixed one
};

// How a segment's kind is decided.
enum class KindRule : std::uint8_t {
  // The thesis (sec. 2.3.5): the dark-green pixels on each side of the
  // segment's whole line (wall_field_pixels, line_field_pixels). Fails at
  // range: a line near the top of the image has little carpet beyond it.
  thesis,
  // The band of non-carpet pixels beyond the edge, measured on the field
  // (classify_band): a painted line's is 25 mm wide with carpet beyond, a
  // wall's rises to the image border without carpet; unsure is unknown.
  band,
};

// Which Hough votes (thesis sec. 2.3.3; its future work, sec. 7.2.2).
enum class HoughRule : std::uint8_t {
  // The thesis: every point at every angle (hough_transform).
  full,
  // Each point only near its luminance gradient's direction, the peak's
  // angle then re-voted in full (hough_transform_windowed, docs/lines.md).
  windowed,
};

struct LineParams {
  // Y levels: the luminance step across the edge pixel (its bright-side
  // neighbour minus its dark-side neighbour) needed for an edge point, >= 1.
  std::int32_t edge_contrast;
  PolarityRule polarity;
  EdgePixelRule edge_pixel;
  // 1/16 px: edge points this close to a peak's line belong to its segment
  // (thesis sec. 2.3.4 (1)); 1 .. 1024.
  std::int32_t near_distance_q4;
  // A peak whose line gathers fewer points gives no segment; >= 2.
  std::int32_t min_reliability;
  // Thesis sec. 2.3.5: fewer than wall_field_pixels dark-green pixels on one
  // side of the edge: a wall; line_field_pixels or more on both: a line.
  std::int32_t wall_field_pixels;
  std::int32_t line_field_pixels;
  // Observation: ground points farther than this from the robot are not
  // used (the segment is clipped to the part within it); (0, 8000] mm.
  mm_q4 max_range;
  KindRule kind_rule;
  // A segment shorter than this on the field (after clipping) is not
  // usable (too_short); [0, 1000] mm.
  mm_q4 min_length;
  HoughRule hough;
};

// The documented defaults (docs/lines.md, "Parameters").
constexpr LineParams kDefaultLineParams{
    40,          PolarityRule::gradient, EdgePixelRule::mixed, 16, 10, 30, 1000, 4000 * kMmOne, KindRule::band,
    50 * kMmOne, HoughRule::windowed,
};

// The thesis's variant of every rule the project changed: left/right polarity,
// eq. 2.3.2 on the boundary pixel itself, the kind by the field pixels, no
// minimum length, the full Hough.
constexpr LineParams kThesisLineParams{
    40, PolarityRule::thesis, EdgePixelRule::boundary, 16, 2, 30, 1000, 4000 * kMmOne, KindRule::thesis, 0,
    HoughRule::full,
};

// ok, or invalid_argument when a field is outside the range its comment
// gives (or an enum holds no named value). Every stage below checks it.
Status check_line_params(const LineParams& params) noexcept;

// ------------------------------------------------------------------ field mask

// The C-image's dark-green plane (the carpet, thesis sec. 2.3.1) as bits:
// bit x % 32 of bits[y][x / 32] is pixel (x, y); the bits past x = 87 are 0.
// before[y][w] counts the dark-green pixels of row y in the words before w
// (before[y][3]: the whole row), for the wall/line rule (sec. 2.3.5).
constexpr int kFieldMaskWords = (kImageWidth + 31) / 32;
struct FieldMask {
  std::uint32_t bits[kImageHeight][kFieldMaskWords];
  std::uint8_t before[kImageHeight][kFieldMaskWords + 1];
};
// Statuses: invalid_argument (a null pointer).
Status make_field_mask(const Frame& frame, FieldMask* out) noexcept;

// ------------------------------------------------------------------ edge points

// Edge points lie on a 1/16-pixel grid (held in subpx_q8, so every
// coordinate is a multiple of kEdgeSubpxStep).
constexpr int kEdgeSubpxShift = 4;
constexpr subpx_q8 kEdgeSubpxStep = kSubpxOne >> kEdgeSubpxShift;
constexpr int kMaxEdgePoints = 1024;

// Which accumulator a point votes in. Seen along the line's direction
// t = (sin theta, -cos theta), theta in [0, 180) deg, the brighter side is on
// the traveller's right or left (thesis: the right or the left neighbour is
// brighter, for the vertical direction of travel).
enum class Polarity : std::uint8_t { left = 0, right = 1 };
constexpr int kPolarities = 2;

// The image axis along which the sub-pixel offset was measured (eq. 2.3.2
// horizontal, eq. 2.3.3 vertical); the other coordinate is the pixel centre.
enum class EdgeAxis : std::uint8_t { horizontal, vertical };

// x and y are subpx_q8 values held in 16 bits (the image's extent, -128 ..
// 22,400, fits): 10 bytes a point.
using subpx_q8_16 = std::int16_t;

struct EdgePoint {
  subpx_q8_16 x, y;        // the point on the edge, on the 1/16 px grid
  std::uint8_t px, py;     // the pixel it lies in (|x - 256 px| <= 128, same for y)
  EdgeAxis axis;
  std::int8_t bright;      // +1 or -1: the brighter side is toward +axis or -axis
  Polarity polarity;
};

struct EdgePoints {
  std::int32_t count;      // points[0 .. count) in raster order of their boundary pixels
  std::int32_t dropped;    // edge points found beyond kMaxEdgePoints (not stored)
  EdgePoint points[kMaxEdgePoints];
};

// Scratch of extract_edge_points: which pixels already hold a point of each
// polarity (one per pixel and polarity: the bound that keeps the Hough
// counters in 8 bits, docs/lines.md).
struct EdgeWorkspace {
  std::uint32_t taken[kPolarities][(kImageWidth * kImageHeight + 31) / 32];
};

// Thesis sec. 2.3.1-2.3.3 (1): the points where the edge of the dark-green
// region crosses a pixel row or column, with their polarity (docs/lines.md).
// `field` is the frame's make_field_mask.
// Statuses: invalid_argument (a null pointer, bad parameters).
Status extract_edge_points(const Frame& frame, const FieldMask& field, const LineParams& params,
                           EdgeWorkspace* workspace, EdgePoints* out) noexcept;

// ------------------------------------------------------------------ Hough transform

// Thesis sec. 2.3.3: rho = x cos(theta) + y sin(theta) (eq. 2.3.4), theta_m =
// 2m deg, rho rounded to whole pixels (ties toward +infinity) with kHoughTrig.
// Every edge point lies in [-0.5, 87.5] x [-0.5, 59.5], so rho is in
// [kHoughRhoMin, kHoughRhoMax] (tables.hpp). A cell counts at most one vote
// per point and at most one point per pixel and polarity, so no cell can get
// more than 198 votes (every cell's bound is computed by a test,
// docs/lines.md): 8-bit counters, kHoughMaxCellVotes their limit.
using HoughCount = std::uint8_t;
constexpr int kHoughMaxCellVotes = 255;

struct HoughAccumulator {
  HoughCount cells[kHoughAngles][kHoughRhoCells];  // [m][rho - kHoughRhoMin]
};

// The maximum cell of one accumulator (sec. 2.3.3 (4)); ties: the smallest
// m, then the smallest rho. votes == 0: no point of that polarity.
struct HoughPeak {
  std::int32_t votes;
  std::int32_t m;    // theta = 2m deg
  std::int32_t rho;  // whole pixels
};

// Angles are voted in pairs (m, 90 - m): cos(180 - theta) = -cos(theta),
// sin(180 - theta) = sin(theta), and kHoughTrig is exactly so (tables.cpp
// checks it), so the two share their column and row terms. A pass votes
// kHoughPairsPerPass pairs (docs/lines.md, "Voting order").
constexpr int kHoughPairsPerPass = 4;
constexpr int kHoughOffsets = 17;  // sub-pixel offsets -8 .. 8 sixteenths

// The two static accumulators (one per polarity) and the voting scratch.
struct HoughWorkspace {
  union {
    HoughAccumulator acc[kPolarities];  // acc[int(Polarity)]
    // Internal (hough_transform_windowed, before any vote): each point's
    // gradient row, kHoughAngles where it has none.
    std::uint8_t gradient_row[kMaxEdgePoints];
  };
  // Internal, per pass and pair of angles: 16 X c and 16 Y s (1/16 px times
  // q14) of every pixel column and row; e c and e s of every sub-pixel offset
  // for each of the two angles, with the rounding and the cell's place
  // folded in; per point, pointers into the first pair's.
  struct Table {
    std::int32_t column[kImageWidth];
    std::int32_t row[kImageHeight];
    std::int32_t offset[2][2][kHoughOffsets];  // [m, 90 - m][x, y][e + 8]
  };
  Table tables[kHoughPairsPerPass];
  struct PointTerms {
    const std::int32_t* column;
    const std::int32_t* row;
    const std::int32_t* offset;  // &offset[0][axis][e + 8]
  };
  PointTerms terms[kMaxEdgePoints];
  std::uint32_t seen[kPolarities][(kImageWidth * kImageHeight + 31) / 32];  // pixels with a point
  // Internal (hough_transform_windowed): terms[first[p][g] .. first[p][g + 1])
  // are the points of polarity p whose gradient row is g (g = kHoughAngles:
  // none), the terms sorted so.
  std::int16_t first[kPolarities][kHoughAngles + 2];
};

// Votes every point in the accumulator of its polarity and finds both peaks
// (peaks[int(Polarity)]). Statuses: invalid_argument (null pointers, a count
// outside [0, kMaxEdgePoints], a point off the grid or outside its pixel).
Status hough_transform(const EdgePoints& points, HoughWorkspace* workspace, HoughPeak peaks[kPolarities]) noexcept;

// The fast Hough (thesis sec. 7.2.2; docs/lines.md, "The windowed Hough"). A
// point's gradient row is the angle m whose (cos, sin) (kHoughTrig) is most
// nearly parallel to the Sobel gradient of the frame's Y at the point's pixel
// (the border pixels repeated): the largest |g . (cos, sin)|, the smallest m
// on a tie; none where the gradient is 0. The point votes the rows of every
// voting group (the rows one pass votes: 0; 1-4, 5-8, ..., 41-44; 45; 46-49,
// ..., 86-89) holding a row within kHoughWindowRows of its gradient row
// (modulo 90), or every row where it has none. The largest cell so found
// (the first in (m, rho) order) gives the refined rows, its m +-
// kHoughRefineRows (modulo 90), which every point of the polarity votes
// again in full; the peak is the largest cell of those rows, the first in
// (m, rho) order. Only the refined rows hold full counts; the other rows
// hold windowed counts, and a row no point voted holds whatever the
// workspace held. `frame` must be the one the points came from. Statuses:
// as hough_transform's.
constexpr int kHoughWindowRows = 8;
constexpr int kHoughRefineRows = 2;
Status hough_transform_windowed(const Frame& frame, const EdgePoints& points, HoughWorkspace* workspace,
                                HoughPeak peaks[kPolarities]) noexcept;

// The gradient row's rule alone, for a gradient g = (gx, gy) (the Sobel's:
// |gx|, |gy| <= kSobelMax). Statuses: invalid_argument (a null pointer, g =
// 0, a component beyond kSobelMax; *row untouched).
constexpr std::int32_t kSobelMax = 4 * 255;
Status gradient_row(std::int32_t gx, std::int32_t gy, std::int32_t* row) noexcept;

// ------------------------------------------------------------------ segments

enum class LineKind : std::uint8_t { wall, line, unknown };

struct LineSegment {
  Polarity polarity;
  std::int32_t m;            // theta = 2m deg
  std::int32_t rho;          // whole pixels
  std::int32_t votes;        // the peak's count
  std::int32_t reliability;  // points within near_distance of the line (sec. 2.3.5)
  std::int32_t first, last;  // the two extreme ones (indices into EdgePoints)
  subpx_q8 x0, y0, x1, y1;   // their positions: the segment's endpoints
  // The brighter (not field) side: +1 toward +(cos theta, sin theta), -1 against.
  std::int8_t bright;
  LineKind kind;                   // set by classify_segment or classify_band
  std::int32_t field_pixels[2];    // classify_segment: dark-green pixels on the -normal and +normal sides
  std::uint8_t band[3];            // classify_band: samples that found a narrow band, an open one, another
};

// Thesis sec. 2.3.4: the points of that polarity near the peak's line, the
// two extreme ones along it (ties: the earlier point), reliability = their
// number. kind is left unknown until classify_segment.
// Statuses: no_segment (no peak, or reliability below min_reliability;
// *out untouched), invalid_argument (null pointer, bad parameters, a peak
// outside the accumulator).
Status segment_from_peak(const EdgePoints& points, Polarity polarity, const HoughPeak& peak,
                         const LineParams& params, LineSegment* out) noexcept;

// Thesis sec. 2.3.5: wall / line / unknown by the dark-green pixels on each
// side of the segment's line (pixel centres exactly on it count for
// neither). Sets segment->field_pixels and segment->kind.
// Statuses: invalid_argument (null pointer, bad parameters or segment).
Status classify_segment(const FieldMask& field, const LineParams& params, LineSegment* segment) noexcept;

// ------------------------------------------------------------------ observation

// The segment seen from the robot (thesis sec. 4.3.1): its endpoints on the
// field, and the line through them as lambda (the distance from the robot
// origin) and zeta = atan2(-X_r, Y_r) of the foot (X_r, Y_r) of the
// perpendicular. Where an endpoint does not meet the field within max_range
// (above the horizon, or too far) the segment is clipped to the part that does.
struct LineObservation {
  Status status;           // ok, or why the segment is unusable (observe_segment)
  bool clipped[2];         // the endpoint was moved along the segment
  subpx_q8 end_px[4];      // x0, y0, x1, y1 used (after clipping)
  GroundPoint end[2];      // Sigma_robot, mm_q4
  mm_q4 lambda;
  Angle zeta;
  // The field (dark-green) side of the line is the robot's side: a wall's foot
  // or a painted line's near edge; false for a painted line's far edge.
  bool field_toward_robot;
};

// Statuses (also in out->status, with *out filled as far as it goes):
// ok; behind_camera (no part of the segment meets the field in front of the
// lens), out_of_range (no part within max_range), degenerate_segment (both
// endpoints meet the field at the same point), too_short (the usable part is
// shorter than min_length on the field), camera_below_ground,
// invalid_argument (null pointer, bad parameters, endpoints outside the image).
Status observe_segment(const LineSegment& segment, const CameraTransform& transform, const CameraModel& camera,
                       const LineParams& params, LineObservation* out) noexcept;

// KindRule::band (docs/lines.md, "Kind"), after
// observe_segment: at kBandSamples points of the usable part, the run of
// non-carpet pixels from the edge toward its bright side (along the image
// axis nearer the edge's normal), measured on the field against the edge's
// ground line. narrow: carpet again within 2 x 25 mm; open: no carpet up to
// the border and wider than 2 x 25 mm (or off the field); other: the rest.
// line: kBandLine narrow samples or more; wall: kBandWall open, none narrow,
// and the carpet on the robot's side (a far edge has carpet beyond it); else
// unknown. An unusable observation leaves the kind unknown. Sets
// segment->kind and segment->band (narrow, open, other).
// Statuses: invalid_argument (null pointer, bad segment, a usable
// observation with endpoints outside the image or beyond 8 m; nothing
// written).
constexpr int kBandSamples = 5, kBandLine = 2, kBandWall = 3;
Status classify_band(const FieldMask& field, const CameraTransform& transform, const CameraModel& camera,
                     const LineObservation& observation, LineSegment* segment) noexcept;

// ------------------------------------------------------------------ all of it

constexpr int kMaxLineSegments = kPolarities;

// A painted line both of whose edges are usable segments of kind line, seen
// as one line through its centre (docs/lines.md, "One reading a painted
// line"): lambda the mean of the edges', zeta the mean of theirs.
struct PaintedLine {
  bool paired;  // false: no such pair (lambda and zeta 0)
  mm_q4 lambda;
  Angle zeta;
};

struct LineResult {
  std::int32_t edge_points, edge_points_dropped;
  HoughPeak peaks[kPolarities];
  std::int32_t count;  // segments found, at most one per polarity, in polarity order (left, right)
  LineSegment segments[kMaxLineSegments];
  LineObservation observations[kMaxLineSegments];
  PaintedLine painted;
};

// The two edges of one painted line: both usable and of kind line, one with
// the carpet on the robot's side (the near edge) and one with it beyond,
// zeta within kPairZeta of each other and the far edge's lambda 0 to
// kPairGap beyond the near edge's. Sets *out (paired false when they are
// not). Statuses: invalid_argument (a null pointer, a count outside
// 0 .. kMaxLineSegments).
constexpr Angle kPairZeta{static_cast<std::uint32_t>((std::uint64_t{10} << 32) / 360)};  // 10 deg
constexpr mm_q4 kPairGap = 100 * kMmOne;
Status pair_edges(const LineResult& lines, PaintedLine* out) noexcept;

struct LineWorkspace {
  FieldMask field;
  EdgeWorkspace edge_scratch;
  EdgePoints points;
  HoughWorkspace hough;
};

// The whole wall/line step of one frame: every stage above in order.
// Statuses: invalid_argument (null pointers, bad parameters; *out untouched).
// An unusable observation is not a failure: see observations[i].status.
// A frame whose carpet edge gives more than kMaxEdgePoints edge points is
// not measured (edge_points_dropped > 0, no peak, no segment): a field scene
// gives a few hundred at most (292 over the corpus), and the Hough over the
// first kMaxEdgePoints, in raster order, would see only the image's top. A
// frame of noise gives about 1,650 (docs/lines.md, "Too many edge points").
Status extract_lines(const Frame& frame, const CameraTransform& transform, const CameraModel& camera,
                     const LineParams& params, LineWorkspace* workspace, LineResult* out) noexcept;

}  // namespace turf

#endif  // TURF_LINES_HPP
