#include "sim/filter_checks.hpp"

#include <cstdint>

namespace turf {
namespace sim {

namespace {

bool beyond_limit(const Pose& p) {
  return p.x < -kPoseLimit || p.x > kPoseLimit || p.y < -kPoseLimit || p.y > kPoseLimit;
}

}  // namespace

void check_filter_state(const ParticleFilter& f, std::vector<std::string>* broken) {
  std::uint64_t sum = 0;
  bool beyond = false;
  for (const Particle& p : f.particles) {
    sum += p.weight;
    beyond = beyond || beyond_limit(p.pose);
  }
  if (sum == 0) broken->push_back("the weights sum to 0");
  if (beyond) broken->push_back("a particle beyond kPoseLimit");
  if ((f.rng.s[0] | f.rng.s[1] | f.rng.s[2] | f.rng.s[3]) == 0) broken->push_back("the generator's state is all zero");
}

void check_estimate(const PoseEstimate& e, std::vector<std::string>* broken) {
  if (e.sd_x < 0 || e.sd_y < 0 || e.sd_theta_deg_q16 < 0) broken->push_back("a negative spread");
  if (beyond_limit(e.mean)) broken->push_back("the estimate beyond kPoseLimit");
}

void keep_broken(const std::string& where, const std::string& what, long* count, std::vector<std::string>* first) {
  ++*count;
  if (first->size() < kFirstBrokenKept) first->push_back(where + ": " + what);
}

}  // namespace sim
}  // namespace turf
