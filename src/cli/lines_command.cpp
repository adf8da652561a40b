// turf lines FRAME.pam [--tilt DEG --pan DEG --roll DEG (--legs H1,H2,H3 | --posture NAME)]
//            [--camera pinhole|thesis] [--polarity gradient|thesis] [--edge-pixel mixed|boundary]
//            [--reference] [--points] [--png FILE]
// The walls and lines of one frame (thesis sec. 2.3) and their observation
// (lambda, zeta) as one JSON object; docs/lines.md describes every field.
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/png_writer.hpp"
#include "reference/lines.hpp"
#include "sim/frame_files.hpp"
#include "sim/json.hpp"
#include "turf/lines.hpp"

namespace turf {
namespace cli {

namespace {

constexpr const char* kUsage =
    "usage: turf lines FRAME.pam [--tilt DEG --pan DEG --roll DEG (--legs H1,H2,H3 | --posture NAME)] "
    "[--camera pinhole|thesis] [--polarity gradient|thesis] [--edge-pixel mixed|boundary] [--reference] "
    "[--points] [--png FILE]";

constexpr const char* kHelp = R"(turf lines: the walls and painted lines of one frame (thesis sec. 2.3) and
their observation (lambda, zeta) in the robot frame (sec. 4.3.1).

usage: turf lines FRAME.pam [options]

The camera state is the frame's side file FRAME.json (the robot's reading:
tilt_deg, pan_deg, roll_deg, legs_mm, and the camera model) unless given:
  --tilt DEG --pan DEG --roll DEG   head angles (all three)
  --legs H1,H2,H3 | --posture NAME  leg heights in mm, or a Table 3.1 posture
  --camera pinhole|thesis           camera model (default: the side file's, else pinhole)
Rules (docs/lines.md; the defaults are the project's):
  --polarity gradient|thesis        polarity by the 2-D gradient, or the thesis's left/right rule
  --edge-pixel mixed|boundary       eq. 2.3.2 on the mixed pixel, or on the boundary pixel (thesis)
Output:
  --reference                       run the double-precision reference instead of the core
  --points                          add the sub-pixel edge points
  --png FILE                        the frame 4x with the points and segments (lines red,
                                    walls blue, unknown yellow; points: left cyan, right magenta)

Prints {"status":"ok","edge_points":N,"edge_points_dropped":N,"segments":[{"polarity",
"theta_deg","rho_px","votes","reliability","kind","end_px":[x0,y0,x1,y1],
"end_mm":[x0,y0,x1,y1]|null,"clipped":[b,b],"lambda_mm","zeta_deg","field_toward_robot",
"usable","why_unusable"}]} (pixels in Sigma_image, mm in Sigma_robot: x right, y forward),
or {"status":"<name>","error":"..."} with exit status 1 (2 for bad usage).
)";

using sim::Json;

Json numbers(std::initializer_list<double> v) {
  Json a = Json::array();
  for (double x : v) a.push(Json::number(x));
  return a;
}

const char* kind_name(LineKind k) {
  return k == LineKind::wall ? "wall" : k == LineKind::line ? "line" : "unknown";
}

// One segment's JSON, from either implementation's values.
struct SegmentOut {
  Polarity polarity;
  int m, rho, votes, reliability;
  LineKind kind;
  double end_px[4];
  Status status;
  bool clipped[2];
  double end_mm[4], lambda_mm, zeta_deg;
  bool field_toward_robot;
};

Json segment_json(const SegmentOut& s) {
  const bool usable = s.status == Status::ok;
  const bool grounded = usable || s.status == Status::degenerate_segment;
  Json j = Json::object();
  j.set("polarity", Json::string(s.polarity == Polarity::left ? "left" : "right"))
      .set("theta_deg", Json::number(2.0 * s.m))
      .set("rho_px", Json::number(s.rho))
      .set("votes", Json::number(s.votes))
      .set("reliability", Json::number(s.reliability))
      .set("kind", Json::string(kind_name(s.kind)))
      .set("end_px", numbers({s.end_px[0], s.end_px[1], s.end_px[2], s.end_px[3]}))
      .set("end_mm", grounded ? numbers({s.end_mm[0], s.end_mm[1], s.end_mm[2], s.end_mm[3]}) : Json())
      .set("clipped", Json::array().push(Json::boolean(s.clipped[0])).push(Json::boolean(s.clipped[1])))
      .set("lambda_mm", usable ? Json::number(s.lambda_mm) : Json())
      .set("zeta_deg", usable ? Json::number(s.zeta_deg) : Json())
      .set("field_toward_robot", usable ? Json::boolean(s.field_toward_robot) : Json())
      .set("usable", Json::boolean(usable))
      .set("why_unusable", usable ? Json() : Json::string(status_name(s.status)));
  return j;
}

struct PointOut {
  double x, y;
  Polarity polarity;
};

void draw(Canvas* canvas, const std::vector<PointOut>& points, const std::vector<SegmentOut>& segments, int scale) {
  const auto at = [scale](double v) { return (v + 0.5) * scale; };
  for (const PointOut& p : points) {
    const Rgb c = p.polarity == Polarity::left ? Rgb{0, 220, 220} : Rgb{230, 0, 230};
    const int x = static_cast<int>(at(p.x)), y = static_cast<int>(at(p.y));
    canvas->fill_rect(x - 1, y - 1, x, y, c);
  }
  for (const SegmentOut& s : segments) {
    const Rgb c = s.kind == LineKind::line ? Rgb{230, 30, 30} : s.kind == LineKind::wall ? Rgb{40, 90, 255}
                                                                                         : Rgb{250, 220, 0};
    canvas->line(at(s.end_px[0]), at(s.end_px[1]), at(s.end_px[2]), at(s.end_px[3]), 2.0, c);
  }
}

}  // namespace

int lines_command(int argc, char** argv) {
  CameraOptions camera;
  LineParams params = kDefaultLineParams;
  bool reference = false, with_points = false;
  std::string frame_path, png;
  for (int i = 1; i < argc; ++i) {
    std::string why;
    const OptionResult r = parse_camera_option(argc, argv, &i, &camera, &why);
    if (r == OptionResult::bad) return fail(Status::invalid_argument, why, true);
    if (r == OptionResult::taken) continue;
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    bool first = false;
    if (a == "--help") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--reference") {
      reference = true;
    } else if (a == "--points") {
      with_points = true;
    } else if (a == "--png" && has_value) {
      png = argv[++i];
    } else if (a == "--polarity" && has_value && parse_choice(argv[i + 1], "gradient", "thesis", &first)) {
      params.polarity = first ? PolarityRule::gradient : PolarityRule::thesis;
      ++i;
    } else if (a == "--edge-pixel" && has_value && parse_choice(argv[i + 1], "mixed", "boundary", &first)) {
      params.edge_pixel = first ? EdgePixelRule::mixed : EdgePixelRule::boundary;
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
  const Frame& frame = input->frame;
  std::string why;

  std::vector<PointOut> points;
  std::vector<SegmentOut> segments;
  int edge_points = 0, dropped = 0;
  if (reference) {
    const ref::LinesD r = ref::extract_lines(frame, input->ref_transform, kErs1100Camera, input->camera.kind, params,
                                             ref::Flavour::reference);
    edge_points = static_cast<int>(r.points.size());
    for (const ref::EdgePointD& p : r.points) points.push_back(PointOut{p.x, p.y, p.polarity});
    for (std::size_t k = 0; k < r.segments.size(); ++k) {
      const ref::SegmentD& g = r.segments[k];
      const ref::ObservationD& o = r.observations[k];
      SegmentOut s_out{g.polarity, g.m, g.rho, g.votes, g.reliability, g.kind, {g.x0, g.y0, g.x1, g.y1},
                       o.status, {o.clipped[0], o.clipped[1]}, {o.end_mm[0], o.end_mm[1], o.end_mm[2], o.end_mm[3]},
                       o.lambda_mm, o.zeta_deg, o.field_toward_robot};
      segments.push_back(s_out);
    }
  } else {
    const auto workspace = std::make_unique<LineWorkspace>();
    LineResult result{};
    const Status s = extract_lines(frame, input->transform, input->model, params, workspace.get(), &result);
    if (s != Status::ok) return fail(s, "the wall/line step failed");
    edge_points = result.edge_points;
    dropped = result.edge_points_dropped;
    for (int k = 0; k < workspace->points.count; ++k) {
      const EdgePoint& e = workspace->points.points[k];
      points.push_back(PointOut{e.x / 256.0, e.y / 256.0, e.polarity});
    }
    for (int k = 0; k < result.count; ++k) {
      const LineSegment& g = result.segments[k];
      const LineObservation& o = result.observations[k];
      SegmentOut s_out{g.polarity, g.m, g.rho, g.votes, g.reliability, g.kind,
                       {g.x0 / 256.0, g.y0 / 256.0, g.x1 / 256.0, g.y1 / 256.0}, o.status,
                       {o.clipped[0], o.clipped[1]},
                       {o.end[0].x / 16.0, o.end[0].y / 16.0, o.end[1].x / 16.0, o.end[1].y / 16.0},
                       o.lambda / 16.0, angle_to_deg_q16(o.zeta) / 65536.0, o.field_toward_robot};
      segments.push_back(s_out);
    }
  }
  if (!png.empty()) {
    constexpr int kScale = 4;
    Canvas canvas = luminance_canvas(frame, kScale);
    draw(&canvas, points, segments, kScale);
    if (!canvas.write(png, &why)) return fail("cannot_write", why);
  }
  Json out = Json::object();
  out.set("status", Json::string("ok"))
      .set("edge_points", Json::number(edge_points))
      .set("edge_points_dropped", Json::number(dropped));
  Json list = Json::array();
  for (const SegmentOut& s : segments) list.push(segment_json(s));
  out.set("segments", std::move(list));
  if (with_points) {
    Json pts = Json::array();
    for (const PointOut& p : points) {
      pts.push(Json::object()
                   .set("x", Json::number(p.x))
                   .set("y", Json::number(p.y))
                   .set("polarity", Json::string(p.polarity == Polarity::left ? "left" : "right")));
    }
    out.set("points", std::move(pts));
  }
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

}  // namespace cli
}  // namespace turf
