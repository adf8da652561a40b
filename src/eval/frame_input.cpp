#include "eval/frame_input.hpp"

#include <cstdio>

#include "host/frame_files.hpp"
#include "turf/names.hpp"

namespace turf {
namespace eval {

using host::Json;

bool camera_from_options(const CameraOptions& o, CameraState* state, Failure* f) {
  if (!o.have_tilt || !o.have_pan || !o.have_roll) {
    return fail(f, Status::invalid_argument, "--tilt, --pan and --roll are all required", true);
  }
  if (o.have_legs == !o.posture.empty()) {
    return fail(f, Status::invalid_argument, "give exactly one of --legs H1,H2,H3 and --posture NAME", true);
  }
  CameraState s{o.tilt_deg, o.pan_deg, o.roll_deg, o.legs_mm};
  if (!o.posture.empty()) {
    LegHeights legs{};
    const Status found = find_posture(kThesisPostures, kThesisPostureCount, o.posture.c_str(), &legs);
    if (found != Status::ok) {
      std::string names;
      for (const Posture& p : kThesisPostures) names += std::string(names.empty() ? "" : ", ") + p.name;
      return fail(f, found, "no posture '" + o.posture + "' (Table 3.1: " + names + ")", true);
    }
    s.legs_mm = {legs.h1 / 16.0, legs.h2 / 16.0, legs.h3 / 16.0};
  }
  *state = s;
  return true;
}

bool truth_camera(const Json& side, const std::string& pam_path, CameraState* state, Failure* f) {
  const Json* truth = host::member(side, "truth");
  const Json* cam = truth != nullptr ? host::member(*truth, "camera") : nullptr;
  const Json* legs = cam != nullptr ? host::member(*cam, "legs_mm") : nullptr;
  CameraState s;
  bool ok = cam != nullptr && host::number_member(*cam, "tilt_deg", &s.tilt_deg) &&
            host::number_member(*cam, "pan_deg", &s.pan_deg) && host::number_member(*cam, "roll_deg", &s.roll_deg) &&
            legs != nullptr && legs->is_array() && legs->size() == 3;
  for (std::size_t k = 0; ok && k < 3; ++k) {
    ok = (*legs)[k].is_number();
    if (ok) s.legs_mm[k] = (*legs)[k].get<double>();
  }
  if (!ok) return fail(f, "bad_side_file", pam_path + ": side file without truth.camera");
  *state = s;
  return true;
}

bool frame_camera(const std::string& pam_path, const CameraOptions& options, CameraSource source, CameraState* state,
                  CameraKind* kind, Failure* f) {
  *kind = options.kind;
  if (options.any_state()) return camera_from_options(options, state, f);
  const std::string side_path = host::sidecar_path(pam_path);
  Json side;
  std::string why;
  if (!host::read_sidecar(side_path, state, &side, &why)) {
    return fail(f, "bad_side_file",
                "no camera state: give --tilt, --pan, --roll and --legs or --posture, or a side file (" + why + ")");
  }
  if (source == CameraSource::actual && !truth_camera(side, pam_path, state, f)) return false;
  const Json* model = host::member(side, "camera");
  if (options.have_kind || model == nullptr) return true;
  if (!model->is_string() || enum_from_name(model->get<std::string>().c_str(), kind) != Status::ok) {
    return fail(f, "bad_side_file", side_path + ": \"camera\" must be \"pinhole\" or \"thesis\"");
  }
  return true;
}

bool load_frame(const std::string& pam_path, const CameraOptions& options, CameraSource source, FrameWithCamera* out,
                Failure* f) {
  std::string why;
  Status parsed = Status::ok;
  if (!host::read_frame(pam_path, &out->frame, &why, &parsed)) {
    return fail(f, parsed == Status::ok ? std::string("cannot_read") : status_name(parsed), why);
  }
  if (!frame_camera(pam_path, options, source, &out->state, &out->kind, f)) return false;
  const char* unfit = nullptr;
  if (!host::to_core_camera(out->state, &out->head, &out->legs, &unfit)) return fail(f, Status::invalid_argument, unfit);
  Status s = make_camera_model(kErs1100Camera, out->kind, &out->model);
  if (s == Status::ok) s = camera_transform(kErs1100, out->head, out->legs, &out->transform);
  if (s == Status::ok) s = ref::camera_transform(kErs1100, out->head, out->legs, &out->ref_transform);
  return s == Status::ok || fail(f, s, camera_status_message(s));
}

std::string camera_status_message(Status s) {
  switch (s) {
    case Status::joint_out_of_range: {
      char buf[160];
      std::snprintf(buf, sizeof buf, "head angles outside the joint ranges (tilt %d..%d, pan %d..%d, roll %d..%d deg)",
                    kErs1100.tilt_min_deg, kErs1100.tilt_max_deg, kErs1100.pan_min_deg, kErs1100.pan_max_deg,
                    kErs1100.roll_min_deg, kErs1100.roll_max_deg);
      return buf;
    }
    case Status::impossible_posture: return "leg heights no body can have (1 - alpha^2 - beta^2 <= 0)";
    case Status::invalid_argument: return "leg heights must be in (0, 400] mm";
    case Status::outside_image: return "image point outside the 88x60 image (x in [-0.5, 87.5], y in [-0.5, 59.5])";
    case Status::camera_below_ground: return "the camera is at or below the field";
    case Status::ray_parallel: return "the ray through this pixel is parallel to the field";
    case Status::behind_camera: return "the ray through this pixel meets the field behind the camera (above the horizon)";
    case Status::overflow: return "the ray meets the field farther than 8.4 km";
    case Status::looking_backwards: return "the camera looks backwards (t21 < 0): the image tilt is undefined";
    case Status::camera_vertical: return "the optical axis is vertical: the image tilt is undefined";
    default: return status_name(s);
  }
}

}  // namespace eval
}  // namespace turf
