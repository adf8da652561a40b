#include "eval/corpus_index.hpp"

#include <memory>

#include "host/files.hpp"
#include "host/frame_files.hpp"
#include "host/json.hpp"

namespace turf {
namespace eval {

using host::Json;

std::vector<std::string> CorpusIndex::names_of(const std::string& scenario) const {
  std::vector<std::string> out;
  for (const Entry& e : frames) {
    if (e.scenario == scenario) out.push_back(e.name);
  }
  return out;
}

bool read_corpus_index(const std::string& dir, CorpusIndex* out, Failure* f) {
  std::string text, why;
  const std::string path = dir + "/index.json";
  if (!host::read_file(path, &text, &why)) return fail(f, "cannot_read", why + " (make corpus renders it)");
  Json index;
  if (!host::parse_json(text, &index, &why)) return fail(f, "bad_index", path + ": " + why);
  const Json* list = host::member(index, "frames");
  if (list == nullptr || !list->is_array()) return fail(f, "bad_index", path + ": no frames");
  CorpusIndex c;
  c.dir = dir;
  const Json* settings = host::member(index, "settings");
  double y_noise = -1;
  c.clean = settings != nullptr && host::number_member(*settings, "y_noise", &y_noise) && y_noise == 0;
  for (const Json& e : *list) {
    const Json* name = host::member(e, "name");
    const Json* scenario = host::member(e, "scenario");
    if (name != nullptr && name->is_string() && scenario != nullptr && scenario->is_string()) {
      c.frames.push_back(CorpusIndex::Entry{name->get<std::string>(), scenario->get<std::string>()});
    }
  }
  *out = std::move(c);
  return true;
}

bool for_each_corpus_frame(const std::string& dir, const std::string& scenario, CameraSource source, bool* clean,
                           const CorpusFrameView& view, Failure* f) {
  CorpusIndex index;
  if (!read_corpus_index(dir, &index, f)) return false;
  *clean = index.clean;
  std::vector<std::string> names;
  if (scenario.empty()) {
    for (const CorpusIndex::Entry& e : index.frames) names.push_back(e.name);
  } else {
    names = index.names_of(scenario);
  }
  if (names.empty()) {
    return fail(f, "no_frames", dir + ": no frames" + (scenario.empty() ? "" : " of scenario " + scenario));
  }
  const auto input = std::make_unique<FrameWithCamera>();
  for (const std::string& name : names) {
    const std::string pam = index.pam_path(name);
    if (!load_frame(pam, CameraOptions{}, source, input.get(), f)) return false;
    host::CameraState state;
    Json side;
    std::string why;
    if (!host::read_sidecar(host::sidecar_path(pam), &state, &side, &why)) return fail(f, "bad_side_file", why);
    if (!view(CorpusFrame{name, pam, *input, side}, f)) return false;
  }
  return true;
}

}  // namespace eval
}  // namespace turf
