// A frame as a picture for people (host only, through libpng): the
// luminance and the C-image side by side, each pixel scaled up.
#ifndef TURF_CLI_PNG_WRITER_HPP
#define TURF_CLI_PNG_WRITER_HPP

#include <string>

#include "turf/frame.hpp"

namespace turf {
namespace cli {

bool write_frame_png(const std::string& path, const Frame& frame, int scale, std::string* error);

}  // namespace cli
}  // namespace turf

#endif  // TURF_CLI_PNG_WRITER_HPP
