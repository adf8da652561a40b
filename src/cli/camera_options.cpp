#include "cli/camera_options.hpp"

namespace turf {
namespace cli {

namespace {

void add_angle(CLI::App* app, const std::string& flag, double* value, bool* have, const std::string& help) {
  app->add_option_function<double>(
         flag,
         [value, have](double v) {
           *value = v;
           *have = true;
         },
         help)
      ->type_name("DEG");
}

}  // namespace

CLI::Option* add_numbers(CLI::App* app, const std::string& flag, std::vector<double>* values, std::size_t count,
                         const std::string& type, const std::string& help) {
  return app->add_option(flag, *values, help)
      ->delimiter(',')
      ->expected(static_cast<int>(count))
      ->type_name(type)
      ->allow_extra_args(false);
}

void add_camera_options(CLI::App* app, eval::CameraOptions* o, const std::string& model_help) {
  add_angle(app, "--tilt", &o->tilt_deg, &o->have_tilt, "head tilt (all three angles or none)");
  add_angle(app, "--pan", &o->pan_deg, &o->have_pan, "head pan");
  add_angle(app, "--roll", &o->roll_deg, &o->have_roll, "head roll");
  app->add_option_function<std::vector<double>>(
         "--legs",
         [o](const std::vector<double>& v) {
           for (std::size_t k = 0; k < 3; ++k) o->legs_mm[k] = v[k];
           o->have_legs = true;
         },
         "leg heights in mm (or --posture)")
      ->delimiter(',')
      ->expected(3)
      ->type_name("H1,H2,H3");
  app->add_option("--posture", o->posture, "a Table 3.1 posture (or --legs)")->type_name("NAME");
  add_choice(app, "--camera", &o->kind, kCameraKindNames, "the camera model (default: " + model_help + ")")
      ->each([o](const std::string&) { o->have_kind = true; });
}

}  // namespace cli
}  // namespace turf
