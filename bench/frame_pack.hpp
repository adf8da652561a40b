// The corpus packed for the wall/line and robot measurements (bench/ only):
// every frame of build/corpus with the robot's camera reading from its side
// file, in one binary file that a program under qemu reads without parsing
// JSON.
// bench/pack_frames (host) writes it; the cycle harness and the Google
// Benchmark read it.
//
// Format, all integers little-endian:
//   8 bytes "TURFFP01", uint32 frame count, then per frame, in index.json's order:
//   int32 tilt, pan, roll (degrees in q16, rounded half up as the tests round
//   the side file's doubles), int32 legs h1, h2, h3 (mm_q4, same rounding),
//   int32 camera kind (0 pinhole, 1 thesis), then the four planes Y, U, V, C
//   (88 x 60 bytes each, row-major): sizeof(Frame) bytes.
// The target program (src/target/firmware.cpp) reads the same records from
// its standard input.
//
// "TURFFP02" (the soak's frames, `turf simulate soak --pack`): the same, with
// three more int32 after the camera kind, the odometry of the step walked
// before the frame (dx, dy in mm_q4, dtheta in binary angle units), which the
// target program then uses instead of its fixed step.
#ifndef TURF_BENCH_FRAME_PACK_HPP
#define TURF_BENCH_FRAME_PACK_HPP

#include <cstdint>
#include <cstdio>

#include "turf/camera.hpp"
#include "turf/frame.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace bench {

constexpr char kFramePackMagic[9] = "TURFFP01";
constexpr char kFramePackWithOdometryMagic[9] = "TURFFP02";
constexpr std::uint32_t kFramePackHeader = 12;
constexpr std::uint32_t kFramePackStateWords = 7;
constexpr std::uint32_t kFramePackOdometryWords = 3;  // TURFFP02 only
constexpr std::uint32_t kFramePackRecord = 4 * kFramePackStateWords + sizeof(Frame);

struct PackedFrame {
  std::int32_t tilt_q16, pan_q16, roll_q16;
  LegHeights legs;
  CameraKind kind;
  Frame frame;

  HeadAngles head() const { return head_angles_from_deg_q16(tilt_q16, pan_q16, roll_q16); }
};

inline void put_u32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline std::uint32_t get_u32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
}

// A record's camera reading (its first 4 kFramePackStateWords bytes) into
// *out; the frame's bytes follow it in the record.
inline void decode_state(const std::uint8_t* state, PackedFrame* out) {
  std::int32_t v[kFramePackStateWords];
  for (std::uint32_t i = 0; i < kFramePackStateWords; ++i) v[i] = static_cast<std::int32_t>(get_u32(state + 4 * i));
  out->tilt_q16 = v[0];
  out->pan_q16 = v[1];
  out->roll_q16 = v[2];
  out->legs = LegHeights{v[3], v[4], v[5]};
  out->kind = v[6] == 1 ? CameraKind::thesis : CameraKind::pinhole;
}
// A TURFFP02 record's odometry (the kFramePackOdometryWords after the state).
inline Odometry decode_odometry(const std::uint8_t* words) {
  return Odometry{static_cast<mm_q4>(get_u32(words)), static_cast<mm_q4>(get_u32(words + 4)), Angle{get_u32(words + 8)}};
}
// A record's words, written: the state (and with odometry, TURFFP02's three more).
inline void encode_record_words(const PackedFrame& f, const Odometry* odometry, std::uint8_t* out) {
  const std::int32_t v[kFramePackStateWords] = {f.tilt_q16, f.pan_q16, f.roll_q16, f.legs.h1, f.legs.h2, f.legs.h3,
                                               f.kind == CameraKind::thesis ? 1 : 0};
  for (std::uint32_t i = 0; i < kFramePackStateWords; ++i) put_u32(out + 4 * i, static_cast<std::uint32_t>(v[i]));
  if (odometry == nullptr) return;
  std::uint8_t* o = out + 4 * kFramePackStateWords;
  put_u32(o, static_cast<std::uint32_t>(odometry->dx));
  put_u32(o + 4, static_cast<std::uint32_t>(odometry->dy));
  put_u32(o + 8, odometry->dtheta.bam);
}

// Reads frames by index (stdio only: no allocation beyond stdio's buffer).
class FramePack {
 public:
  FramePack() = default;
  FramePack(const FramePack&) = delete;
  FramePack& operator=(const FramePack&) = delete;
  ~FramePack() {
    if (file_ != nullptr) std::fclose(file_);
  }

  // False (with a message on stderr) when the file is missing or not a pack.
  bool open(const char* path) {
    file_ = std::fopen(path, "rb");
    if (file_ == nullptr) {
      std::fprintf(stderr, "%s: cannot open (make build/corpus.pack)\n", path);
      return false;
    }
    std::uint8_t header[kFramePackHeader];
    if (std::fread(header, 1, sizeof header, file_) != sizeof header) header[0] = 0;
    for (int i = 0; i < 8; ++i) {
      if (header[i] != static_cast<std::uint8_t>(kFramePackMagic[i])) {
        std::fprintf(stderr, "%s: not a frame pack\n", path);
        return false;
      }
    }
    count_ = get_u32(header + 8);
    return true;
  }
  std::uint32_t count() const { return count_; }

  bool read(std::uint32_t index, PackedFrame* out) {
    if (index >= count_ ||
        std::fseek(file_, static_cast<long>(kFramePackHeader + index * kFramePackRecord), SEEK_SET) != 0) {
      return false;
    }
    std::uint8_t state[4 * kFramePackStateWords];
    if (std::fread(state, 1, sizeof state, file_) != sizeof state ||
        std::fread(&out->frame, 1, sizeof(Frame), file_) != sizeof(Frame)) {
      return false;
    }
    decode_state(state, out);
    return true;
  }

 private:
  std::FILE* file_ = nullptr;
  std::uint32_t count_ = 0;
};

}  // namespace bench
}  // namespace turf

#endif  // TURF_BENCH_FRAME_PACK_HPP
