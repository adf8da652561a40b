// turf render --pose X,Y,THETA_DEG --tilt DEG --pan DEG --roll DEG
//             (--posture NAME | --legs H1,H2,H3) [--robot X,Y,THETA_DEG,red|blue]...
//             [--ball X,Y] [--clutter N] [--green-person] [--no-lines]
//             [--camera pinhole|thesis] [--clean] [--seed N] -o NAME.pam [--png FILE]
// Renders one synthetic frame (NAME.pam) and its camera state and truth
// (NAME.json); --png also writes a picture for people.
#include <cstdio>
#include <cstring>
#include <string>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/png_writer.hpp"
#include "sim/frame_files.hpp"
#include "sim/render.hpp"

namespace turf {
namespace cli {

namespace {

constexpr const char* kUsage =
    "usage: turf render --pose X,Y,THETA_DEG --tilt DEG --pan DEG --roll DEG (--posture NAME | --legs H1,H2,H3) "
    "[--robot X,Y,THETA_DEG,red|blue]... [--ball X,Y] [--clutter N] [--green-person] [--no-lines] "
    "[--camera pinhole|thesis] [--clean] [--seed N] -o NAME.pam [--png FILE]";

bool parse_robot(const char* text, sim::OtherRobot* out) {
  const std::string s(text);
  const auto comma = s.rfind(',');
  if (comma == std::string::npos) return false;
  const std::string team = s.substr(comma + 1);
  double p[3];
  if ((team != "red" && team != "blue") || !parse_triple(s.substr(0, comma).c_str(), p)) return false;
  *out = sim::OtherRobot{sim::Pose{p[0], p[1], p[2]}, team == "red" ? sim::Team::red : sim::Team::blue};
  return true;
}

bool parse_pair(const char* text, double* a, double* b) {
  const std::string s(text);
  const auto comma = s.find(',');
  return comma != std::string::npos && parse_number(s.substr(0, comma).c_str(), a) &&
         parse_number(s.substr(comma + 1).c_str(), b);
}

}  // namespace

int render_command(int argc, char** argv) {
  CameraOptions camera;
  sim::RenderRequest req;
  bool have_pose = false, clean = false;
  std::string out, png;
  for (int i = 1; i < argc; ++i) {
    std::string why;
    const OptionResult r = parse_camera_option(argc, argv, &i, &camera, &why);
    if (r == OptionResult::bad) return fail(Status::invalid_argument, why, true);
    if (r == OptionResult::taken) continue;
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    double p[3];
    if (a == "--pose" && has_value && parse_triple(argv[i + 1], p)) {
      req.pose = sim::Pose{p[0], p[1], p[2]};
      have_pose = true;
      ++i;
    } else if (a == "--robot" && has_value) {
      sim::OtherRobot robot{};
      if (!parse_robot(argv[++i], &robot)) return fail(Status::invalid_argument, "--robot needs X,Y,THETA_DEG,red|blue", true);
      req.scene.robots.push_back(robot);
    } else if (a == "--ball" && has_value) {
      if (!parse_pair(argv[++i], &req.scene.ball_x_mm, &req.scene.ball_y_mm)) {
        return fail(Status::invalid_argument, "--ball needs X,Y in mm", true);
      }
      req.scene.ball = true;
    } else if (a == "--clutter" && has_value) {
      double n = 0;
      if (!parse_number(argv[++i], &n) || n < 0 || n > 100 || n != static_cast<int>(n)) {
        return fail(Status::invalid_argument, "--clutter needs a count from 0 to 100", true);
      }
      req.scene.clutter = static_cast<int>(n);
    } else if (a == "--green-person") {
      req.scene.green_person = true;
    } else if (a == "--no-lines") {
      req.scene.painted_lines = false;
    } else if (a == "--clean") {
      clean = true;
    } else if (a == "--seed" && has_value) {
      double n = 0;
      if (!parse_number(argv[++i], &n) || n < 0 || n > 9007199254740992.0 || n != static_cast<double>(static_cast<long long>(n))) {
        return fail(Status::invalid_argument, "--seed needs a whole number from 0 to 2^53", true);
      }
      req.seed = static_cast<std::uint64_t>(n);
    } else if (a == "-o" && has_value) {
      out = argv[++i];
    } else if (a == "--png" && has_value) {
      png = argv[++i];
    } else {
      return fail(Status::invalid_argument, "unknown or incomplete option " + a + "; " + kUsage, true);
    }
  }
  Status status = Status::ok;
  std::string why;
  if (!have_pose || out.empty()) return fail(Status::invalid_argument, std::string("--pose and -o are required; ") + kUsage, true);
  if (!finish_camera_options(&camera, &status, &why)) return fail(status, why, true);
  req.reading = sim::CameraState{camera.tilt, camera.pan, camera.roll,
                                 {{camera.legs_mm[0], camera.legs_mm[1], camera.legs_mm[2]}}};
  req.settings = clean ? sim::RenderSettings::clean() : sim::RenderSettings::thesis_conditions();
  req.settings.camera = camera.kind;
  req.scene.clutter_seed = req.seed;

  Frame frame{};
  sim::Truth truth;
  if (!sim::render(req, &frame, &truth, &why)) return fail(Status::invalid_argument, why);
  if (!sim::write_frame(out, frame, &why) || !sim::write_sidecar(sim::sidecar_path(out), sim::sidecar_json(req, truth), &why) ||
      (!png.empty() && !write_frame_png(png, frame, 4, &why))) {
    return fail(Status::invalid_argument, why);
  }
  std::printf("{\"status\":\"ok\",\"frame\":%s,\"sidecar\":%s,\"lines_in_view\":%zu,\"robots_in_view\":%zu}\n",
              json_string(out).c_str(), json_string(sim::sidecar_path(out)).c_str(), truth.lines.size(),
              truth.robots.size());
  return 0;
}

}  // namespace cli
}  // namespace turf
