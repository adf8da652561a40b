// The camera-state options of `turf ground`, `render`, `lines` and `robots`:
// --tilt --pan --roll DEG, --legs H1,H2,H3 | --posture NAME, --camera MODEL.
#ifndef TURF_CLI_CAMERA_OPTIONS_HPP
#define TURF_CLI_CAMERA_OPTIONS_HPP

#include "cli/command.hpp"
#include "eval/frame_input.hpp"

namespace turf {
namespace cli {

// Binds the options to *o (each sets its have_ flag). `model_help` says
// where the camera model comes from when --camera is not given.
void add_camera_options(CLI::App* app, eval::CameraOptions* o, const std::string& model_help);

// "X,Y,Z" (or any count): the numbers of a comma-separated option.
CLI::Option* add_numbers(CLI::App* app, const std::string& flag, std::vector<double>* values, std::size_t count,
                         const std::string& type, const std::string& help);

}  // namespace cli
}  // namespace turf

#endif  // TURF_CLI_CAMERA_OPTIONS_HPP
