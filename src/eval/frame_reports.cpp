#include "eval/frame_reports.hpp"

#include <algorithm>
#include <memory>

#include "reference/landmarks.hpp"
#include "reference/lines.hpp"
#include "reference/robots.hpp"
#include "turf/names.hpp"

namespace turf {
namespace eval {

namespace {

void reference_lines(const FrameWithCamera& in, const LineParams& params, LinesReport* out) {
  const ref::LinesD r =
      ref::extract_lines(in.frame, in.ref_transform, kErs1100Camera, in.kind, params, ref::Flavour::reference);
  // As the core counts them: kMaxEdgePoints kept, the rest dropped.
  const int found = static_cast<int>(r.points.size());
  out->edge_points = std::min(found, kMaxEdgePoints);
  out->edge_points_dropped = found - out->edge_points;
  for (const ref::EdgePointD& p : r.points) out->points.push_back(EdgePointReport{p.x, p.y, p.polarity});
  for (std::size_t k = 0; k < r.segments.size(); ++k) {
    const ref::SegmentD& g = r.segments[k];
    const ref::ObservationD& o = r.observations[k];
    out->segments.push_back(SegmentReport{g.polarity, g.m, g.rho, g.votes, g.reliability, g.kind,
                                          {g.x0, g.y0, g.x1, g.y1}, o.status, {o.clipped[0], o.clipped[1]},
                                          {o.end_mm[0], o.end_mm[1], o.end_mm[2], o.end_mm[3]}, o.lambda_mm,
                                          o.zeta_deg, o.field_toward_robot, {g.field_pixels[0], g.field_pixels[1]},
                                          {g.band[0], g.band[1], g.band[2]}});
  }
  out->kind_rule = params.kind_rule;
  out->hough = params.hough;
  out->paired = r.painted.paired;
  out->painted_lambda_mm = r.painted.lambda_mm;
  out->painted_zeta_deg = r.painted.zeta_deg;
}

bool core_lines(const FrameWithCamera& in, const LineParams& params, LinesReport* out, Failure* f) {
  const auto workspace = std::make_unique<LineWorkspace>();
  LineResult r{};
  const Status s = extract_lines(in.frame, in.transform, in.model, params, workspace.get(), &r);
  if (s != Status::ok) return fail(f, s, "the wall/line step failed");
  out->edge_points = r.edge_points;
  out->edge_points_dropped = r.edge_points_dropped;
  for (int k = 0; k < workspace->points.count; ++k) {
    const EdgePoint& e = workspace->points.points[k];
    out->points.push_back(EdgePointReport{e.x / 256.0, e.y / 256.0, e.polarity});
  }
  for (int k = 0; k < r.count; ++k) {
    const LineSegment& g = r.segments[k];
    const LineObservation& o = r.observations[k];
    out->segments.push_back(SegmentReport{
        g.polarity, g.m, g.rho, g.votes, g.reliability, g.kind,
        {g.x0 / 256.0, g.y0 / 256.0, g.x1 / 256.0, g.y1 / 256.0}, o.status, {o.clipped[0], o.clipped[1]},
        {o.end[0].x / 16.0, o.end[0].y / 16.0, o.end[1].x / 16.0, o.end[1].y / 16.0}, o.lambda / 16.0,
        angle_to_deg_q16(o.zeta) / 65536.0, o.field_toward_robot, {g.field_pixels[0], g.field_pixels[1]},
        {g.band[0], g.band[1], g.band[2]}});
  }
  out->kind_rule = params.kind_rule;
  out->hough = params.hough;
  out->paired = r.painted.paired;
  out->painted_lambda_mm = r.painted.lambda / 16.0;
  out->painted_zeta_deg = angle_to_deg_q16(r.painted.zeta) / 65536.0;
  return true;
}

Json segment_json(const SegmentReport& s) {
  const bool usable = s.status == Status::ok;
  const bool grounded = usable || s.status == Status::degenerate_segment;
  return Json{{"polarity", enum_name(s.polarity)},
              {"theta_deg", 2 * s.m},
              {"rho_px", s.rho},
              {"votes", s.votes},
              {"reliability", s.reliability},
              {"kind", enum_name(s.kind)},
              {"field_pixels", s.field_pixels},
              {"band", s.band},
              {"end_px", s.end_px},
              {"end_mm", grounded ? Json(s.end_mm) : Json()},
              {"clipped", s.clipped},
              {"lambda_mm", usable ? Json(s.lambda_mm) : Json()},
              {"zeta_deg", usable ? Json(s.zeta_deg) : Json()},
              {"field_toward_robot", usable ? Json(s.field_toward_robot) : Json()},
              {"usable", usable},
              {"why_unusable", usable ? Json() : Json(status_name(s.status))}};
}

void reference_robots(const FrameWithCamera& in, FootRule rule, RobotsReport* out) {
  const ref::Planes planes = ref::median_filter(in.frame);
  double phi_deg = 0;
  out->tilt = ref::image_tilt(in.ref_transform, &phi_deg);
  out->runs_dropped = ref::sticker_runs_dropped(planes);
  for (const ref::BlobD& b : ref::find_stickers(planes)) {
    RobotReport r{b.team, b.pixels, b.centre_x, b.centre_y, false, {}, {}, {}, 0, 0, false, out->tilt, 0, 0, 0};
    if (out->tilt == Status::ok) {
      const ref::SearchD s = ref::search_foot(in.frame, planes, b.centre_x, b.centre_y, phi_deg);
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
      const ref::FootObservationD o = ref::observe_foot(s, rule, in.ref_transform, kErs1100Camera, in.kind);
      r.status = o.status;
      r.x_mm = o.x_mm;
      r.y_mm = o.y_mm;
      r.distance_mm = o.distance_mm;
    }
    out->robots.push_back(r);
  }
}

bool core_robots(const FrameWithCamera& in, FootRule rule, RobotsReport* out, Failure* f) {
  const auto workspace = std::make_unique<RobotWorkspace>();
  const auto result = std::make_unique<RobotResult>();
  const Status s = extract_robots(in.frame, in.transform, in.model, rule, workspace.get(), result.get());
  if (s != Status::ok) return fail(f, s, "the robot step failed");
  out->tilt = result->tilt;
  out->runs_dropped = result->runs_dropped;
  for (int k = 0; k < result->count; ++k) {
    const StickerBlob& b = result->blobs[k];
    const FootSearch& fs = result->searches[k];
    const RobotObservation& o = result->observations[k];
    const bool searched = out->tilt == Status::ok;
    RobotReport r{b.team, b.pixels, b.centre_x / 256.0, b.centre_y / 256.0, searched, {}, {}, {}, fs.foot_x,
                  fs.foot_y, o.found, o.status, o.position.x / 16.0, o.position.y / 16.0, o.distance / 16.0};
    for (int i = 0; searched && i < kFootSearches; ++i) {
      r.start[i][0] = fs.start_x[i] / 16384.0;
      r.start[i][1] = fs.start_y[i] / 16384.0;
      r.result[i] = fs.result[i];
      r.pixel[i][0] = fs.pixel_x[i];
      r.pixel[i][1] = fs.pixel_y[i];
    }
    out->robots.push_back(r);
  }
  return true;
}

Json robot_json(const RobotReport& r) {
  const bool usable = r.status == Status::ok;
  return Json{{"team", enum_name(r.team)},
              {"pixels", r.pixels},
              {"centre_px", {r.centre_x, r.centre_y}},
              {"foot_px", r.searched ? Json{r.foot_x, r.foot_y} : Json()},
              {"found", r.found},
              {"x_mm", usable ? Json(r.x_mm) : Json()},
              {"y_mm", usable ? Json(r.y_mm) : Json()},
              {"distance_mm", usable ? Json(r.distance_mm) : Json()},
              {"usable", usable},
              {"why_unusable", usable ? Json() : Json(status_name(r.status))}};
}

void reference_landmarks(const FrameWithCamera& in, LandmarksReport* out) {
  const ref::LandmarksD r = ref::extract_landmarks(in.frame, in.ref_transform, kErs1100Camera, in.kind,
                                                   ref::LandmarkDistanceRule::height);
  out->tilt = r.sightings.tilt;
  for (const ref::ColourBlobD& b : r.blobs.blobs) {
    out->blobs.push_back(BlobReport{b.colour, b.pixels, b.x_min, b.y_min, b.x_max, b.y_max});
  }
  for (const ref::SightingD& g : r.sightings.sightings) {
    const bool usable = g.status == Status::ok;
    out->landmarks.push_back(LandmarkReport{g.landmark, g.top_blob, g.bottom_blob, g.pixels, {g.top_x, g.top_y},
                                            {g.bottom_x, g.bottom_y}, {g.centre_x, g.centre_y}, g.clipped, g.status,
                                            usable ? g.distance_mm : 0, usable ? g.bearing_deg : 0});
  }
}

bool core_landmarks(const FrameWithCamera& in, LandmarksReport* out, Failure* f) {
  const auto workspace = std::make_unique<ColourWorkspace>();
  const auto result = std::make_unique<LandmarkResult>();
  const Status s = extract_landmarks(in.frame, in.transform, in.model, workspace.get(), result.get());
  if (s != Status::ok) return fail(f, s, "the landmark step failed");
  out->tilt = result->sightings.tilt;
  for (int k = 0; k < result->blobs.count; ++k) {
    const ColourBlob& b = result->blobs.blobs[k];
    out->blobs.push_back(BlobReport{b.colour, b.pixels, b.x_min, b.y_min, b.x_max, b.y_max});
  }
  for (int k = 0; k < result->sightings.count; ++k) {
    const LandmarkSighting& g = result->sightings.sightings[k];
    out->landmarks.push_back(LandmarkReport{
        g.landmark, g.top_blob, g.bottom_blob, g.pixels, {g.top_x / 256.0, g.top_y / 256.0},
        {g.bottom_x / 256.0, g.bottom_y / 256.0}, {g.centre_x / 256.0, g.centre_y / 256.0}, g.clipped, g.status,
        g.reading.distance / 16.0, angle_to_deg_q16(g.reading.bearing) / 65536.0});
  }
  return true;
}

// A band's colour name, from the landmark's name "TOP/BOTTOM" (kLandmarks names them once).
std::string band_name(int landmark, bool top) {
  if (landmark < 0 || landmark >= kLandmarkCount) return "unknown_value";
  const std::string name = kLandmarks[landmark].name;
  const std::size_t slash = name.find('/');
  return top ? name.substr(0, slash) : name.substr(slash + 1);
}

Json landmark_json(const LandmarkReport& l) {
  const bool usable = l.status == Status::ok;
  const bool named = l.landmark >= 0 && l.landmark < kLandmarkCount;
  return Json{{"landmark", l.landmark},
              {"name", named ? kLandmarks[l.landmark].name : "unknown_value"},
              {"top", band_name(l.landmark, true)},
              {"bottom", band_name(l.landmark, false)},
              {"px", l.centre},
              {"pixels", l.pixels},
              {"distance_mm", usable ? Json(l.distance_mm) : Json()},
              {"bearing_deg", usable ? Json(l.bearing_deg) : Json()},
              {"clipped", l.clipped},
              {"usable", usable},
              {"why_unusable", usable ? Json() : Json(status_name(l.status))}};
}

}  // namespace

bool report_lines(const FrameWithCamera& input, const LineParams& params, Implementation impl, LinesReport* out,
                  Failure* f) {
  if (impl == Implementation::core) return core_lines(input, params, out, f);
  reference_lines(input, params, out);
  return true;
}

Json lines_json(const LinesReport& r, bool with_points) {
  Json segments = Json::array();
  for (const SegmentReport& s : r.segments) segments.push_back(segment_json(s));
  Json out = {{"status", "ok"},
              {"kind_rule", enum_name(r.kind_rule)},
              {"hough", enum_name(r.hough)},
              {"edge_points", r.edge_points},
              {"edge_points_dropped", r.edge_points_dropped},
              {"segments", std::move(segments)},
              {"painted", r.paired ? Json{{"lambda_mm", r.painted_lambda_mm}, {"zeta_deg", r.painted_zeta_deg}}
                                   : Json()}};
  if (with_points) {
    Json points = Json::array();
    for (const EdgePointReport& p : r.points) {
      points.push_back(Json{{"x", p.x}, {"y", p.y}, {"polarity", enum_name(p.polarity)}});
    }
    out["points"] = std::move(points);
  }
  return out;
}

bool report_robots(const FrameWithCamera& input, FootRule rule, Implementation impl, RobotsReport* out, Failure* f) {
  if (impl == Implementation::core) return core_robots(input, rule, out, f);
  reference_robots(input, rule, out);
  return true;
}

Json robots_json(const RobotsReport& r) {
  Json robots = Json::array();
  for (const RobotReport& robot : r.robots) robots.push_back(robot_json(robot));
  return Json{{"status", "ok"}, {"tilt", status_name(r.tilt)}, {"runs_dropped", r.runs_dropped}, {"robots", std::move(robots)}};
}

bool report_landmarks(const FrameWithCamera& input, Implementation impl, LandmarksReport* out, Failure* f) {
  if (impl == Implementation::core) return core_landmarks(input, out, f);
  reference_landmarks(input, out);
  return true;
}

Json landmarks_json(const LandmarksReport& r) {
  Json landmarks = Json::array();
  for (const LandmarkReport& l : r.landmarks) landmarks.push_back(landmark_json(l));
  return Json{{"status", "ok"}, {"tilt", status_name(r.tilt)}, {"landmarks", std::move(landmarks)}};
}

}  // namespace eval
}  // namespace turf
