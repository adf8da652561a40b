// turf error-analysis (--out-dir DIR | --ten-percent) [--step DEG]: the
// thesis's error analysis (sec. 5.2) on the reference geometry, for both
// camera models: CSV files for Fig. 5.1-5.3 (docs/geometry.md plots them), or
// the distance up to which a one-pixel error stays within 10%.
#include <cstdio>
#include <vector>

#include "cli/command.hpp"
#include "eval/error_analysis.hpp"

namespace turf {
namespace cli {

namespace {

struct ErrorAnalysisOptions {
  std::string out_dir;
  bool ten_percent = false;
  double step = 0.1;
};

bool write_csv(const std::string& path, const std::vector<std::vector<eval::ErrorSample>>& series,
               const std::vector<double>& dh) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  // One block per series, separated by two blank lines (gnuplot's `index`).
  for (std::size_t i = 0; i < series.size(); ++i) {
    std::fprintf(f, "# dh_mm=%g\ntilt_deg,distance_mm,error_mm\n", dh[i]);
    for (const eval::ErrorSample& s : series[i]) {
      std::fprintf(f, "%.2f,%.3f,%.4f\n", s.tilt_deg, s.distance_mm, s.error_mm);
    }
    std::fprintf(f, "\n\n");
  }
  return std::fclose(f) == 0;
}

int cannot_write(const std::string& dir) {
  std::fprintf(stderr, "turf error-analysis: cannot write to %s\n", dir.c_str());
  return 1;
}

int run(const ErrorAnalysisOptions& o) {
  const std::string base = o.out_dir.empty() ? "" : o.out_dir + "/";
  for (CameraKind kind : {CameraKind::pinhole, CameraKind::thesis}) {
    const std::vector<eval::ErrorSample> pixel = eval::pixel_shift_errors(kind, o.step);
    if (o.ten_percent) {
      std::printf("%-8s one-pixel error within 10%% of the distance up to %.0f mm\n", enum_name(kind),
                  eval::ten_percent_distance(pixel));
    } else if (!write_csv(base + "fig5_1_" + enum_name(kind) + ".csv", {pixel}, {0})) {
      return cannot_write(o.out_dir);
    }
  }
  // Fig. 5.2 and 5.3 look at the image centre, where u = v = 0: the camera
  // model plays no part, so one set of curves serves both.
  const std::vector<double> dh = {1, 2, 3, 5};
  std::vector<std::vector<eval::ErrorSample>> diagonal, front;
  for (double d : dh) {
    diagonal.push_back(
        eval::leg_height_errors(CameraKind::pinhole, eval::LegShift::right_front_down_left_rear_up, d, o.step));
    front.push_back(eval::leg_height_errors(CameraKind::pinhole, eval::LegShift::front_legs_down, d, o.step));
    if (o.ten_percent) {
      std::printf("legs off by %g mm: within 10%% up to %.0f mm (Fig. 5.2), %.0f mm (Fig. 5.3)\n", d,
                  eval::ten_percent_distance(diagonal.back()), eval::ten_percent_distance(front.back()));
    }
  }
  if (o.ten_percent) return 0;
  if (!write_csv(base + "fig5_2.csv", diagonal, dh) || !write_csv(base + "fig5_3.csv", front, dh)) {
    return cannot_write(o.out_dir);
  }
  return 0;
}

}  // namespace

void add_error_analysis_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<ErrorAnalysisOptions>();
  app->description(wrap(
      "turf error-analysis: the thesis's error analysis (sec. 5.2, Fig. 5.1-5.3) on the reference geometry, for "
      "both camera models."));
  CLI::Option* dir = app->add_option("--out-dir", o->out_dir, "write the figures' CSV files here")->type_name("DIR");
  CLI::Option* ten = app->add_flag("--ten-percent", o->ten_percent,
                                   "print the distances up to which the errors stay within 10%");
  dir->excludes(ten);
  app->add_option("--step", o->step, "the tilt step")->type_name("DEG")->check(CLI::Range(0.01, 10.0));
  app->callback([o, exit_status, app] {
    *exit_status = o->out_dir.empty() == !o->ten_percent
                       ? fail(Status::invalid_argument, "give --out-dir DIR or --ten-percent; " + usage_line(*app), true)
                       : run(*o);
  });
}

}  // namespace cli
}  // namespace turf
