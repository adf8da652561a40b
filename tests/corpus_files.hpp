// The rendered corpus as files (tests only): `make test` renders it with
// `turf corpus --seed 1 -o build/corpus` before the suites run, so the same
// frames reach the host and the qemu runs (whose libm may round a double
// differently and so render other bytes).
#ifndef TURF_TESTS_CORPUS_FILES_HPP
#define TURF_TESTS_CORPUS_FILES_HPP

#include <string>
#include <vector>

#include "host/camera_state.hpp"
#include "host/json.hpp"
#include "turf/camera.hpp"
#include "turf/frame.hpp"

namespace turf {
namespace testing {

constexpr const char* kCorpusDir = "build/corpus";

struct CorpusFile {
  std::string name, scenario;
  Frame frame;
  host::CameraState reading;  // the side file's camera state (the robot's reading)
  CameraKind kind;
  host::Json side;            // the whole side file (truth, params)
};

// The frames of DIR/index.json, in its order; false with a message when the
// corpus is missing (run `make corpus`).
bool corpus_names(const std::string& dir, std::vector<std::string>* names, std::string* error);
bool load_corpus_file(const std::string& dir, const std::string& name, CorpusFile* out, std::string* error);

// Every `stride`-th frame under qemu (where a full pass is slow), every frame on the host.
int corpus_stride();

}  // namespace testing
}  // namespace turf

#endif  // TURF_TESTS_CORPUS_FILES_HPP
