#include "corpus_files.hpp"

#include "eval/corpus_index.hpp"
#include "host/frame_files.hpp"
#include "turf/names.hpp"

namespace turf {
namespace testing {

bool corpus_names(const std::string& dir, std::vector<std::string>* names, std::string* error) {
  eval::CorpusIndex index;
  eval::Failure f;
  if (!eval::read_corpus_index(dir, &index, &f)) {
    *error = f.error;
    return false;
  }
  names->clear();
  for (const eval::CorpusIndex::Entry& e : index.frames) names->push_back(e.name);
  return true;
}

bool load_corpus_file(const std::string& dir, const std::string& name, CorpusFile* out, std::string* error) {
  const std::string pam = dir + "/" + name + ".pam";
  if (!host::read_frame(pam, &out->frame, error)) return false;
  if (!host::read_sidecar(host::sidecar_path(pam), &out->reading, &out->side, error)) return false;
  out->name = name;
  const host::Json* scenario = host::member(out->side, "scenario");
  out->scenario = scenario != nullptr && scenario->is_string() ? scenario->get<std::string>() : "";
  const host::Json* camera = host::member(out->side, "camera");
  out->kind = CameraKind::pinhole;
  if (camera != nullptr && camera->is_string()) enum_from_name(camera->get<std::string>().c_str(), &out->kind);
  return true;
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
