// How far a wall/line observation (observe_segment) may be from the double
// reference's (ref::observe), and where the two may decide differently: the
// bounds of the differential test widened by what the endpoints' error does
// to a short segment (docs/reliability.md, findings 6, 8, 9 and 10). Shared by
// the lines fuzz target and tests/test_lines_short_segments.cpp.
#ifndef TURF_TESTS_LINES_OBSERVATION_BOUNDS_HPP
#define TURF_TESTS_LINES_OBSERVATION_BOUNDS_HPP

#include <cmath>

#include "reference/lines.hpp"
#include "turf/lines.hpp"

namespace turf {
namespace testing {

struct ObservationComparison {
  // Finding 9: degenerate_segment, too_short and ok are decided on the core's
  // 1/256 mm endpoints, the reference's on its own. Where the endpoints meet
  // the field closer than their error (0.1 mm each) or the length is within
  // 0.2 mm of min_length, either may say it.
  bool length_decision_differs;
  bool statuses_agree;  // equal, or a length decision within those limits
  bool compared;        // both ok: the values below are set
  double lambda_error_mm, lambda_bound_mm;
  double zeta_error_deg, zeta_bound_deg;
  // Finding 8: a line through the robot's origin to within the lambda bound
  // has two normals, (lambda, zeta) and (-lambda, zeta + 180 deg); the two may
  // take either. Then zeta is compared modulo 180 deg, and lambda + the
  // reference's lambda must be within the bound.
  bool normals_differ;
  bool within() const {
    return statuses_agree && (!compared || (lambda_error_mm <= lambda_bound_mm && zeta_error_deg <= zeta_bound_deg));
  }
};

inline ObservationComparison compare_observation(const LineObservation& o, const ref::ObservationD& qo,
                                                 const LineParams& params) {
  ObservationComparison c{};
  const double length = std::hypot(qo.end_mm[2] - qo.end_mm[0], qo.end_mm[3] - qo.end_mm[1]);
  const auto length_decision = [](Status s) {
    return s == Status::ok || s == Status::degenerate_segment || s == Status::too_short;
  };
  if (o.status != qo.status && length_decision(o.status) && length_decision(qo.status)) {
    const double core_length = std::hypot(o.end[1].x - o.end[0].x, o.end[1].y - o.end[0].y) / 16.0;
    c.length_decision_differs = true;
    c.statuses_agree = std::fmin(length, core_length) <= 0.2 || std::fabs(length - params.min_length / 16.0) <= 0.2;
    return c;
  }
  c.statuses_agree = o.status == qo.status;
  if (!c.statuses_agree || o.status != Status::ok) return c;
  c.compared = true;
  // Findings 6 and 10: the endpoints' error (their 1/16 mm grid,
  // ground_point's 0.1 mm) turns a segment L long by about 0.2 mm / L, about
  // a point of the segment: zeta by that, lambda by up to that times the
  // farther endpoint's distance from the robot. Beyond it, the differential
  // test's bounds for the corpus's segments (0.5 mm, 0.05 deg).
  const double turn = length > 0 ? 0.2 / length : 3.2;  // radians
  const double reach = std::fmax(std::hypot(qo.end_mm[0], qo.end_mm[1]), std::hypot(qo.end_mm[2], qo.end_mm[3]));
  const double lambda = o.lambda / 16.0;
  c.lambda_bound_mm = 0.5 + turn * reach;
  c.lambda_error_mm = std::fabs(lambda - qo.lambda_mm);
  double dz = std::remainder(angle_to_deg_q16(o.zeta) / 65536.0 - qo.zeta_deg, 360.0);
  if (std::fabs(dz) > 90.0 && lambda <= c.lambda_bound_mm && qo.lambda_mm <= c.lambda_bound_mm) {
    c.normals_differ = true;
    c.lambda_error_mm = lambda + qo.lambda_mm;
    dz -= std::copysign(180.0, dz);
  }
  c.zeta_bound_deg = 0.05 + turn * 180.0 / 3.14159265358979;
  c.zeta_error_deg = std::fabs(dz);
  return c;
}

}  // namespace testing
}  // namespace turf

#endif  // TURF_TESTS_LINES_OBSERVATION_BOUNDS_HPP
