// Fuzz target: the frame parser (parse_frame_pam, frame.hpp) on arbitrary bytes.
// Properties: the status is one parse_frame_pam documents; on failure the
// frame is untouched and the error names what and where (offset within the
// input); on success the canonical file written back (write_frame_pam)
// parses to the same planes and holds the input's pixel bytes.
#include <cstdint>
#include <cstring>

#include "fuzz_input.hpp"
#include "turf/frame.hpp"

namespace {
turf::Frame g_frame, g_again;
std::uint8_t g_file[turf::kFramePamSize];
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace turf;
  if (size > 4 * kFramePamSize) return 0;  // larger inputs test nothing the parser does not see sooner
  std::memset(&g_frame, 0xA5, sizeof g_frame);
  FrameParseError error{nullptr, 0xFFFFFFFFu, 0};
  const Status s = parse_frame_pam(data, static_cast<std::uint32_t>(size), &g_frame, &error);
  FUZZ_CHECK(s == Status::ok || s == Status::bad_frame_header || s == Status::wrong_frame_size ||
             s == Status::truncated_frame);
  if (s != Status::ok) {
    bool untouched = true;
    const auto* p = reinterpret_cast<const std::uint8_t*>(&g_frame);
    for (std::size_t i = 0; i < sizeof g_frame; ++i) untouched = untouched && p[i] == 0xA5;
    FUZZ_CHECK(untouched);
    FUZZ_CHECK(error.what != nullptr && error.what[0] != '\0');
    FUZZ_CHECK(error.offset <= size);
    return 0;
  }
  FUZZ_CHECK(size >= kFramePamDataSize);
  FUZZ_CHECK(write_frame_pam(g_frame, g_file, sizeof g_file) == Status::ok);
  FUZZ_CHECK(parse_frame_pam(g_file, sizeof g_file, &g_again, nullptr) == Status::ok);
  FUZZ_CHECK(std::memcmp(&g_frame, &g_again, sizeof g_frame) == 0);
  // The pixels are the input's last kFramePamDataSize bytes, interleaved Y U V C,
  // and the canonical file's too.
  FUZZ_CHECK(std::memcmp(g_file + kFramePamHeaderSize, data + size - kFramePamDataSize, kFramePamDataSize) == 0);
  // The null-pointer paths.
  FUZZ_CHECK(parse_frame_pam(nullptr, static_cast<std::uint32_t>(size), &g_again, nullptr) == Status::invalid_argument);
  FUZZ_CHECK(parse_frame_pam(data, static_cast<std::uint32_t>(size), nullptr, nullptr) == Status::invalid_argument);
  return 0;
}
