// A rendered corpus's index (DIR/index.json of `turf corpus`; docs/formats.md)
// and its frames as the corpus experiments read them.
#ifndef TURF_EVAL_CORPUS_INDEX_HPP
#define TURF_EVAL_CORPUS_INDEX_HPP

#include <functional>
#include <string>
#include <vector>

#include "eval/failure.hpp"
#include "eval/frame_input.hpp"
#include "host/json.hpp"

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

// One frame of a corpus: its name and frame file, the frame with its camera
// state (load_frame from the side file: the reading, or truth.camera), and
// the side file (its truth).
struct CorpusFrame {
  const std::string& name;
  const std::string& pam;
  const FrameWithCamera& input;
  const host::Json& side;
};
using CorpusFrameView = std::function<bool(const CorpusFrame& frame, Failure* f)>;

// Reads DIR/index.json (*clean: whether the corpus is clean), then each
// frame of `scenario` (every frame when it is empty) in the index's order,
// and calls view on it; stops at the first false. Failures: the corpus's,
// no_frames, a frame's (load_frame), bad_side_file, the view's.
bool for_each_corpus_frame(const std::string& dir, const std::string& scenario, CameraSource source, bool* clean,
                           const CorpusFrameView& view, Failure* f);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_CORPUS_INDEX_HPP
