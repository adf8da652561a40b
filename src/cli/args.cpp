#include "cli/args.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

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

int fail(Status status, const std::string& message, bool usage) {
  std::printf("{\"status\":%s,\"error\":%s}\n", json_string(status_name(status)).c_str(),
              json_string(message).c_str());
  return usage ? 2 : 1;
}

}  // namespace cli
}  // namespace turf
