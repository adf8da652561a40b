// Shared pieces of the corpus experiments (experiment.hpp).
#include "cli/experiment.hpp"

#include <cstdio>

#include "sim/frame_files.hpp"

namespace turf {
namespace cli {

using sim::Json;

double Stat::mean() const {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? kNaN : s / static_cast<double>(v.size());
}

double Stat::sd() const {
  if (v.size() < 2) return kNaN;
  const double m = mean();
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double Stat::rms() const {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? kNaN : std::sqrt(s / static_cast<double>(v.size()));
}

Json num(double x) { return std::isfinite(x) ? Json::number(std::round(x * 1e4) / 1e4) : Json(); }

Json stat_json(const Stat& s) {
  return Json::object().set("n", Json::number(s.n())).set("mean", num(s.mean())).set("sd", num(s.sd()));
}

std::string fmt(double x, int decimals) {
  if (!std::isfinite(x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  std::string s = buf;
  if (s == "-0" || s.compare(0, 3, "-0.") == 0) {
    bool zero = true;
    for (char c : s) zero = zero && (c == '-' || c == '0' || c == '.');
    if (zero) s = s.substr(1);
  }
  return s;
}

std::string percent(int a, int b, int decimals) {
  return b == 0 ? "-" : fmt(100.0 * a / b, decimals) + "%";
}

bool read_text(const std::string& path, std::string* out, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    *error = path + ": cannot open";
    return false;
  }
  char buf[65536];
  out->clear();
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) out->append(buf, n);
  std::fclose(f);
  return true;
}

bool write_file(const std::string& path, const std::string& text, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr || std::fwrite(text.data(), 1, text.size(), f) != text.size()) {
    if (f != nullptr) std::fclose(f);
    *error = path + ": cannot write";
    return false;
  }
  if (std::fclose(f) != 0) {
    *error = path + ": cannot write";
    return false;
  }
  return true;
}

int emit_results(const std::string& csv_path, const std::string& csv_text, bool markdown, const std::string& md,
                 const sim::Json& json) {
  std::string why;
  if (!csv_path.empty() && !write_file(csv_path, csv_text, &why)) return fail("cannot_write", why);
  if (markdown) {
    std::fputs(md.c_str(), stdout);
  } else {
    std::printf("%s\n", json.dump().c_str());
  }
  return 0;
}

bool read_corpus_index(const std::string& dir, Json* index, bool* clean, std::string* status, std::string* error) {
  std::string text;
  if (!read_text(dir + "/index.json", &text, error)) {
    *status = "cannot_read";
    *error += " (make corpus renders it)";
    return false;
  }
  if (!sim::parse_json(text, index, error)) {
    *status = "bad_index";
    *error = dir + "/index.json: " + *error;
    return false;
  }
  const Json* list = index->find("frames");
  if (list == nullptr || list->type() != Json::Type::array) {
    *status = "bad_index";
    *error = dir + "/index.json: no frames";
    return false;
  }
  const Json* settings = index->find("settings");
  const Json* y_noise = settings != nullptr ? settings->find("y_noise") : nullptr;
  *clean = y_noise != nullptr && y_noise->is_number() && y_noise->as_number() == 0;
  return true;
}

bool actual_camera(const std::string& pam, CameraOptions* o, std::string* error) {
  sim::CameraState state;
  Json side;
  if (!sim::read_sidecar(sim::sidecar_path(pam), &state, &side, error)) return false;
  const Json* truth = side.find("truth");
  const Json* cam = truth != nullptr ? truth->find("camera") : nullptr;
  const Json* model = side.find("camera");
  if (cam == nullptr || cam->find("tilt_deg") == nullptr || cam->find("pan_deg") == nullptr ||
      cam->find("roll_deg") == nullptr || cam->find("legs_mm") == nullptr || cam->find("legs_mm")->items().size() != 3) {
    *error = pam + ": side file without truth.camera";
    return false;
  }
  o->tilt = cam->find("tilt_deg")->as_number();
  o->pan = cam->find("pan_deg")->as_number();
  o->roll = cam->find("roll_deg")->as_number();
  for (std::size_t k = 0; k < 3; ++k) o->legs_mm[k] = cam->find("legs_mm")->items()[k].as_number();
  o->have_tilt = o->have_pan = o->have_roll = o->have_legs = true;
  if (model != nullptr && model->type() == Json::Type::string) {
    o->kind = model->as_string() == "thesis" ? CameraKind::thesis : CameraKind::pinhole;
    o->have_kind = true;
  }
  return true;
}

}  // namespace cli
}  // namespace turf
