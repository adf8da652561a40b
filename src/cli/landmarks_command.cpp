// turf landmarks FRAME.pam: the two-colour landmark pillars of one frame
// (thesis sec. 4.3): which pillar, how far and in which direction, as one
// JSON object; docs/landmarks.md describes every field.
#include "cli/frame_step.hpp"
#include "eval/pictures.hpp"

namespace turf {
namespace cli {

void add_landmarks_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<FrameStepOptions>();
  app->description(wrap(
      "turf landmarks: the two-colour landmark pillars of one frame (thesis sec. 4.3): each pink band stacked on "
      "or under a sky blue, green or yellow one, the pillar that names, and its distance and bearing from the "
      "robot (docs/landmarks.md). The camera state is the frame's side file FRAME.json (the robot's reading) "
      "unless given by the options, as for `turf lines`."));
  add_frame_options(app, o.get());
  add_reference_flag(app, o.get(),
                     "run the double-precision reference (distance by the height rule, as the core) instead of the "
                     "core");
  add_png_option(app, o.get(),
                 "the frame 4x in colour with each blob's bounding box in its colour, each pillar's axis (white: "
                 "usable, black with a red cross: not) and its name as a flag, the top band's colour over the "
                 "bottom's");
  app->footer(
      "Prints {\"status\":\"ok\",\"tilt\":\"ok\"|\"<status>\",\"landmarks\":[{\"landmark\":INDEX,\n"
      "\"name\":\"pink/sky blue\",\"top\":\"pink\",\"bottom\":\"sky blue\",\"px\":[x,y],\"pixels\",\n"
      "\"distance_mm\",\"bearing_deg\",\"clipped\",\"usable\",\"why_unusable\"}]}\n"
      "(INDEX into kLandmarks; px where the bands meet, in Sigma_image; the distance from\n"
      "the robot's origin, the bearing in degrees counter-clockwise from its forward axis,\n"
      "both null unless usable),\n"
      "or {\"status\":\"<name>\",\"error\":\"...\"} with exit status 1 (2 for bad usage).");
  app->callback([o, exit_status] {
    *exit_status = run_frame_step<eval::LandmarksReport>(*o, eval::report_landmarks, eval::write_landmarks_picture,
                                                         eval::landmarks_json);
  });
}

}  // namespace cli
}  // namespace turf
