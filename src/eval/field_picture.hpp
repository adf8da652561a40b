// A picture of the field seen from above (host only): the walls, painted
// lines, landmarks and robots, and a closed-loop run on it: the true path,
// the estimated path, the particle clouds at a few steps and the walls/lines
// observed (placed with the true pose). For `turf simulate` (docs/experiments.md).
#ifndef TURF_EVAL_FIELD_PICTURE_HPP
#define TURF_EVAL_FIELD_PICTURE_HPP

#include <string>
#include <vector>

#include "sim/return_task.hpp"

namespace turf {
namespace eval {

// Writes the picture of `run` (traced) with `clouds` particle clouds spread
// over its steps, and the standing robots at their poses. False with a message.
bool write_field_picture(const std::string& path, const sim::ReturnRun& run, const std::vector<sim::FieldPose>& robots,
                         int clouds, std::string* error);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_FIELD_PICTURE_HPP
