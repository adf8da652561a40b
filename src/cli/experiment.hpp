// Pieces shared by the corpus experiments (`turf lines-experiment`,
// `turf robots-experiment`): sample statistics, numbers for tables, CSV and
// JSON, whole-file I/O, a corpus's index and a frame's actual camera state.
#ifndef TURF_CLI_EXPERIMENT_HPP
#define TURF_CLI_EXPERIMENT_HPP

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "sim/json.hpp"

namespace turf {
namespace cli {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A sample; NaN where a statistic is undefined (mean of none, sd of one).
struct Stat {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  int n() const { return static_cast<int>(v.size()); }
  double mean() const;
  double sd() const;   // sample standard deviation (n - 1)
  double rms() const;
};

// A number for JSON, rounded to 1e-4; null when not finite.
sim::Json num(double x);
// {"n","mean","sd"}.
sim::Json stat_json(const Stat& s);
// x with `decimals` decimals, "-" when not finite, no "-0".
std::string fmt(double x, int decimals);
// 100 a / b with `decimals` decimals and "%", "-" when b is 0.
std::string percent(int a, int b, int decimals = 0);

// The whole file as text / text as the whole file; false with a message.
bool read_text(const std::string& path, std::string* out, std::string* error);
bool write_file(const std::string& path, const std::string& text, std::string* error);

// An experiment's outputs: the CSV to `csv_path` (when not empty), then the
// markdown or the JSON to stdout. Returns the command's exit status.
int emit_results(const std::string& csv_path, const std::string& csv_text, bool markdown, const std::string& md,
                 const sim::Json& json);

// DIR/index.json of `turf corpus`: its frames array in *index, and whether
// the corpus is the clean one (settings.y_noise 0). On failure: a status name
// (cannot_read, bad_index) and a message.
bool read_corpus_index(const std::string& dir, sim::Json* index, bool* clean, std::string* status,
                       std::string* error);

// The actual camera state a frame was rendered with (its side file's
// truth.camera), as camera options: a diagnostic that takes the camera
// state's errors (encoder noise, legs off the posture table) out.
bool actual_camera(const std::string& pam, CameraOptions* o, std::string* error);

}  // namespace cli
}  // namespace turf

#endif  // TURF_CLI_EXPERIMENT_HPP
