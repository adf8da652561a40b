#include "host/frame_files.hpp"

#include <cstdint>
#include <sstream>
#include <vector>

#include "host/files.hpp"

namespace turf {
namespace host {

std::string sidecar_path(const std::string& pam_path) {
  const std::string ext = ".pam";
  if (pam_path.size() > ext.size() && pam_path.compare(pam_path.size() - ext.size(), ext.size(), ext) == 0) {
    return pam_path.substr(0, pam_path.size() - ext.size()) + ".json";
  }
  return pam_path + ".json";
}

bool read_frame(const std::string& pam_path, Frame* frame, std::string* error, Status* status) {
  if (status != nullptr) *status = Status::ok;
  std::string data;
  if (!read_file(pam_path, &data, error)) return false;
  if (data.size() > 0xFFFFFFFFu) {
    *error = pam_path + ": wrong_frame_size: file larger than 4 GB";
    if (status != nullptr) *status = Status::wrong_frame_size;
    return false;
  }
  FrameParseError e{"", 0, 0};
  const Status s = parse_frame_pam(reinterpret_cast<const std::uint8_t*>(data.data()),
                                   static_cast<std::uint32_t>(data.size()), frame, &e);
  if (s == Status::ok) return true;
  if (status != nullptr) *status = s;
  std::ostringstream msg;
  msg << pam_path << ": " << status_name(s) << ": " << e.what;
  if (s == Status::truncated_frame) {
    msg << " (" << e.value << " of " << kFramePamDataSize << " bytes after the header)";
  } else if (s == Status::wrong_frame_size && e.value != 0) {
    msg << " (found " << e.value << ")";
  }
  msg << ", at byte " << e.offset;
  *error = msg.str();
  return false;
}

bool write_frame(const std::string& pam_path, const Frame& frame, std::string* error) {
  std::vector<std::uint8_t> buffer(kFramePamSize);
  if (write_frame_pam(frame, buffer.data(), kFramePamSize) != Status::ok) {
    *error = pam_path + ": cannot encode the frame";
    return false;
  }
  return write_file(pam_path, buffer.data(), buffer.size(), error);
}

bool read_sidecar(const std::string& json_path, CameraState* state, Json* all, std::string* error) {
  std::string text;
  if (!read_file(json_path, &text, error)) return false;
  return parse_sidecar(text, json_path, state, all, error);
}

bool parse_sidecar(const std::string& text, const std::string& json_path, CameraState* state, Json* all,
                   std::string* error) {
  Json j;
  std::string why;
  if (!parse_json(text, &j, &why)) {
    *error = json_path + ": bad JSON: " + why;
    return false;
  }
  if (!j.is_object()) {
    *error = json_path + ": the side file must be a JSON object";
    return false;
  }
  CameraState s;
  const char* angles[3] = {"tilt_deg", "pan_deg", "roll_deg"};
  double* slots[3] = {&s.tilt_deg, &s.pan_deg, &s.roll_deg};
  for (int i = 0; i < 3; ++i) {
    if (!number_member(j, angles[i], slots[i])) {
      *error = json_path + ": \"" + angles[i] + "\" must be a number (degrees)";
      return false;
    }
  }
  const Json* legs = member(j, "legs_mm");
  bool legs_ok = legs != nullptr && legs->is_array() && legs->size() == 3;
  for (std::size_t i = 0; legs_ok && i < 3; ++i) {
    legs_ok = (*legs)[i].is_number();
    if (legs_ok) s.legs_mm[i] = (*legs)[i].get<double>();
  }
  if (!legs_ok) {
    *error = json_path + ": \"legs_mm\" must be an array of 3 numbers [h1, h2, h3]";
    return false;
  }
  const Json* truth = member(j, "truth");
  if (truth != nullptr && !truth->is_object()) {
    *error = json_path + ": \"truth\" must be an object";
    return false;
  }
  *state = s;
  if (all != nullptr) *all = std::move(j);
  return true;
}

bool write_sidecar(const std::string& json_path, const Json& sidecar, std::string* error) {
  return write_file(json_path, dump_json(sidecar) + "\n", error);
}

}  // namespace host
}  // namespace turf
