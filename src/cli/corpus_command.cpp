// turf corpus --seed S -o DIR [--clean] [--only SCENARIO] [--png]
// Renders the deterministic scenario corpus (src/sim/corpus.hpp) into DIR:
// NAME.pam and NAME.json per frame, and DIR/index.json listing them. The
// same seed gives the same bytes.
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/png_writer.hpp"
#include "sim/corpus.hpp"
#include "sim/frame_files.hpp"

namespace turf {
namespace cli {

int corpus_command(int argc, char** argv) {
  double seed = -1;
  std::string dir, only;
  bool clean = false, png = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seed" && i + 1 < argc && parse_number(argv[i + 1], &seed)) {
      ++i;
    } else if (a == "-o" && i + 1 < argc) {
      dir = argv[++i];
    } else if (a == "--only" && i + 1 < argc) {
      only = argv[++i];
    } else if (a == "--clean") {
      clean = true;
    } else if (a == "--png") {
      png = true;
    } else {
      std::fprintf(stderr, "usage: turf corpus --seed S -o DIR [--clean] [--only SCENARIO] [--png]\n");
      return 2;
    }
  }
  if (dir.empty() || seed < 0 || seed > 4294967295.0 || seed != static_cast<double>(static_cast<long long>(seed))) {
    std::fprintf(stderr, "usage: turf corpus --seed S -o DIR (S a whole number from 0 to 2^32 - 1)\n");
    return 2;
  }
  mkdir(dir.c_str(), 0777);
  const auto start = std::chrono::steady_clock::now();
  const sim::RenderSettings settings = clean ? sim::RenderSettings::clean() : sim::RenderSettings::thesis_conditions();
  sim::Json index = sim::Json::object();
  index.set("seed", sim::Json::number(seed));
  index.set("settings", settings.to_json());
  sim::Json list = sim::Json::array();
  int rendered = 0;
  for (const sim::CorpusFrame& f : sim::corpus_frames(static_cast<std::uint64_t>(seed), settings)) {
    if (!only.empty() && f.scenario != only) continue;
    Frame frame{};
    sim::Truth truth;
    std::string why;
    const std::string path = dir + "/" + f.name + ".pam";
    sim::Json side;
    if (sim::render(f.request, &frame, &truth, &why)) {
      side = sim::sidecar_json(f.request, truth);
      side.set("scenario", sim::Json::string(f.scenario));
      side.set("params", f.params);
    }
    if (!why.empty() || !sim::write_frame(path, frame, &why) || !sim::write_sidecar(sim::sidecar_path(path), side, &why) ||
        (png && !write_frame_png(dir + "/" + f.name + ".png", frame, 4, &why))) {
      std::fprintf(stderr, "turf corpus: %s: %s\n", f.name.c_str(), why.c_str());
      return 1;
    }
    list.push(sim::Json::object()
                  .set("name", sim::Json::string(f.name))
                  .set("scenario", sim::Json::string(f.scenario))
                  .set("params", f.params));
    ++rendered;
  }
  index.set("frames", std::move(list));
  std::string why;
  if (!sim::write_sidecar(dir + "/index.json", index, &why)) {
    std::fprintf(stderr, "turf corpus: %s\n", why.c_str());
    return 1;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "turf corpus: %d frames in %.1f s (%.1f ms per frame) -> %s\n", rendered, seconds,
               1000.0 * seconds / (rendered ? rendered : 1), dir.c_str());
  return 0;
}

}  // namespace cli
}  // namespace turf
