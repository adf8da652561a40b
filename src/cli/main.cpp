// turf: the command-line tool. `turf help` lists the subcommands, `turf
// COMMAND --help` describes one.
#include <cstdio>
#include <cstring>
#include <memory>

#include "cli/command.hpp"

namespace {

using turf::cli::kCommandCount;
using turf::cli::kCommands;

int usage(std::FILE* out) {
  std::fprintf(out, "usage: turf COMMAND [ARGS]   (turf COMMAND --help)\n\ncommands:\n");
  for (std::size_t i = 0; i < kCommandCount; ++i) std::fprintf(out, "  %-18s %s\n", kCommands[i].name, kCommands[i].summary);
  return out == stdout ? 0 : 2;
}

bool known(const char* name) {
  for (std::size_t i = 0; i < kCommandCount; ++i) {
    if (std::strcmp(name, kCommands[i].name) == 0) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(stderr);
  if (std::strcmp(argv[1], "help") == 0 || std::strcmp(argv[1], "--help") == 0) return usage(stdout);
  if (!known(argv[1])) {
    std::fprintf(stderr, "turf: unknown command '%s'\n", argv[1]);
    return usage(stderr);
  }
  CLI::App app("turf", "turf");
  app.formatter(std::make_shared<turf::cli::UsageFormatter>());
  app.require_subcommand(1);
  int exit_status = 0;
  for (std::size_t i = 0; i < kCommandCount; ++i) {
    kCommands[i].add(app.add_subcommand(kCommands[i].name, kCommands[i].summary), &exit_status);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    const CLI::App* command = &app;  // the deepest command given, for its usage line
    while (!command->get_subcommands().empty()) command = command->get_subcommands().front();
    return turf::cli::fail(turf::Status::invalid_argument,
                           std::string(e.what()) + "; " + turf::cli::usage_line(*command), true);
  }
  return exit_status;
}
