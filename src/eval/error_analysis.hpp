// The thesis's theoretical error analysis (sec. 5.2, Fig. 5.1-5.3) on the
// reference geometry: the error of the field point seen at the image centre
// as a function of its distance, while the tilt varies (pan = roll = 0,
// posture (80, 75, 125)).
#ifndef TURF_EVAL_ERROR_ANALYSIS_HPP
#define TURF_EVAL_ERROR_ANALYSIS_HPP

#include <vector>

#include "turf/camera.hpp"

namespace turf {
namespace eval {

struct ErrorSample {
  double tilt_deg;
  double distance_mm;  // |(x_r, y_r)| of the true point
  double error_mm;     // |delta y_r|, as the thesis plots it
};

// Fig. 5.1 (eq. 5.2.2, m = 0, n = 1): the point extracted one pixel lower.
std::vector<ErrorSample> pixel_shift_errors(CameraKind kind, double tilt_step_deg);

// Fig. 5.2 (right front leg dh lower, left rear leg dh higher than the
// table) and Fig. 5.3 (both front legs dh lower), eq. 5.2.8: the point
// computed with the table's heights against the true one.
enum class LegShift { right_front_down_left_rear_up, front_legs_down };
std::vector<ErrorSample> leg_height_errors(CameraKind kind, LegShift shift, double dh_mm, double tilt_step_deg);

// The largest distance up to which every sample's error is within 10% of
// its distance (samples sorted by distance; 0 if the nearest one fails).
double ten_percent_distance(std::vector<ErrorSample> samples);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_ERROR_ANALYSIS_HPP
