// turf robots FRAME.pam [--tilt DEG --pan DEG --roll DEG (--legs H1,H2,H3 | --posture NAME)]
//             [--camera pinhole|thesis] [--reference] [--png FILE]
// The other robots of one frame (thesis sec. 2.4): where each stands on the
// field, as one JSON object; docs/robots.md describes every field.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/png_writer.hpp"
#include "reference/robots.hpp"
#include "sim/json.hpp"
#include "turf/robots.hpp"

namespace turf {
namespace cli {

namespace {

constexpr const char* kUsage =
    "usage: turf robots FRAME.pam [--tilt DEG --pan DEG --roll DEG (--legs H1,H2,H3 | --posture NAME)] "
    "[--camera pinhole|thesis] [--foot pixel|edge] [--reference] [--png FILE]";

constexpr const char* kHelp = R"(turf robots: the other robots of one frame (thesis sec. 2.4): the pixel
where each stands on the carpet, and that point on the field.

usage: turf robots FRAME.pam [options]

The camera state is the frame's side file FRAME.json (the robot's reading)
unless given, as for `turf lines`:
  --tilt DEG --pan DEG --roll DEG   head angles (all three)
  --legs H1,H2,H3 | --posture NAME  leg heights in mm, or a Table 3.1 posture
  --camera pinhole|thesis           camera model (default: the side file's, else pinhole)
  --foot pixel|edge                 the found foot's image point: the first dark-green
                                    pixel's centre (the thesis), or half a step back from
                                    it, where the carpet begins (the default; docs/robots.md)
Output:
  --reference                       run the double-precision reference instead of the core
  --png FILE                        the frame 4x with each robot's centre (white), start
                                    line (yellow), searches (green: found dark green, grey:
                                    reached the border) and foot (red: found, orange: the
                                    robot is nearer than this)

Prints {"status":"ok","tilt":"ok"|"<status>","robots":[{"team":"red"|"blue","pixels",
"centre_px":[x,y],"foot_px":[x,y]|null,"found":true|false,"x_mm","y_mm","distance_mm",
"usable","why_unusable"}]} (mm in Sigma_robot: x right, y forward; null unless usable),
or {"status":"<name>","error":"..."} with exit status 1 (2 for bad usage).
)";

using sim::Json;

Json numbers(std::initializer_list<double> v) {
  Json a = Json::array();
  for (double x : v) a.push(Json::number(x));
  return a;
}

// One robot from either implementation.
struct RobotOut {
  Team team;
  int pixels;
  double centre_x, centre_y;
  bool searched;  // a search was made (phi defined)
  double start[kFootSearches][2];
  SearchResult result[kFootSearches];
  int pixel[kFootSearches][2];
  int foot_x, foot_y;
  bool found;
  Status status;
  double x_mm, y_mm, distance_mm;
};

Json robot_json(const RobotOut& r) {
  const bool usable = r.status == Status::ok;
  return Json::object()
      .set("team", Json::string(r.team == Team::red ? "red" : "blue"))
      .set("pixels", Json::number(r.pixels))
      .set("centre_px", numbers({r.centre_x, r.centre_y}))
      .set("foot_px", r.searched ? numbers({static_cast<double>(r.foot_x), static_cast<double>(r.foot_y)}) : Json())
      .set("found", Json::boolean(r.found))
      .set("x_mm", usable ? Json::number(r.x_mm) : Json())
      .set("y_mm", usable ? Json::number(r.y_mm) : Json())
      .set("distance_mm", usable ? Json::number(r.distance_mm) : Json())
      .set("usable", Json::boolean(usable))
      .set("why_unusable", usable ? Json() : Json::string(status_name(r.status)));
}

void draw(Canvas* canvas, const std::vector<RobotOut>& robots, int scale) {
  const auto at = [scale](double v) { return (v + 0.5) * scale; };
  for (const RobotOut& r : robots) {
    if (r.searched) {
      for (int i = 0; i < kFootSearches; ++i) {
        if (r.result[i] == SearchResult::outside) continue;
        const Rgb c = r.result[i] == SearchResult::found ? Rgb{60, 200, 60} : Rgb{150, 150, 150};
        canvas->line(at(r.start[i][0]), at(r.start[i][1]), at(r.pixel[i][0]), at(r.pixel[i][1]), 1.0, c);
      }
      const int e = kFootSearches - 1;
      canvas->line(at(r.start[0][0]), at(r.start[0][1]), at(r.start[e][0]), at(r.start[e][1]), 1.5, Rgb{250, 220, 0});
      const Rgb foot = r.found ? Rgb{230, 30, 30} : Rgb{255, 140, 0};
      const int fx = static_cast<int>(at(r.foot_x)), fy = static_cast<int>(at(r.foot_y));
      canvas->fill_rect(fx - scale / 2 - 1, fy - scale / 2 - 1, fx + scale / 2 + 1, fy + scale / 2 + 1, foot);
    }
    const double cx = at(r.centre_x), cy = at(r.centre_y);
    canvas->line(cx - 2 * scale, cy, cx + 2 * scale, cy, 1.5, Rgb{255, 255, 255});
    canvas->line(cx, cy - 2 * scale, cx, cy + 2 * scale, 1.5, Rgb{255, 255, 255});
  }
}

}  // namespace

int robots_command(int argc, char** argv) {
  CameraOptions camera;
  bool reference = false;
  FootRule rule = kDefaultFootRule;
  bool pixel_rule = false;
  std::string frame_path, png;
  for (int i = 1; i < argc; ++i) {
    std::string why;
    const OptionResult r = parse_camera_option(argc, argv, &i, &camera, &why);
    if (r == OptionResult::bad) return fail(Status::invalid_argument, why, true);
    if (r == OptionResult::taken) continue;
    const std::string a = argv[i];
    if (a == "--help") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--reference") {
      reference = true;
    } else if (a == "--png" && i + 1 < argc) {
      png = argv[++i];
    } else if (a == "--foot" && i + 1 < argc && parse_choice(argv[i + 1], "pixel", "edge", &pixel_rule)) {
      rule = pixel_rule ? FootRule::pixel : FootRule::edge;
      ++i;
    } else if (a.size() > 1 && a[0] == '-') {
      return fail(Status::invalid_argument, "unknown or incomplete option " + a + "; " + kUsage, true);
    } else if (frame_path.empty()) {
      frame_path = a;
    } else {
      return fail(Status::invalid_argument, kUsage, true);
    }
  }
  if (frame_path.empty()) return fail(Status::invalid_argument, std::string("no frame given; ") + kUsage, true);
  const auto input = std::make_unique<FrameInput>();
  if (const int rc = read_frame_input(frame_path, camera, input.get())) return rc;

  std::vector<RobotOut> robots;
  Status tilt = Status::ok;
  if (reference) {
    const ref::Planes planes = ref::median_filter(input->frame);
    double phi_deg = 0;
    tilt = ref::image_tilt(input->ref_transform, &phi_deg);
    for (const ref::BlobD& b : ref::find_stickers(planes)) {
      RobotOut r{b.team, b.pixels, b.centre_x, b.centre_y, false, {}, {}, {}, 0, 0, false, tilt, 0, 0, 0};
      if (tilt == Status::ok) {
        const ref::SearchD s = ref::search_foot(input->frame, planes, b.centre_x, b.centre_y, phi_deg);
        r.searched = true;
        for (int i = 0; i < kFootSearches; ++i) {
          r.start[i][0] = s.start_x[i];
          r.start[i][1] = s.start_y[i];
          r.result[i] = s.result[i];
          r.pixel[i][0] = s.pixel_x[i];
          r.pixel[i][1] = s.pixel_y[i];
        }
        r.foot_x = s.foot_x;
        r.foot_y = s.foot_y;
        r.found = s.found;
        const ref::ObservationD o = ref::observe_foot(s, rule, input->ref_transform, kErs1100Camera, input->camera.kind);
        r.status = o.status;
        r.x_mm = o.x_mm;
        r.y_mm = o.y_mm;
        r.distance_mm = o.distance_mm;
      }
      robots.push_back(r);
    }
  } else {
    const auto workspace = std::make_unique<RobotWorkspace>();
    const auto result = std::make_unique<RobotResult>();
    const Status s =
        extract_robots(input->frame, input->transform, input->model, rule, workspace.get(), result.get());
    if (s != Status::ok) return fail(s, "the robot step failed");
    tilt = result->tilt;
    for (int k = 0; k < result->count; ++k) {
      const StickerBlob& b = result->blobs[k];
      const FootSearch& f = result->searches[k];
      const RobotObservation& o = result->observations[k];
      const bool searched = tilt == Status::ok;
      RobotOut r{b.team, b.pixels, b.centre_x / 256.0, b.centre_y / 256.0, searched, {}, {}, {}, f.foot_x, f.foot_y,
                 o.found, o.status, o.position.x / 16.0, o.position.y / 16.0, o.distance / 16.0};
      for (int i = 0; searched && i < kFootSearches; ++i) {
        r.start[i][0] = f.start_x[i] / 16384.0;
        r.start[i][1] = f.start_y[i] / 16384.0;
        r.result[i] = f.result[i];
        r.pixel[i][0] = f.pixel_x[i];
        r.pixel[i][1] = f.pixel_y[i];
      }
      robots.push_back(r);
    }
  }
  if (!png.empty()) {
    constexpr int kScale = 4;
    Canvas canvas = luminance_canvas(input->frame, kScale);
    draw(&canvas, robots, kScale);
    std::string why;
    if (!canvas.write(png, &why)) return fail("cannot_write", why);
  }
  Json list = Json::array();
  for (const RobotOut& r : robots) list.push(robot_json(r));
  Json out = Json::object();
  out.set("status", Json::string("ok")).set("tilt", Json::string(status_name(tilt))).set("robots", std::move(list));
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

}  // namespace cli
}  // namespace turf
