// A rendered corpus's index (DIR/index.json of `turf corpus`; docs/formats.md).
#ifndef TURF_EVAL_CORPUS_INDEX_HPP
#define TURF_EVAL_CORPUS_INDEX_HPP

#include <string>
#include <vector>

#include "eval/failure.hpp"

namespace turf {
namespace eval {

struct CorpusIndex {
  std::string dir;
  bool clean = false;  // rendered without noise (settings.y_noise 0)
  struct Entry {
    std::string name, scenario;
  };
  std::vector<Entry> frames;  // those with a name and a scenario
  // The names of the scenario's frames, in the index's order.
  std::vector<std::string> names_of(const std::string& scenario) const;
  // DIR/NAME.pam
  std::string pam_path(const std::string& name) const { return dir + "/" + name + ".pam"; }
};

// Failures: cannot_read, bad_index.
bool read_corpus_index(const std::string& dir, CorpusIndex* out, Failure* f);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_CORPUS_INDEX_HPP
