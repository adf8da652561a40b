#include "cli/frame_step.hpp"

namespace turf {
namespace cli {

void add_frame_options(CLI::App* app, FrameStepOptions* o) {
  app->add_option("FRAME.pam", o->frame, "the frame (docs/formats.md)")->required();
  add_camera_options(app, &o->camera, "the side file's, else pinhole");
}

void add_reference_flag(CLI::App* app, FrameStepOptions* o, const std::string& help) {
  app->add_flag("--reference", o->reference, help);
}

void add_png_option(CLI::App* app, FrameStepOptions* o, const std::string& help) {
  app->add_option("--png", o->png, help)->type_name("FILE");
}

}  // namespace cli
}  // namespace turf
