// turf error-analysis --out-dir DIR [--step DEG]
// turf error-analysis --ten-percent [--step DEG]
// The thesis's error analysis (sec. 5.2) on the reference geometry, for both
// camera models: CSV files for Fig. 5.1-5.3 (docs/geometry.md plots them), or
// the distance up to which a one-pixel error stays within 10%.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "reference/error_analysis.hpp"

namespace turf {
namespace cli {

namespace {

const char* kind_name(CameraKind k) { return k == CameraKind::pinhole ? "pinhole" : "thesis"; }

bool write_csv(const std::string& path, const std::vector<std::vector<ref::ErrorSample>>& series,
               const std::vector<double>& dh) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  // One block per series, separated by two blank lines (gnuplot's `index`).
  for (std::size_t i = 0; i < series.size(); ++i) {
    std::fprintf(f, "# dh_mm=%g\ntilt_deg,distance_mm,error_mm\n", dh[i]);
    for (const ref::ErrorSample& s : series[i]) {
      std::fprintf(f, "%.2f,%.3f,%.4f\n", s.tilt_deg, s.distance_mm, s.error_mm);
    }
    std::fprintf(f, "\n\n");
  }
  return std::fclose(f) == 0;
}

}  // namespace

int error_analysis_command(int argc, char** argv) {
  const char* out_dir = nullptr;
  bool ten_percent = false;
  double step = 0.1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--out-dir") == 0 && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (std::strcmp(argv[i], "--ten-percent") == 0) {
      ten_percent = true;
    } else if (std::strcmp(argv[i], "--step") == 0 && i + 1 < argc && parse_number(argv[i + 1], &step) &&
               step >= 0.01 && step <= 10) {
      ++i;
    } else {
      std::fprintf(stderr, "usage: turf error-analysis (--out-dir DIR | --ten-percent) [--step DEG in 0.01..10]\n");
      return 2;
    }
  }
  if ((out_dir == nullptr) == !ten_percent) {
    std::fprintf(stderr, "usage: turf error-analysis (--out-dir DIR | --ten-percent) [--step DEG]\n");
    return 2;
  }
  const std::string base = out_dir != nullptr ? std::string(out_dir) + "/" : "";
  for (CameraKind kind : {CameraKind::pinhole, CameraKind::thesis}) {
    const std::vector<ref::ErrorSample> pixel = ref::pixel_shift_errors(kind, step);
    if (ten_percent) {
      std::printf("%-8s one-pixel error within 10%% of the distance up to %.0f mm\n", kind_name(kind),
                  ref::ten_percent_distance(pixel));
    } else if (!write_csv(base + "fig5_1_" + kind_name(kind) + ".csv", {pixel}, {0})) {
      std::fprintf(stderr, "turf error-analysis: cannot write to %s\n", out_dir);
      return 1;
    }
  }
  // Fig. 5.2 and 5.3 look at the image centre, where u = v = 0: the camera
  // model plays no part, so one set of curves serves both.
  const std::vector<double> dh = {1, 2, 3, 5};
  std::vector<std::vector<ref::ErrorSample>> diagonal, front;
  for (double d : dh) {
    diagonal.push_back(ref::leg_height_errors(CameraKind::pinhole, ref::LegShift::right_front_down_left_rear_up, d, step));
    front.push_back(ref::leg_height_errors(CameraKind::pinhole, ref::LegShift::front_legs_down, d, step));
    if (ten_percent) {
      std::printf("legs off by %g mm: within 10%% up to %.0f mm (Fig. 5.2), %.0f mm (Fig. 5.3)\n", d,
                  ref::ten_percent_distance(diagonal.back()), ref::ten_percent_distance(front.back()));
    }
  }
  if (ten_percent) return 0;
  if (!write_csv(base + "fig5_2.csv", diagonal, dh) || !write_csv(base + "fig5_3.csv", front, dh)) {
    std::fprintf(stderr, "turf error-analysis: cannot write to %s\n", out_dir);
    return 1;
  }
  return 0;
}

}  // namespace cli
}  // namespace turf
