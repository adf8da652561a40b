// What every `turf` subcommand shares: its options through CLI11, its
// results as JSON on stdout, its failures as {"status","error"} with exit
// status 1 (2 for bad usage), and the enums' names from the core's tables.
#ifndef TURF_CLI_COMMAND_HPP
#define TURF_CLI_COMMAND_HPP

#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>

#include "eval/failure.hpp"
#include "host/json.hpp"
#include "turf/names.hpp"

namespace turf {
namespace cli {

using host::Json;

// A subcommand registers its options and its action on `app`; the action
// sets *exit_status. `turf help` lists the commands by their summaries.
struct Command {
  const char* name;
  const char* summary;
  void (*add)(CLI::App* app, int* exit_status);
};
extern const Command kCommands[];
extern const std::size_t kCommandCount;

// Prints {"status","error"} (one line on stdout) and returns the exit status.
int fail(const eval::Failure& f);
int fail(const std::string& status, const std::string& error, bool usage = false);
int fail(Status status, const std::string& error, bool usage = false);
// One JSON value, one line on stdout; returns 0.
int print_json(const Json& value);

// The usage line of a (sub)command, from its options: "usage: turf NAME ARGS [--option VALUE]...".
std::string usage_line(const CLI::App& app);
// Text wrapped at `width` columns (CLI11 prints descriptions as they are).
std::string wrap(const std::string& text, std::size_t width = 78);
// The help: usage_line() for the usage, option descriptions wrapped.
class UsageFormatter : public CLI::Formatter {
 public:
  std::string make_usage(const CLI::App* app, std::string name) const override;
  std::string make_option_desc(const CLI::Option* option) const override;
};

// An option whose value is one of an enum's names, from its table
// (turf/names.hpp for the core's enums).
template <typename Enum, std::size_t N>
CLI::Option* add_choice(CLI::App* app, const std::string& flag, Enum* value, const EnumName<Enum> (&names)[N],
                        const std::string& help) {
  std::string choices;
  for (const EnumName<Enum>& e : names) choices += (choices.empty() ? "" : "|") + std::string(e.name);
  CLI::Option* o = app->add_option_function<std::string>(
      flag, [value, &names](const std::string& s) { value_in(names, s.c_str(), value); }, help);
  o->type_name(choices);
  o->check(CLI::Validator(
      [&names, choices](std::string& s) {
        Enum probe{};
        return value_in(names, s.c_str(), &probe) ? std::string() : "must be " + choices;
      },
      ""));
  return o;
}

}  // namespace cli
}  // namespace turf

#endif  // TURF_CLI_COMMAND_HPP
