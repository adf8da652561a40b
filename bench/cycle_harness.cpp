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
// cycle_harness srl_list|srl_stages|srl_steps STATES: Sensor Resetting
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
// The states and readings: bench/srl_states.hpp (24 filters: 8 each uniform,
// converging, converged); the measured calls read the true pose after one more step.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "frame_pack.hpp"
#include "srl_states.hpp"
#include "reference/lines.hpp"
#include "reference/numerics_grid.hpp"
#include "turf/camera.hpp"
#include "core/localization/likelihood_kernel.hpp"
#include "core/localization/line_kernel.hpp"
#include "turf/lines.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"
#include "turf/tables.hpp"
#include "turf/robots.hpp"

namespace {

volatile std::int32_t g_sink;  // keeps the results alive

using namespace turf;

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

// The wall/line step over a frame pack (see the top of this file).
int run_lines(const char* mode, const char* pack_path, std::uint32_t stride) {
  const bool core = std::strcmp(mode, "lines") == 0, points = std::strcmp(mode, "lines_points") == 0;
  const bool table = std::strcmp(mode, "ref_table") == 0, libm = std::strcmp(mode, "ref_libm") == 0;
  if (!core && !points && !table && !libm) return -1;
  static bench::FramePack pack;
  if (!pack.open(pack_path)) return 1;
  static bench::PackedFrame f;
  static LineWorkspace workspace;
  static LineResult result;
  for (std::uint32_t i = 0; i < pack.count(); i += stride) {
    if (!pack.read(i, &f)) {
      std::fprintf(stderr, "cycle_harness: %s: cannot read frame %u\n", pack_path, i);
      return 1;
    }
    const HeadAngles head = f.head();
    if (core || points) {
      CameraModel model{};
      CameraTransform transform{};
      if (make_camera_model(kErs1100Camera, f.kind, &model) != Status::ok ||
          camera_transform(kErs1100, head, f.legs, &transform) != Status::ok) {
        std::fprintf(stderr, "cycle_harness: frame %u: no camera transform\n", i);
        return 1;
      }
      g_sink = static_cast<std::int32_t>(
                   extract_lines(f.frame, transform, model, kDefaultLineParams, &workspace, &result)) +
               result.count;
      if (points) std::printf("%u %d %d %d\n", i, result.edge_points, result.edge_points_dropped, result.count);
    } else {
      ref::Transform transform{};
      if (ref::camera_transform(kErs1100, head, f.legs, &transform) != Status::ok) {
        std::fprintf(stderr, "cycle_harness: frame %u: no camera transform\n", i);
        return 1;
      }
      const ref::LinesD d = ref::extract_lines(f.frame, transform, kErs1100Camera, f.kind, kDefaultLineParams,
                                               table ? ref::Flavour::reference : ref::Flavour::ideal);
      g_sink = static_cast<std::int32_t>(d.points.size() + d.segments.size());
    }
  }
  return 0;
}

// The robot step over a frame pack (see the top of this file). `list` (null:
// every `stride`-th frame) names a file of frame indices.
int run_robots(const char* mode, const char* pack_path, std::uint32_t stride, const char* list) {
  const bool count = std::strcmp(mode, "robots_count") == 0;
  if (!count && std::strcmp(mode, "robots") != 0) return -1;
  static bench::FramePack pack;
  if (!pack.open(pack_path)) return 1;
  std::FILE* indices = nullptr;
  if (list != nullptr && (indices = std::fopen(list, "r")) == nullptr) {
    std::fprintf(stderr, "cycle_harness: cannot open %s\n", list);
    return 1;
  }
  static bench::PackedFrame f;
  static RobotWorkspace workspace;
  static RobotResult result;
  int status = 0;
  for (std::uint32_t next = 0;; next += stride) {
    std::uint32_t i = next;
    if (indices != nullptr) {
      unsigned long v = 0;
      const int got = std::fscanf(indices, "%lu", &v);
      if (got == EOF) break;
      if (got != 1 || v >= pack.count()) {
        std::fprintf(stderr, "cycle_harness: %s: not a frame index of %s\n", list, pack_path);
        status = 1;
        break;
      }
      i = static_cast<std::uint32_t>(v);
    } else if (i >= pack.count()) {
      break;
    }
    CameraModel model{};
    CameraTransform transform{};
    if (!pack.read(i, &f) || make_camera_model(kErs1100Camera, f.kind, &model) != Status::ok ||
        camera_transform(kErs1100, f.head(), f.legs, &transform) != Status::ok) {
      std::fprintf(stderr, "cycle_harness: %s: frame %u unreadable or without a camera transform\n", pack_path, i);
      status = 1;
      break;
    }
    g_sink = static_cast<std::int32_t>(
                 extract_robots(f.frame, transform, model, kDefaultFootRule, &workspace, &result)) +
             result.count;
    if (count) std::printf("%u %d %d\n", i, result.count, result.tilt == Status::ok ? result.count : 0);
  }
  if (indices != nullptr) std::fclose(indices);
  return status;
}

// ------------------------------------------------------------------ SRL

using bench::kSrlPoses;
using bench::kSrlPoseCount;
using bench::kSrlScenarios;
using bench::kSrlStateCount;
using bench::kSrlOdometry;
using bench::SrlPose;
using bench::SrlState;
using bench::srl_walk;
using bench::srl_line_reading;
using bench::srl_landmark_reading;

int srl_build_states(SrlState* states) {
  static FilterWorkspace workspace;
  for (int k = 0; k < kSrlStateCount; ++k) {
    if (!bench::srl_build_state(k, &states[k], &workspace)) {
      std::fprintf(stderr, "cycle_harness: srl state %d: a step failed\n", k);
      return 1;
    }
  }
  return 0;
}

// How the line kernel's tests sort a reading's (particle, candidate) pairs:
// within the lambda reach of lambda_j's table interval, within both reaches
// (the Gaussian's sigmas interpolated), and with an exponent below 16 (exp
// evaluated). The kernel's own tests, repeated (line_kernel.hpp).
struct SrlReachCounts {
  std::int32_t in_lambda, in_both, exps;
};
SrlReachCounts srl_reach_counts(const LineReading& r, const ParticleFilter& f) {
  SrlReachCounts n{0, 0, 0};
  line_kernel::LineContext c{};
  if (!line_kernel::make_context(r, &c)) return n;
  for (const Particle& particle : f.particles) {
    const line_kernel::Projections p = line_kernel::project(particle.pose.x, particle.pose.y);
    const Angle zeta_plus_theta = c.zeta + particle.pose.theta;
    for (int j = c.first; j < c.first + c.count; ++j) {
      const SrlLine& line = kSrlLines.line[j];
      const mm_q4 s = line.rho - p.u[line.direction];
      const mm_q4 lambda_j = s < 0 ? -s : s;
      const std::uint32_t k = static_cast<std::uint32_t>(lambda_j) >> kLineNoiseStepShift;
      const LineReach& reach = kLineReach.r[k < kLineNoiseSteps ? k : kLineNoiseSteps];
      const std::uint32_t dlambda = abs_u32(c.lambda - lambda_j);
      if (dlambda >= reach.lambda_q4) continue;
      ++n.in_lambda;
      const Angle foot = s >= 0 ? line.foot_if_below : line.foot_if_above;
      const std::uint32_t dzeta = abs_u32((zeta_plus_theta - foot).signed_bam() >> 12);
      if (dzeta >= reach.zeta) continue;
      ++n.in_both;
      const LineNoise noise = likelihood::line_noise_at(lambda_j);
      std::uint32_t a = 0, b = 0;
      if (likelihood::t_squared(dlambda, noise.inv_lambda_q30, &a) &&
          likelihood::t_squared(dzeta, noise.inv_zeta_q30, &b) && a + b < likelihood::kELimitQ16) {
        ++n.exps;
      }
    }
  }
  return n;
}

const char* srl_kind_name(LineKind kind) {
  return kind == LineKind::wall ? "wall" : kind == LineKind::line ? "line" : "unknown";
}

// One list line (srl_list): phase function scenario state pose kind lambda_mm
// zeta_deg candidates in_lambda in_both exps nonzero replaced resampled ("-":
// not applicable; resampled: 1 when the step re-placed, as srl_step decides).
void srl_print(const char* phase, const char* function, const SrlState& s, int k, const char* kind, double lambda_mm,
               double zeta_deg, int candidates, const SrlReachCounts* n, int nonzero, int replaced,
               int resampled = -1) {
  std::printf("%s %s %s %d %s %s", phase, function, kSrlScenarios[s.scenario], k, kSrlPoses[s.pose].name, kind);
  if (lambda_mm >= 0) {
    std::printf(" %.1f %.1f", lambda_mm, zeta_deg);
  } else {
    std::printf(" - -");
  }
  if (n != nullptr) {
    std::printf(" %d %d %d %d", candidates, n->in_lambda, n->in_both, n->exps);
  } else {
    std::printf(" - - - -");
  }
  for (const int v : {nonzero, replaced, resampled}) {
    if (v >= 0) {
      std::printf(" %d", v);
    } else {
      std::printf(" -");
    }
  }
  std::printf("\n");
}
double srl_mm(mm_q4 v) { return static_cast<double>(v) / kMmOne; }
double srl_deg(Angle a) { return static_cast<double>(angle_to_deg_q16(a)) / kQ16One; }
int srl_candidates(LineKind kind) { return kind == LineKind::wall ? 8 : kind == LineKind::line ? 3 : 11; }

// The measured calls (see the top of this file); `list` prints them instead
// of being traced (the same calls, in the same order).
void srl_measure(bool stages, bool list, const SrlState* states) {
  static ParticleFilter f, predicted;
  static FilterWorkspace workspace;
  for (int k = 0; k < kSrlStateCount; ++k) {
    const SrlState& s = states[k];
    const SrlPose& p = kSrlPoses[s.pose];
    const Pose truth = srl_walk(s.truth, s.filter.params);
    const LineReading lines[4] = {srl_line_reading(truth, p.wall, LineKind::wall),
                                  srl_line_reading(truth, p.line, LineKind::line),
                                  srl_line_reading(truth, p.wall, LineKind::unknown),
                                  srl_line_reading(truth, p.line, LineKind::unknown)};
    const LandmarkReading landmark = srl_landmark_reading(truth, p.landmark);
    WeighResult w{};
    if (stages) {
      f = s.filter;
      g_sink = static_cast<std::int32_t>(predict(kSrlOdometry, &f));
      if (list) srl_print("stages", "predict", s, k, "-", -1, 0, 0, nullptr, -1, -1);
      predicted = f;
      g_sink = static_cast<std::int32_t>(weigh_landmark(landmark, &f, &workspace, &w)) + w.nonzero;
      if (list) {
        srl_print("stages", "weigh_landmark", s, k, "landmark", srl_mm(landmark.distance), srl_deg(landmark.bearing), 0,
                  nullptr, w.nonzero, -1);
      }
      for (const LineReading& r : lines) {
        f = predicted;
        g_sink = static_cast<std::int32_t>(weigh_line(r, &f, &workspace, &w)) + w.nonzero;
        if (list) {
          const SrlReachCounts n = srl_reach_counts(r, predicted);
          srl_print("stages", "weigh_line", s, k, srl_kind_name(r.kind), srl_mm(r.lambda), srl_deg(r.zeta),
                    srl_candidates(r.kind), &n, w.nonzero, -1);
        }
      }
      // The state the last weigh (unknown kind, the painted line) left.
      g_sink = static_cast<std::int32_t>(normalize_weights(&f));
      if (list) srl_print("stages", "normalize_weights", s, k, "-", -1, 0, 0, nullptr, -1, -1);
      g_sink = effective_sample_size(f);
      if (list) srl_print("stages", "effective_sample_size", s, k, "-", -1, 0, 0, nullptr, -1, -1);
      g_sink = static_cast<std::int32_t>(replace_particles(&f, &workspace));
      if (list) srl_print("stages", "replace_particles", s, k, "-", -1, 0, 0, nullptr, -1, -1);
      std::int32_t replaced = 0;
      g_sink = static_cast<std::int32_t>(reset_from_line(lines[3], w, &f, &replaced)) + replaced;
      if (list) srl_print("stages", "reset_from_line", s, k, "unknown", srl_mm(lines[3].lambda), srl_deg(lines[3].zeta),
                          0, nullptr, w.nonzero, replaced);
      PoseEstimate e{};
      g_sink = static_cast<std::int32_t>(estimate_pose(f, &e)) + e.mean.x;
      if (list) srl_print("stages", "estimate_pose", s, k, "-", -1, 0, 0, nullptr, -1, -1);
    } else {
      for (int i = 2; i < 4; ++i) {
        StepReadings readings{};
        readings.line_count = 1;
        readings.lines[0] = lines[i];
        StepResult result{};
        f = s.filter;
        g_sink = static_cast<std::int32_t>(srl_step(kSrlOdometry, readings, &f, &workspace, &result)) +
                 result.replaced;
        if (list) {
          // What the step's weigh saw: the same predict on a copy (the same bits).
          predicted = s.filter;
          (void)predict(kSrlOdometry, &predicted);
          const SrlReachCounts n = srl_reach_counts(lines[i], predicted);
          (void)weigh_line(lines[i], &predicted, &workspace, &w);
          // srl_step's rule: normalize and test the ESS only after a weigh
          // some particle survived.
          int resampled = 0;
          if (w.nonzero > 0) {
            (void)normalize_weights(&predicted);
            resampled = needs_replacement(predicted) ? 1 : 0;
          }
          srl_print("steps", "srl_step", s, k, "unknown", srl_mm(lines[i].lambda), srl_deg(lines[i].zeta), 11, &n,
                    w.nonzero, result.replaced, resampled);
        }
      }
    }
  }
}

int run_srl(const char* mode, const char* path) {
  const bool list = std::strcmp(mode, "srl_list") == 0, stages = std::strcmp(mode, "srl_stages") == 0;
  if (!list && !stages && std::strcmp(mode, "srl_steps") != 0) return -1;
  static SrlState states[kSrlStateCount];
  if (list) {
    if (srl_build_states(states) != 0) return 1;
    std::FILE* out = std::fopen(path, "wb");
    if (out == nullptr || std::fwrite(states, sizeof states, 1, out) != 1 || std::fclose(out) != 0) {
      std::fprintf(stderr, "cycle_harness: cannot write %s\n", path);
      return 1;
    }
    std::printf("phase function scenario state pose kind lambda_mm zeta_deg candidates in_lambda in_both exps "
                "nonzero replaced\n");
    srl_measure(true, true, states);
    srl_measure(false, true, states);
    return 0;
  }
  std::FILE* in = std::fopen(path, "rb");
  const bool read = in != nullptr && std::fread(states, sizeof states, 1, in) == 1;
  if (in != nullptr) std::fclose(in);
  if (!read) {
    std::fprintf(stderr, "cycle_harness: cannot read %s (made by srl_list)\n", path);
    return 1;
  }
  srl_measure(stages, false, states);
  return 0;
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
    const int status = argc == 3 ? run_srl(argv[1], argv[2]) : -1;
    if (status < 0) std::fprintf(stderr, "usage: cycle_harness srl_list|srl_stages|srl_steps STATES\n");
    return status < 0 ? 2 : status;
  }
  const bool robots = argc >= 2 && std::strncmp(argv[1], "robots", 6) == 0;
  const bool pack_mode =
      robots || (argc >= 2 && (std::strncmp(argv[1], "lines", 5) == 0 || std::strncmp(argv[1], "ref_", 4) == 0));
  const int stride_arg = pack_mode ? 3 : 2;
  if (argc < stride_arg || argc > stride_arg + 1) {
    std::fprintf(stderr,
                 "usage: cycle_harness FUNCTION [STRIDE]\n"
                 "       cycle_harness lines|ref_table|ref_libm|lines_points PACK [STRIDE]\n"
                 "       cycle_harness robots|robots_count PACK [STRIDE | @LIST]\n"
                 "       cycle_harness srl_list|srl_stages|srl_steps STATES\n");
    return 2;
  }
  const char* list = robots && argc == stride_arg + 1 && argv[stride_arg][0] == '@' ? argv[stride_arg] + 1 : nullptr;
  const long stride =
      argc == stride_arg + 1 && list == nullptr ? std::strtol(argv[stride_arg], nullptr, 10) : 1;
  if (stride < 1) {
    std::fprintf(stderr, "cycle_harness: STRIDE must be >= 1\n");
    return 2;
  }
  if (pack_mode) {
    const int status = robots ? run_robots(argv[1], argv[2], static_cast<std::uint32_t>(stride), list)
                              : run_lines(argv[1], argv[2], static_cast<std::uint32_t>(stride));
    if (status < 0) std::fprintf(stderr, "cycle_harness: unknown mode '%s'\n", argv[1]);
    return status < 0 ? 2 : status;
  }
  run(argv[1], static_cast<std::uint32_t>(stride));
  return 0;
}
