// turf: a camera frame (thesis sec. 0, 2.2) and its file format.
//
// A frame is the ERS-1100's 88 x 60 image as four planes: luminance Y,
// chrominance U and V (256 levels each) and the colour-detection hardware's
// C byte (one bit per colour, table below). On disk (docs/formats.md) it is a
// PAM file: the header
//   P7\nWIDTH 88\nHEIGHT 60\nDEPTH 4\nMAXVAL 255\nTUPLTYPE TURF_YUVC\nENDHDR\n
// then 88 * 60 pixels, row-major from the top-left, 4 bytes each: Y, U, V, C.
#ifndef TURF_FRAME_HPP
#define TURF_FRAME_HPP

#include <cstdint>

#include "turf/status.hpp"

namespace turf {

constexpr int kImageWidth = 88;
constexpr int kImageHeight = 60;

// The C byte: bit 0 orange ... bit 7 red (spec sec. 0).
enum CdtBit : std::uint8_t {
  kCdtOrange = 1u << 0,
  kCdtGreen = 1u << 1,
  kCdtDarkGreen = 1u << 2,  // tuned to the field carpet
  kCdtSkyBlue = 1u << 3,
  kCdtYellow = 1u << 4,
  kCdtPink = 1u << 5,
  kCdtDarkBlue = 1u << 6,
  kCdtRed = 1u << 7,
};

// 4-aligned, so that the core may read a row's bytes a word at a time.
struct alignas(4) Frame {
  std::uint8_t y[kImageHeight][kImageWidth];
  std::uint8_t u[kImageHeight][kImageWidth];
  std::uint8_t v[kImageHeight][kImageWidth];
  std::uint8_t c[kImageHeight][kImageWidth];
};

// The exact size of a frame's PAM file with the canonical header.
constexpr std::uint32_t kFramePamHeaderSize = 67;
constexpr std::uint32_t kFramePamDataSize = kImageWidth * kImageHeight * 4;
constexpr std::uint32_t kFramePamSize = kFramePamHeaderSize + kFramePamDataSize;

// What a parse failed on: `what` is a static message, `offset` the byte
// where the problem is, `value` the number found where a number was wrong
// (or the bytes present, for truncated data).
struct FrameParseError {
  const char* what;
  std::uint32_t offset;
  std::int32_t value;
};

// Parses a PAM frame from a caller's buffer into *out (no allocation). The
// header may order its lines freely, may hold `#` comments and must give
// exactly WIDTH 88, HEIGHT 60, DEPTH 4, MAXVAL 255, TUPLTYPE TURF_YUVC.
// Statuses: bad_frame_header, wrong_frame_size (other dimensions, or bytes
// after the pixels), truncated_frame (fewer bytes than the pixels need),
// invalid_argument (null pointers). *out is written only on success; *error,
// if not null, is filled on failure.
Status parse_frame_pam(const std::uint8_t* data, std::uint32_t size, Frame* out, FrameParseError* error) noexcept;

// Writes the canonical PAM file of `frame` into a caller's buffer of at least
// kFramePamSize bytes. Statuses: invalid_argument (null pointers, small buffer).
Status write_frame_pam(const Frame& frame, std::uint8_t* buffer, std::uint32_t capacity) noexcept;

}  // namespace turf

#endif  // TURF_FRAME_HPP
