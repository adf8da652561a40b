#include "corpus_files.hpp"

#include <cmath>
#include <cstdio>

#include "sim/frame_files.hpp"

namespace turf {
namespace testing {

bool corpus_names(const std::string& dir, std::vector<std::string>* names, std::string* error) {
  sim::Json index;
  std::string text;
  // index.json has no camera state: parse it as plain JSON.
  std::FILE* f = std::fopen((dir + "/index.json").c_str(), "rb");
  if (f == nullptr) {
    *error = dir + "/index.json: cannot open (make corpus renders it)";
    return false;
  }
  char buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  std::fclose(f);
  if (!sim::parse_json(text, &index, error)) return false;
  const sim::Json* frames = index.find("frames");
  if (frames == nullptr || frames->type() != sim::Json::Type::array) {
    *error = dir + "/index.json: no frames";
    return false;
  }
  names->clear();
  for (const sim::Json& e : frames->items()) names->push_back(e.find("name")->as_string());
  return true;
}

bool load_corpus_file(const std::string& dir, const std::string& name, CorpusFile* out, std::string* error) {
  const std::string pam = dir + "/" + name + ".pam";
  if (!sim::read_frame(pam, &out->frame, error)) return false;
  if (!sim::read_sidecar(sim::sidecar_path(pam), &out->reading, &out->side, error)) return false;
  out->name = name;
  const sim::Json* scenario = out->side.find("scenario");
  out->scenario = scenario != nullptr ? scenario->as_string() : "";
  const sim::Json* camera = out->side.find("camera");
  out->kind = camera != nullptr && camera->as_string() == "thesis" ? CameraKind::thesis : CameraKind::pinhole;
  return true;
}

HeadAngles reading_head(const sim::CameraState& s) {
  const auto q16 = [](double deg) { return static_cast<std::int32_t>(std::floor(deg * 65536.0 + 0.5)); };
  return head_angles_from_deg_q16(q16(s.tilt_deg), q16(s.pan_deg), q16(s.roll_deg));
}

LegHeights reading_legs(const sim::CameraState& s) {
  const auto q4 = [](double mm) { return static_cast<mm_q4>(std::floor(mm * kMmOne + 0.5)); };
  return LegHeights{q4(s.legs_mm[0]), q4(s.legs_mm[1]), q4(s.legs_mm[2])};
}

int corpus_stride() {
#if defined(__mips__)
  return 10;
#else
  return 1;
#endif
}

}  // namespace testing
}  // namespace turf
