// Frame files on disk (host only): NAME.pam (docs/formats.md) through the
// core's heap-free parser, and the side file NAME.json beside it.
#ifndef TURF_HOST_FRAME_FILES_HPP
#define TURF_HOST_FRAME_FILES_HPP

#include <string>

#include "host/camera_state.hpp"
#include "host/json.hpp"
#include "turf/frame.hpp"

namespace turf {
namespace host {

// NAME.pam -> NAME.json
std::string sidecar_path(const std::string& pam_path);

// Each returns false with a message naming the file and what is wrong.
// read_frame also gives the parser's status when the file was read but is
// not a frame (*status stays ok when the file could not be read at all).
bool read_frame(const std::string& pam_path, Frame* frame, std::string* error, Status* status = nullptr);
bool write_frame(const std::string& pam_path, const Frame& frame, std::string* error);

// The side file: the camera state (tilt_deg, pan_deg, roll_deg, legs_mm) is
// required; everything else (camera model, truth, ...) is kept as given.
bool read_sidecar(const std::string& json_path, CameraState* state, Json* all, std::string* error);
// The same from the file's text (`json_path` only names it in messages);
// *state and *all are written only on success.
bool parse_sidecar(const std::string& text, const std::string& json_path, CameraState* state, Json* all,
                   std::string* error);
bool write_sidecar(const std::string& json_path, const Json& sidecar, std::string* error);

}  // namespace host
}  // namespace turf

#endif  // TURF_HOST_FRAME_FILES_HPP
