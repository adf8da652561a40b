// cycle_harness FUNCTION [STRIDE]: calls one core function over its test grid
// (every STRIDE-th point, default 1), for toolchain/cycles to count under
// qemu-mipsel. Does nothing else between the calls, so every measured call is
// the function alone (with what it calls itself). Built static for mipsel.
//
// cycle_harness MODE PACK [STRIDE]: the wall/line step over every STRIDE-th
// frame of a frame pack (bench/frame_pack.hpp, build/corpus.pack), with the
// default rules; per frame, the camera model and transform are made first
// (not part of the step), then one call of the step (call k is frame
// k * STRIDE: a frame without a transform is an error, not skipped):
//   lines          turf::extract_lines (its stages are the functions it calls)
//   ref_table      ref::extract_lines, Flavour::reference (the q14 trig table)
//   ref_libm       ref::extract_lines, Flavour::ideal (libm cos/sin per vote)
//   lines_points   no measurement: prints "INDEX POINTS DROPPED SEGMENTS" per
//                  frame of the core's step (run it untraced: toolchain/qemu-run)
//
// cycle_harness MODE PACK [STRIDE | @LIST]: the robot step (turf/robots.hpp,
// kDefaultFootRule) over every STRIDE-th frame of the pack or over the frames
// listed in the file LIST (one index a line, in that order); per frame the
// camera model and transform first, then one call of the step:
//   robots         turf::extract_robots (its stages are the functions it calls)
//   robots_count   no measurement: prints "INDEX ROBOTS SEARCHES" per frame
//                  (SEARCHES: search_foot calls, 0 when image_tilt fails)
//
// cycle_harness MODE PACK [STRIDE | @LIST]: the landmark step
// (turf/landmarks.hpp) over the frames as for the robot step:
//   landmarks        turf::extract_landmarks (its stages are the functions it calls)
//   landmarks_count  no measurement: prints "INDEX SIGHTINGS USABLE TILT_OK BLOBS"
//                    per frame (SIGHTINGS: measure_landmark calls; TILT_OK 1 when
//                    image_tilt succeeds, i.e. pair_landmarks is called)
//
// cycle_harness srl_list|srl_stages|srl_steps|srl_head STATES: Sensor Resetting
// Localization (turf/localization.hpp, kDefaultFilterParams) on realistic
// filter states (bench/srl_cycles; docs/performance.md):
//   srl_list     no measurement: builds the states and writes them to the file
//                STATES, then runs what srl_stages and srl_steps run and prints
//                one line per measured call, in call order (see run_srl)
//   srl_stages   each stage once per state on a copy of it: predict, weigh_line
//                (wall, line, unknown of the wall, unknown of the line),
//                weigh_landmark; then on the state the last weigh left,
//                normalize_weights, effective_sample_size, replace_particles,
//                reset_from_line, estimate_pose
//   srl_steps    srl_step (the whole step) with one unknown-kind reading, twice a
//                state (the wall's and the painted line's), each from the saved state
//   srl_head     choose_head (turf/head.hpp) on each state, with the loop's
//                wall/line, landmark and both sets of views (bench/head_cycles)
// The states and readings: bench/srl_states.hpp (24 filters: 8 each uniform,
// converging, converged); the measured calls read the true pose after one more step.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "cycle_harness.hpp"
#include "reference/numerics_grid.hpp"
#include "turf/camera.hpp"
#include "turf/numerics.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace bench {
volatile std::int32_t g_sink;
}  // namespace bench
}  // namespace turf

namespace {

using namespace turf;
using bench::g_sink;

// What `num / den` on 64-bit operands compiles to on the target: a call of
// libgcc's __udivdi3 (the baseline udiv64_32 replaces).
__attribute__((noinline)) std::uint32_t libgcc_udiv64(std::uint64_t num, std::uint64_t den) {
  return static_cast<std::uint32_t>(num / den);
}

// The camera geometry over the thesis's head angle grid (tilt -35..15 step
// 5, pan -60..60 step 15) and all five postures of Table 3.1: 495 transforms;
// every pixel centre of the 88x60 image is projected through each of the
// first 8 (42,240 projections).
void run_geometry(const char* name) {
  CameraModel model{};
  (void)make_camera_model(kErs1100Camera, CameraKind::pinhole, &model);
  int transforms = 0;
  for (const Posture& posture : kThesisPostures) {
    for (int tilt = -35; tilt <= 15; tilt += 5) {
      for (int pan = -60; pan <= 60; pan += 15) {
        const HeadAngles head{angle_from_deg(tilt), angle_from_deg(pan), Angle{0}};
        CameraTransform t{};
        g_sink = static_cast<std::int32_t>(camera_transform(kErs1100, head, posture.legs, &t));
        if (std::strcmp(name, "image_tilt") == 0) {
          Angle phi{0};
          g_sink = static_cast<std::int32_t>(image_tilt(t, &phi)) + static_cast<std::int32_t>(phi.bam);
        } else if (std::strcmp(name, "ground_point") == 0 && transforms++ < 8) {
          for (subpx_q8 y = 0; y < 60 * kSubpxOne; y += kSubpxOne) {
            for (subpx_q8 x = 0; x < 88 * kSubpxOne; x += kSubpxOne) {
              GroundPoint g{};
              g_sink = static_cast<std::int32_t>(ground_point(t, model, x, y, &g)) + g.x + g.y;
            }
          }
        }
      }
    }
  }
}

void run(const char* name, std::uint32_t stride) {
  if (std::strcmp(name, "camera_transform") == 0 || std::strcmp(name, "ground_point") == 0 ||
      std::strcmp(name, "image_tilt") == 0) {
    run_geometry(name);
    return;
  }
  if (std::strcmp(name, "sin_q30") == 0) {
    for (std::uint32_t i = 0; i < grid::kAnglePoints; i += stride) g_sink = sin_q30(grid::angle_point(i));
  } else if (std::strcmp(name, "cos_q30") == 0) {
    for (std::uint32_t i = 0; i < grid::kAnglePoints; i += stride) g_sink = cos_q30(grid::angle_point(i));
  } else if (std::strcmp(name, "sincos_q30") == 0) {
    for (std::uint32_t i = 0; i < grid::kAnglePoints; i += stride) g_sink = sincos_q30(grid::angle_point(i)).sin;
  } else if (std::strcmp(name, "atan2_angle") == 0) {
    for (std::uint32_t i = 0; i < grid::kVectorPoints; i += stride) {
      const grid::Vector v = grid::vector_point(i);
      Angle a{0};
      g_sink = static_cast<std::int32_t>(atan2_angle(v.y, v.x, &a)) + static_cast<std::int32_t>(a.bam);
    }
  } else if (std::strcmp(name, "isqrt32") == 0) {
    for (std::uint32_t i = 0; i < grid::kSqrtPoints; i += stride) {
      g_sink = static_cast<std::int32_t>(isqrt32(grid::sqrt_point(i)));
    }
  } else if (std::strcmp(name, "isqrt64") == 0) {
    for (std::uint32_t i = 0; i < grid::kSqrt64Points; i += stride) {
      g_sink = static_cast<std::int32_t>(isqrt64(grid::sqrt64_point(i)));
    }
  } else if (std::strcmp(name, "exp_neg_q30") == 0) {
    for (std::uint32_t i = 0; i < grid::kExpPoints; i += stride) g_sink = exp_neg_q30(grid::exp_point(i));
  } else if (std::strcmp(name, "udiv64_32") == 0) {
    for (std::uint32_t i = 0; i < grid::kDivPoints; i += stride) {
      const grid::Division d = grid::division_point(i);
      std::uint32_t q = 0, r = 0;
      g_sink = static_cast<std::int32_t>(udiv64_32(d.num, d.den, &q, &r)) + static_cast<std::int32_t>(q + r);
    }
  } else if (std::strcmp(name, "libgcc_udiv64") == 0) {
    for (std::uint32_t i = 0; i < grid::kDivPoints; i += stride) {
      const grid::Division d = grid::division_point(i);
      g_sink = static_cast<std::int32_t>(libgcc_udiv64(d.num, d.den));
    }
  } else if (std::strcmp(name, "div64_round") == 0) {
    for (std::uint32_t i = 0; i < grid::kDivPoints; i += stride) {
      const grid::WideDivision d = grid::wide_division_point(i);
      std::int32_t v = 0;
      g_sink = static_cast<std::int32_t>(div64_round(d.num, d.den, &v)) + v;
    }
  } else if (std::strcmp(name, "div_round") == 0) {
    for (std::uint32_t i = 0; i < grid::kDivPoints; i += stride) {
      const grid::RoundedDivision d = grid::rounded_division_point(i);
      std::int32_t v = 0;
      g_sink = static_cast<std::int32_t>(div_round(d.num, d.den, d.frac_bits, &v)) + v;
    }
  } else {
    std::fprintf(stderr, "cycle_harness: unknown function '%s'\n", name);
    std::exit(2);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::strncmp(argv[1], "srl", 3) == 0) {
    const int status = argc == 3 ? bench::run_srl(argv[1], argv[2]) : -1;
    if (status < 0) std::fprintf(stderr, "usage: cycle_harness srl_list|srl_stages|srl_steps|srl_head STATES\n");
    return status < 0 ? 2 : status;
  }
  const bool robots = argc >= 2 && std::strncmp(argv[1], "robots", 6) == 0;
  const bool landmarks = argc >= 2 && std::strncmp(argv[1], "landmarks", 9) == 0;
  const bool listed = robots || landmarks;  // the modes that take @LIST
  const bool pack_mode =
      listed || (argc >= 2 && (std::strncmp(argv[1], "lines", 5) == 0 || std::strncmp(argv[1], "ref_", 4) == 0));
  const int stride_arg = pack_mode ? 3 : 2;
  if (argc < stride_arg || argc > stride_arg + 1) {
    std::fprintf(stderr,
                 "usage: cycle_harness FUNCTION [STRIDE]\n"
                 "       cycle_harness lines|ref_table|ref_libm|lines_points PACK [STRIDE]\n"
                 "       cycle_harness robots|robots_count PACK [STRIDE | @LIST]\n"
                 "       cycle_harness landmarks|landmarks_count PACK [STRIDE | @LIST]\n"
                 "       cycle_harness srl_list|srl_stages|srl_steps|srl_head STATES\n");
    return 2;
  }
  const char* list = listed && argc == stride_arg + 1 && argv[stride_arg][0] == '@' ? argv[stride_arg] + 1 : nullptr;
  const long stride =
      argc == stride_arg + 1 && list == nullptr ? std::strtol(argv[stride_arg], nullptr, 10) : 1;
  if (stride < 1) {
    std::fprintf(stderr, "cycle_harness: STRIDE must be >= 1\n");
    return 2;
  }
  if (pack_mode) {
    const auto n = static_cast<std::uint32_t>(stride);
    const int status = robots      ? bench::run_robots(argv[1], argv[2], n, list)
                       : landmarks ? bench::run_landmarks(argv[1], argv[2], n, list)
                                   : bench::run_lines(argv[1], argv[2], n);
    if (status < 0) std::fprintf(stderr, "cycle_harness: unknown mode '%s'\n", argv[1]);
    return status < 0 ? 2 : status;
  }
  run(argv[1], static_cast<std::uint32_t>(stride));
  return 0;
}
