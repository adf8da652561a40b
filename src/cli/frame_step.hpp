// What `turf lines`, `turf robots` and `turf landmarks` share: one frame and
// the camera state it was read with, one step on it by the core or the
// reference, its picture when asked for, its report as JSON.
#ifndef TURF_CLI_FRAME_STEP_HPP
#define TURF_CLI_FRAME_STEP_HPP

#include <memory>
#include <string>

#include "cli/camera_options.hpp"
#include "eval/frame_reports.hpp"

namespace turf {
namespace cli {

struct FrameStepOptions {
  std::string frame, png;
  eval::CameraOptions camera;
  bool reference = false;
};

// FRAME.pam (required) and the camera options.
void add_frame_options(CLI::App* app, FrameStepOptions* o);
// --reference (`help`: what runs instead of the core).
void add_reference_flag(CLI::App* app, FrameStepOptions* o,
                        const std::string& help = "run the double-precision reference instead of the core");
// --png FILE (`help`: what the picture shows).
void add_png_option(CLI::App* app, FrameStepOptions* o, const std::string& help);

// Loads the frame (its side file's reading unless the options give the
// state), runs `step(input, implementation, &report, &failure)`, writes
// `picture(path, frame, report, &error)` when --png was given and prints
// `to_json(report)`; returns the exit status (failures as fail()).
template <typename Report, typename Step, typename Picture, typename ToJson>
int run_frame_step(const FrameStepOptions& o, Step step, Picture picture, ToJson to_json) {
  const auto input = std::make_unique<eval::FrameWithCamera>();
  eval::Failure f;
  if (!eval::load_frame(o.frame, o.camera, eval::CameraSource::reading, input.get(), &f)) return fail(f);
  Report report;
  const eval::Implementation impl = o.reference ? eval::Implementation::reference : eval::Implementation::core;
  if (!step(*input, impl, &report, &f)) return fail(f);
  std::string why;
  if (!o.png.empty() && !picture(o.png, input->frame, report, &why)) return fail("cannot_write", why);
  return print_json(to_json(report));
}

}  // namespace cli
}  // namespace turf

#endif  // TURF_CLI_FRAME_STEP_HPP
