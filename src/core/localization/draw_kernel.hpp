// Internal: the samples drawn from a reading (draw_from_reading.cpp) in two
// parts, so that a reset that draws up to 400 of them works out what depends
// only on the reading once: the candidates and eq. 4.3.12-4.3.13's sigmas of a
// wall/line reading, the context and sigmas of a landmark reading.
#ifndef TURF_CORE_DRAW_KERNEL_HPP
#define TURF_CORE_DRAW_KERNEL_HPP

#include <cstdint>

#include "landmark_kernel.hpp"
#include "likelihood_kernel.hpp"
#include "line_kernel.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace draw_kernel {

struct LineDraw {
  LineReading reading;
  std::int32_t first, count;  // the candidate lines of the reading's kind
  likelihood::LineSigma sigma;
};
// False for a reading draw_from_line refuses (a negative lambda, a kind with no name).
inline bool prepare_line(const LineReading& reading, LineDraw* out) noexcept {
  if (reading.lambda < 0 || !line_kernel::candidates(reading.kind, &out->first, &out->count)) return false;
  out->reading = reading;
  out->sigma = likelihood::line_sigma_at(reading.lambda);
  return true;
}
// draw_from_line's draws; attempts in 1 .. kMaxDrawAttempts, rng not null.
Status draw_line(const LineDraw& draw, std::int32_t attempts, Rng* rng, Pose* out) noexcept;

struct LandmarkDraw {
  landmark_kernel::LandmarkContext context;
  std::int64_t sigma_distance;  // mm_q4, at the read distance
  std::int64_t sigma_bearing;   // binary angle units
  // The directions from the landmark a sample is drawn in: arc_start + [0,
  // arc_span), the half circle towards the field less the ends that a distance
  // within 4 sds of the read one cannot put inside the field (landmark_arc).
  Angle arc_start;
  std::uint32_t arc_span;
};
// The arc of LandmarkDraw for a context and sigma_d (draw_from_reading.cpp).
void landmark_arc(const landmark_kernel::LandmarkContext& c, std::int64_t sigma_d, LandmarkDraw* out) noexcept;
// False for a reading draw_from_landmark refuses; params already checked (check_filter_params).
inline bool prepare_landmark(const LandmarkReading& reading, const FilterParams& params, LandmarkDraw* out) noexcept {
  if (!landmark_kernel::make_context(reading, params, &out->context)) return false;
  out->sigma_distance = landmark_kernel::distance_sd(out->context, static_cast<std::uint32_t>(reading.distance));
  out->sigma_bearing = angle_from_deg_q16(params.landmark_bearing_sd_deg_q16).bam;
  landmark_arc(out->context, out->sigma_distance, out);
  return true;
}
// A drawn distance is clamped to kLandmarkDrawReachMm (tables.hpp): a point
// beyond is outside the field whatever its direction, and the clamped
// distance times a q12 sine fits 32 bits.
constexpr std::int64_t kLandmarkDrawReach = std::int64_t{kLandmarkDrawReachMm} * kMmOne;
static_assert(kLandmarkDrawReach * 4096 < (std::int64_t{1} << 31), "the draw's products fit int32");
// draw_from_landmark's draws; attempts in 1 .. kMaxDrawAttempts, rng not null.
Status draw_landmark(const LandmarkDraw& draw, std::int32_t attempts, Rng* rng, Pose* out) noexcept;

}  // namespace draw_kernel
}  // namespace turf

#endif  // TURF_CORE_DRAW_KERNEL_HPP
