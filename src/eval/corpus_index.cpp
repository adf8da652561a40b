#include "eval/corpus_index.hpp"

#include "host/files.hpp"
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

}  // namespace eval
}  // namespace turf
