// The scenario corpus (host only): the thesis's experiment set-ups (spec
// sec. 5) and random game-like scenes, as render requests with names.
// Deterministic: the same seed gives the same list, and so the same bytes.
#ifndef TURF_SIM_CORPUS_HPP
#define TURF_SIM_CORPUS_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "host/json.hpp"
#include "sim/render.hpp"

namespace turf {
namespace sim {

struct CorpusFrame {
  std::string name;      // file stem, unique
  std::string scenario;  // line400, touch, table51, robot_ahead, random
  host::Json params;     // the scenario's own parameters
  RenderRequest request;
};

std::vector<CorpusFrame> corpus_frames(std::uint64_t seed, const RenderSettings& settings);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_CORPUS_HPP
