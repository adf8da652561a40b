// What the fuzz targets share (tests/fuzz/, docs/reliability.md): the
// fuzzer's bytes read as the integers a target needs, and a property check
// that stops the run with a message (libFuzzer then saves the input).
#ifndef TURF_TESTS_FUZZ_INPUT_HPP
#define TURF_TESTS_FUZZ_INPUT_HPP

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

#include "reference/camera_geometry.hpp"
#include "turf/camera.hpp"
#include "turf/status.hpp"

namespace turf {
namespace fuzz {

// The input's bytes in order; past the end every value is 0, so that every
// input, however short, is a whole test case.
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t u8() { return at_ < size_ ? data_[at_++] : 0; }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(u8()) << (8 * i);
    return v;
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  // In [lo, hi], most of the time; any 32-bit value when the selector byte says so
  // (so that both the documented range and its edges are covered).
  std::int32_t in(std::int32_t lo, std::int32_t hi) {
    const std::uint8_t mode = u8();
    const std::int32_t raw = i32();
    if (mode >= 240) return raw;
    const std::uint32_t span = static_cast<std::uint32_t>(hi) - static_cast<std::uint32_t>(lo) + 1u;
    return span == 0 ? raw : static_cast<std::int32_t>(static_cast<std::uint32_t>(lo) + static_cast<std::uint32_t>(raw) % span);
  }
  // Fills `n` bytes; what is left of the input, then zeros.
  void bytes(void* out, std::size_t n) {
    auto* p = static_cast<std::uint8_t*>(out);
    const std::size_t have = at_ < size_ ? (size_ - at_ < n ? size_ - at_ : n) : 0;
    if (have > 0) std::memcpy(p, data_ + at_, have);
    if (n > have) std::memset(p + have, 0, n - have);
    at_ += have;
  }
  std::size_t left() const { return at_ < size_ ? size_ - at_ : 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// A camera state for the frame targets (lines, robots, process_frame,
// landmarks), read as tests/fuzz/make_seeds.py writes it: the model's kind,
// the head's tilt, pan and roll (each Input::in within a range: tilt -45..5,
// pan -90..90, roll -30..30 deg, or the joint ranges of `joints` when given),
// a posture of Table 3.1 or (>= 250) raw leg heights.
struct CameraState {
  CameraKind kind;
  HeadAngles head;
  LegHeights legs;
};
inline CameraState camera_state(Input* in, const RobotConstants* joints = nullptr) {
  constexpr std::int32_t kDeg = 65536;
  CameraState c{};
  c.kind = in->u8() % 2 == 0 ? CameraKind::pinhole : CameraKind::thesis;
  const std::int32_t tilt = joints ? in->in(joints->tilt_min_deg * kDeg, joints->tilt_max_deg * kDeg)
                                   : in->in(-45 * kDeg, 5 * kDeg);
  const std::int32_t pan = joints ? in->in(joints->pan_min_deg * kDeg, joints->pan_max_deg * kDeg)
                                  : in->in(-90 * kDeg, 90 * kDeg);
  const std::int32_t roll = joints ? in->in(joints->roll_min_deg * kDeg, joints->roll_max_deg * kDeg)
                                   : in->in(-30 * kDeg, 30 * kDeg);
  c.head = head_angles_from_deg_q16(tilt, pan, roll);
  const std::uint8_t posture = in->u8();
  c.legs = kThesisPostures[posture % kThesisPostureCount].legs;
  if (posture >= 250) c.legs = LegHeights{in->in(16, 3200), in->in(16, 3200), in->in(16, 3200)};
  return c;
}

// The core's camera for that state and the reference's transform; false
// when the state is not a camera pose (a target then has nothing to test).
struct Cameras {
  CameraModel model;
  CameraTransform transform;
  ref::Transform exact;
};
inline bool cameras_of(const CameraState& c, Cameras* out) {
  return make_camera_model(kErs1100Camera, c.kind, &out->model) == Status::ok &&
         camera_transform(kErs1100, c.head, c.legs, &out->transform) == Status::ok &&
         ref::camera_transform(kErs1100, c.head, c.legs, &out->exact) == Status::ok;
}

// The status is one of a documented set.
inline bool is_one_of(Status s, std::initializer_list<Status> set) {
  for (const Status t : set) {
    if (s == t) return true;
  }
  return false;
}

[[noreturn]] inline void property_failed(const char* file, int line, const char* what) {
  std::fprintf(stderr, "%s:%d: property does not hold: %s\n", file, line, what);
  std::abort();
}

}  // namespace fuzz
}  // namespace turf

// A property of the output; its failure is a finding.
#define FUZZ_CHECK(cond) ((cond) ? (void)0 : ::turf::fuzz::property_failed(__FILE__, __LINE__, #cond))

#endif  // TURF_TESTS_FUZZ_INPUT_HPP
