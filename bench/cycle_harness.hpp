// What the cycle harness's files share (bench/cycle_harness.cpp: its usage;
// the numerics and the camera geometry there, the frame-pack steps in
// cycle_harness_frames.cpp, Sensor Resetting Localization in
// cycle_harness_srl.cpp).
#ifndef TURF_BENCH_CYCLE_HARNESS_HPP
#define TURF_BENCH_CYCLE_HARNESS_HPP

#include <cstdint>

namespace turf {
namespace bench {

extern volatile std::int32_t g_sink;  // keeps the results alive

// A mode over a frame pack: the wall/line step (lines, ref_table, ref_libm,
// lines_points), the robot step (robots, robots_count) and the landmark step
// (landmarks, landmarks_count; for both, `list`, null: every `stride`-th
// frame, else a file of frame indices). 0, 1 on an error, -1 when `mode` is
// not one of theirs.
int run_lines(const char* mode, const char* pack_path, std::uint32_t stride);
int run_robots(const char* mode, const char* pack_path, std::uint32_t stride, const char* list);
int run_landmarks(const char* mode, const char* pack_path, std::uint32_t stride, const char* list);

// srl_list, srl_stages, srl_steps on the states in the file at `path`; the
// same return values.
int run_srl(const char* mode, const char* path);

}  // namespace bench
}  // namespace turf

#endif  // TURF_BENCH_CYCLE_HARNESS_HPP
