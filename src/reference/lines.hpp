// The double-precision reference of the wall/line step (thesis sec. 2.3,
// 4.3.1), written straight from the rules of docs/lines.md: luminance
// ratios, rho = x cos + y sin, distances and projections in double, libm
// where the thesis uses trigonometry. It shares declared data with the core
// (kHoughTrig, kFieldLines, the parameter and result enums, LineParams),
// never code. Each stage takes its input as the core's stage got it,
// converted exactly to double, so that differences do not cascade.
//
// Two flavours: Flavour::reference rounds exactly where the core's formats
// round (sub-pixel offsets to 1/16 px, the Hough's q14 table), so that its
// decisions can be compared bit for bit; Flavour::ideal quantizes nothing
// (sub-pixel offsets exact, libm cos/sin for the Hough), to measure what
// fixed point costs.
#ifndef TURF_REFERENCE_LINES_HPP
#define TURF_REFERENCE_LINES_HPP

#include <array>
#include <vector>

#include "reference/camera_geometry.hpp"
#include "turf/lines.hpp"

namespace turf {
namespace ref {

enum class Flavour { reference, ideal };

struct EdgePointD {
  double x, y;  // pixels
  int px, py;
  EdgeAxis axis;
  int bright;  // +1 / -1 along the axis
  Polarity polarity;
};

// Sec. 2.3.1-2.3.3 (1).
std::vector<EdgePointD> edge_points(const Frame& frame, const LineParams& params, Flavour flavour);
// The core's points, exactly.
std::vector<EdgePointD> from_core(const EdgePoints& points);

// Sec. 2.3.3: the two accumulators, cells[p][m * kHoughRhoCells + rho - kHoughRhoMin].
struct Hough {
  std::array<std::vector<int>, kPolarities> cells;
  HoughPeak peaks[kPolarities];
};
Hough hough(const std::vector<EdgePointD>& points, Flavour flavour);

// HoughRule::windowed (hough_transform_windowed, lines.hpp), straight from
// its rule: each point's gradient row the first largest |g . (cos, sin)| over
// the 90 rows, its window the voting groups within kHoughWindowRows, every
// row of the first largest cell's m +- kHoughRefineRows voted again by every
// point. cells: the rows voted (the refined rows in full), 0 elsewhere.
struct WindowedHough {
  Hough hough;
  std::vector<int> gradient_row;  // per point; kHoughAngles: none
  std::array<std::vector<bool>, kPolarities> voted;  // per row
  HoughPeak windowed[kPolarities];  // before the refinement
};
WindowedHough hough_windowed(const Frame& frame, const std::vector<EdgePointD>& points, Flavour flavour);

// Sec. 2.3.4-2.3.5.
struct SegmentD {
  Polarity polarity;
  int m, rho, votes, reliability, first, last;
  double x0, y0, x1, y1;
  int bright;
  LineKind kind;
  int field_pixels[2];
  int band[3];  // classify_band: narrow, open, other samples
  // classify_band: the least, over the samples measured on the field, of
  // |band width - 50 mm| minus the core's error there (0.5 mm + 0.5 mm a
  // metre of the band's end from the robot); <= 0 where the core may count
  // the sample otherwise (a fuzz property). +infinity when none was measured.
  double band_margin_mm;
};
// no_segment or ok, as the core.
Status segment(const std::vector<EdgePointD>& points, Polarity polarity, const HoughPeak& peak,
               const LineParams& params, Flavour flavour, SegmentD* out);
void classify(const Frame& frame, const LineParams& params, Flavour flavour, SegmentD* segment);

// Sec. 4.3.1: ground points (mm, Sigma_robot), lambda (mm), zeta (deg).
struct ObservationD {
  Status status;
  bool clipped[2];
  double end_px[4];
  double end_mm[4];
  double lambda_mm, zeta_deg;
  bool field_toward_robot;
};
ObservationD observe(const SegmentD& segment, const Transform& transform, const CameraConstants& camera,
                     CameraKind kind, const LineParams& params, Flavour flavour);

// KindRule::band from the observation (the core's, exactly, or this
// reference's): the samples and the walk on the core's grid, the band's width
// on the field in double.
void classify_band(const Frame& frame, const Transform& transform, const CameraConstants& camera, CameraKind kind,
                   const ObservationD& observation, SegmentD* segment);

// The painted pair (pair_edges): lambda in mm, zeta in deg.
struct PaintedLineD {
  bool paired;
  double lambda_mm, zeta_deg;
};
PaintedLineD pair_edges(const std::vector<SegmentD>& segments, const std::vector<ObservationD>& observations);

// The whole step, as extract_lines.
struct LinesD {
  std::vector<EdgePointD> points;
  Hough hough;
  std::vector<SegmentD> segments;
  std::vector<ObservationD> observations;
  PaintedLineD painted;
};
LinesD extract_lines(const Frame& frame, const Transform& transform, const CameraConstants& camera, CameraKind kind,
                     const LineParams& params, Flavour flavour);

}  // namespace ref
}  // namespace turf

#endif  // TURF_REFERENCE_LINES_HPP
