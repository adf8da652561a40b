// What the synthetic camera's tests share (tests/test_synthetic_camera*.cpp):
// the line400 set-up with the head and settings asked for.
//
// The helpers stand in the anonymous namespace the tests stand in, as they did
// when each suite was one file: every test file has its own copy.
#ifndef TURF_TESTS_SYNTHETIC_CAMERA_FIXTURES_HPP
#define TURF_TESTS_SYNTHETIC_CAMERA_FIXTURES_HPP

#include "sim/render.hpp"

namespace turf {
namespace sim {
namespace {

inline RenderRequest line400(double tilt, double pan, const RenderSettings& settings) {
  RenderRequest r;
  r.pose = FieldPose{-550, 0, -150};
  r.reading = CameraState{tilt, pan, 0, {{80, 75, 125}}};
  r.settings = settings;
  r.seed = 7;
  return r;
}

}  // namespace
}  // namespace sim
}  // namespace turf

#endif  // TURF_TESTS_SYNTHETIC_CAMERA_FIXTURES_HPP
