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

int fail(Status status, const std::string& message, bool usage) {
  std::printf("{\"status\":%s,\"error\":%s}\n", json_string(status_name(status)).c_str(),
              json_string(message).c_str());
  return usage ? 2 : 1;
}

}  // namespace cli
}  // namespace turf
