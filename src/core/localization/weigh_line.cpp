// Sensor input (thesis sec. 4.2, eq. 4.2.1) from a wall/line reading: every
// particle's weight times P(reading | its pose), eq. 4.3.7-4.3.18.
//
// The same sums as line_kernel::likelihood_of, taken candidate by candidate
// over all the particles rather than particle by particle, so that a line's
// constants stay in registers through 400 pairs: first each particle's
// zeta + theta and its two diagonal projections into the workspace's poses
// (x: u for kappa = -45 deg, y: for 45 deg, theta: zeta + theta), then one
// pass a candidate adding its densities into the workspace's likelihoods.
#include <cstdint>

#include "line_kernel.hpp"
#include "turf/localization.hpp"
#include "weight_update.hpp"

namespace turf {

namespace {

// u_p of particle i for direction P (line_kernel::project: y, -x, then the
// diagonals from the scratch: `diagonal` is its x for kappa = -45 deg, its y
// for 45 deg; one instance serves both, for code room); every position is
// within kPoseLimit here.
template <int P>
mm_q4 projection(const ParticleFilter& f, const Pose* scratch, mm_q4 Pose::*diagonal, int i) noexcept {
  if (P == 0) return f.particles[i].pose.y;
  if (P == 1) return -f.particles[i].pose.x;
  return scratch[i].*diagonal;
}

// The line is a copy: its fields stay in registers through the loop.
template <int P>
void add_candidate(const line_kernel::LineContext& c, const SrlLine line, const ParticleFilter& f,
                   mm_q4 Pose::*diagonal, FilterWorkspace* ws) noexcept {
  for (int i = 0; i < kParticleCount; ++i) {
    line_kernel::PairTerms t{};
    const mm_q4 u = projection<P>(f, ws->poses, diagonal, i);
    if (line_kernel::within_reach(c, line, line.rho - u, ws->poses[i].theta, &t)) {
      ws->likelihood[i] += line_kernel::pair_gaussian(t);
    }
  }
}

}  // namespace

Status weigh_line(const LineReading& reading, ParticleFilter* filter, FilterWorkspace* workspace,
                  WeighResult* result) noexcept {
  line_kernel::LineContext c{};
  if (filter == nullptr || workspace == nullptr || result == nullptr || !line_kernel::make_context(reading, &c)) {
    return Status::invalid_argument;
  }
  bool inside = true;  // every position within kPoseLimit (only a caller can break it)
  for (int i = 0; i < kParticleCount; ++i) {
    const Pose& pose = filter->particles[i].pose;
    const mm_q4 x = clamp_to_pose_limit(pose.x), y = clamp_to_pose_limit(pose.y);
    inside &= (x == pose.x) & (y == pose.y);
    const line_kernel::Projections p = line_kernel::project(x, y);
    workspace->poses[i] = Pose{p.u[2], p.u[3], c.zeta + pose.theta};
    workspace->likelihood[i] = 0;
  }
  if (inside) {
    for (int j = c.first; j < c.first + c.count; ++j) {
      const SrlLine& line = kSrlLines.line[j];
      switch (line.direction) {
        case 0: add_candidate<0>(c, line, *filter, &Pose::x, workspace); break;
        case 1: add_candidate<1>(c, line, *filter, &Pose::x, workspace); break;
        case 2: add_candidate<2>(c, line, *filter, &Pose::x, workspace); break;
        default: add_candidate<2>(c, line, *filter, &Pose::y, workspace); break;
      }
    }
    for (int i = 0; i < kParticleCount; ++i) workspace->likelihood[i] = line_kernel::mixture(c, workspace->likelihood[i]);
  } else {
    // A caller's particle beyond the limit: particle by particle, each
    // position read at the limit (the same sums, the same bits).
    for (int i = 0; i < kParticleCount; ++i) {
      workspace->likelihood[i] = line_kernel::likelihood_of(c, filter->particles[i].pose);
    }
  }
  weight_update::apply(workspace->likelihood, c.best, filter, result);
  return Status::ok;
}

}  // namespace turf
