// turf corpus --seed S -o DIR [--clean] [--only SCENARIO] [--png] [--jobs N]:
// renders the deterministic scenario corpus (src/sim/corpus.hpp) into DIR:
// NAME.pam and NAME.json per frame, and DIR/index.json listing them. The same
// seed gives the same bytes, whatever the number of jobs.
#include <chrono>
#include <cstdio>

#include "cli/command.hpp"
#include "eval/parallel.hpp"
#include "host/files.hpp"
#include "host/frame_files.hpp"
#include "host/png.hpp"
#include "sim/corpus.hpp"
#include "sim/side_file.hpp"

namespace turf {
namespace cli {

namespace {

struct CorpusOptions {
  std::uint64_t seed = 0;
  std::string dir, only;
  bool clean = false, png = false;
  int jobs = eval::available_cores();
};

// One frame's files; "" or what went wrong.
std::string render_frame(const sim::CorpusFrame& f, const CorpusOptions& o) {
  Frame frame{};
  sim::Truth truth;
  std::string why;
  const std::string path = o.dir + "/" + f.name + ".pam";
  if (!sim::render(f.request, &frame, &truth, &why)) return why;
  Json side = sim::sidecar_json(f.request, truth);
  side["scenario"] = f.scenario;
  side["params"] = f.params;
  if (!host::write_frame(path, frame, &why) || !host::write_sidecar(host::sidecar_path(path), side, &why) ||
      (o.png && !host::write_frame_png(o.dir + "/" + f.name + ".png", frame, 4, &why))) {
    return why;
  }
  return "";
}

int run(const CorpusOptions& o) {
  std::string why;
  if (!host::make_dir(o.dir, &why)) {
    std::fprintf(stderr, "turf corpus: %s\n", why.c_str());
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  const sim::RenderSettings settings = o.clean ? sim::RenderSettings::clean() : sim::RenderSettings::thesis_conditions();
  std::vector<sim::CorpusFrame> frames;
  for (sim::CorpusFrame& f : sim::corpus_frames(o.seed, settings)) {
    if (o.only.empty() || f.scenario == o.only) frames.push_back(std::move(f));
  }
  std::vector<std::string> errors(frames.size());
  const int n = static_cast<int>(frames.size());
  eval::run_parallel(n, o.jobs, [&](int i) { errors[static_cast<std::size_t>(i)] = render_frame(frames[static_cast<std::size_t>(i)], o); });
  Json list = Json::array();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!errors[i].empty()) {
      std::fprintf(stderr, "turf corpus: %s: %s\n", frames[i].name.c_str(), errors[i].c_str());
      return 1;
    }
    list.push_back(Json{{"name", frames[i].name}, {"scenario", frames[i].scenario}, {"params", frames[i].params}});
  }
  const Json index = {{"seed", o.seed}, {"settings", sim::settings_json(settings)}, {"frames", std::move(list)}};
  if (!host::write_sidecar(o.dir + "/index.json", index, &why)) {
    std::fprintf(stderr, "turf corpus: %s\n", why.c_str());
    return 1;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "turf corpus: %d frames in %.1f s (%.1f ms per frame, %d jobs) -> %s\n", n, seconds,
               1000.0 * seconds / (n ? n : 1), o.jobs, o.dir.c_str());
  return 0;
}

}  // namespace

void add_corpus_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<CorpusOptions>();
  app->description(wrap(
      "turf corpus: the deterministic scenario corpus (docs/synthetic_camera.md): NAME.pam and NAME.json per "
      "frame and DIR/index.json listing them; the same seed gives the same bytes."));
  app->add_option("--seed", o->seed, "the corpus's seed")->type_name("S")->required()->check(CLI::Range(0.0, 4294967295.0));
  app->add_option("-o", o->dir, "the directory (made when missing)")->type_name("DIR")->required();
  app->add_flag("--clean", o->clean, "no noise, no CDT errors, exact legs and angles");
  app->add_option("--only", o->only, "only this scenario's frames")->type_name("SCENARIO");
  app->add_flag("--png", o->png, "a picture of every frame");
  app->add_option("--jobs", o->jobs, "frames rendered at once (default: one a core)")->type_name("N")->check(CLI::Range(1, 256));
  app->callback([o, exit_status] { *exit_status = run(*o); });
}

}  // namespace cli
}  // namespace turf
