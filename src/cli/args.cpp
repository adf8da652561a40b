#include "cli/args.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "sim/frame_files.hpp"

namespace turf {
namespace cli {

namespace {

bool round_to_int32(double v, std::int32_t* out) {
  if (!std::isfinite(v)) return false;
  const double r = std::floor(v + 0.5);  // the library's rounding rule
  if (r < -2147483648.0 || r > 2147483647.0) return false;
  *out = static_cast<std::int32_t>(r);
  return true;
}

}  // namespace

bool parse_number(const char* text, double* out) {
  if (text == nullptr || *text == '\0') return false;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool parse_choice(const std::string& value, const char* a, const char* b, bool* is_a) {
  if (value != a && value != b) return false;
  *is_a = value == a;
  return true;
}

bool parse_triple(const char* text, double out[3]) {
  if (text == nullptr) return false;
  std::string s(text);
  for (int i = 0; i < 3; ++i) {
    const auto comma = s.find(',');
    const std::string part = i < 2 ? s.substr(0, comma) : s;
    if ((i < 2 && comma == std::string::npos) || !parse_number(part.c_str(), &out[i])) return false;
    if (i < 2) s = s.substr(comma + 1);
  }
  return true;
}

bool degrees_to_angle(double deg, Angle* out) {
  std::int32_t q16 = 0;
  if (std::fabs(deg) >= 32768.0 || !round_to_int32(deg * 65536.0, &q16)) return false;
  *out = angle_from_deg_q16(q16);
  return true;
}

bool pixels_to_subpx(double px, subpx_q8* out) { return round_to_int32(px * kSubpxOne, out); }

bool millimetres_to_q4(double mm, mm_q4* out) { return round_to_int32(mm * kMmOne, out); }

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

OptionResult parse_camera_option(int argc, char** argv, int* i, CameraOptions* o, std::string* error) {
  const std::string a = argv[*i];
  const bool has_value = *i + 1 < argc;
  const auto angle = [&](double* slot, bool* have) {
    *have = has_value && parse_number(argv[++*i], slot);
    if (!*have) *error = a + " needs a number of degrees";
    return *have ? OptionResult::taken : OptionResult::bad;
  };
  if (a == "--tilt") return angle(&o->tilt, &o->have_tilt);
  if (a == "--pan") return angle(&o->pan, &o->have_pan);
  if (a == "--roll") return angle(&o->roll, &o->have_roll);
  if (a == "--legs") {
    o->have_legs = has_value && parse_triple(argv[++*i], o->legs_mm);
    if (!o->have_legs) *error = "--legs needs H1,H2,H3 in mm";
    return o->have_legs ? OptionResult::taken : OptionResult::bad;
  }
  if (a == "--posture") {
    if (!has_value) {
      *error = "--posture needs a name";
      return OptionResult::bad;
    }
    o->posture = argv[++*i];
    return OptionResult::taken;
  }
  if (a == "--camera") {
    const std::string c = has_value ? argv[++*i] : "";
    if (c == "pinhole" || c == "thesis") {
      o->kind = c == "pinhole" ? CameraKind::pinhole : CameraKind::thesis;
      o->have_kind = true;
      return OptionResult::taken;
    }
    *error = "--camera is pinhole or thesis";
    return OptionResult::bad;
  }
  return OptionResult::not_mine;
}

bool finish_camera_options(CameraOptions* o, Status* status, std::string* error) {
  *status = Status::invalid_argument;
  if (!o->have_tilt || !o->have_pan || !o->have_roll) {
    *error = "--tilt, --pan and --roll are all required";
    return false;
  }
  if (o->have_legs == (o->posture != nullptr)) {
    *error = "give exactly one of --legs H1,H2,H3 and --posture NAME";
    return false;
  }
  if (o->posture != nullptr) {
    LegHeights legs{};
    const Status s = find_posture(kThesisPostures, kThesisPostureCount, o->posture, &legs);
    if (s != Status::ok) {
      std::string names;
      for (const Posture& p : kThesisPostures) names += std::string(names.empty() ? "" : ", ") + p.name;
      *status = s;
      *error = std::string("no posture '") + o->posture + "' (Table 3.1: " + names + ")";
      return false;
    }
    o->legs_mm[0] = legs.h1 / 16.0;
    o->legs_mm[1] = legs.h2 / 16.0;
    o->legs_mm[2] = legs.h3 / 16.0;
  }
  return true;
}

int fail(const std::string& status_name, const std::string& message, bool usage) {
  std::printf("{\"status\":%s,\"error\":%s}\n", json_string(status_name).c_str(), json_string(message).c_str());
  return usage ? 2 : 1;
}

int fail(Status status, const std::string& message, bool usage) { return fail(status_name(status), message, usage); }

bool camera_for_frame(const std::string& pam_path, CameraOptions* o, std::string* status, std::string* error) {
  if (o->have_tilt || o->have_pan || o->have_roll || o->have_legs || o->posture != nullptr) {
    Status s = Status::ok;
    if (finish_camera_options(o, &s, error)) return true;
    *status = status_name(s);
    return false;
  }
  const std::string side = sim::sidecar_path(pam_path);
  sim::CameraState state;
  sim::Json all;
  if (!sim::read_sidecar(side, &state, &all, error)) {
    *status = "bad_side_file";
    *error = "no camera state: give --tilt, --pan, --roll and --legs or --posture, or a side file (" + *error + ")";
    return false;
  }
  o->tilt = state.tilt_deg;
  o->pan = state.pan_deg;
  o->roll = state.roll_deg;
  for (int i = 0; i < 3; ++i) o->legs_mm[i] = state.legs_mm[static_cast<std::size_t>(i)];
  o->have_tilt = o->have_pan = o->have_roll = o->have_legs = true;
  const sim::Json* model = all.find("camera");
  if (!o->have_kind && model != nullptr) {
    if (model->type() != sim::Json::Type::string ||
        (model->as_string() != "pinhole" && model->as_string() != "thesis")) {
      *status = "bad_side_file";
      *error = side + ": \"camera\" must be \"pinhole\" or \"thesis\"";
      return false;
    }
    o->kind = model->as_string() == "pinhole" ? CameraKind::pinhole : CameraKind::thesis;
  }
  return true;
}

bool to_core_camera(const CameraOptions& o, HeadAngles* head, LegHeights* legs, std::string* error) {
  if (!degrees_to_angle(o.tilt, &head->tilt) || !degrees_to_angle(o.pan, &head->pan) ||
      !degrees_to_angle(o.roll, &head->roll)) {
    *error = "head angles must be below 32768 deg in magnitude";
    return false;
  }
  if (!millimetres_to_q4(o.legs_mm[0], &legs->h1) || !millimetres_to_q4(o.legs_mm[1], &legs->h2) ||
      !millimetres_to_q4(o.legs_mm[2], &legs->h3)) {
    *error = "leg heights out of range";
    return false;
  }
  return true;
}

int read_frame_input(const std::string& pam_path, const CameraOptions& options, FrameInput* out) {
  std::string why;
  Status parse_status = Status::ok;
  if (!sim::read_frame(pam_path, &out->frame, &why, &parse_status)) {
    return fail(parse_status == Status::ok ? std::string("cannot_read") : status_name(parse_status), why);
  }
  out->camera = options;
  std::string camera_status;
  if (!camera_for_frame(pam_path, &out->camera, &camera_status, &why)) {
    return fail(camera_status, why, camera_status == "invalid_argument" || camera_status == "unknown_posture");
  }
  if (!to_core_camera(out->camera, &out->head, &out->legs, &why)) return fail(Status::invalid_argument, why);
  Status s = make_camera_model(kErs1100Camera, out->camera.kind, &out->model);
  if (s == Status::ok) s = camera_transform(kErs1100, out->head, out->legs, &out->transform);
  if (s == Status::ok) s = ref::camera_transform(kErs1100, out->head, out->legs, &out->ref_transform);
  return s == Status::ok ? 0 : fail(s, camera_status_message(s));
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

}  // namespace cli
}  // namespace turf
