#include "cli/command.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace turf {
namespace cli {

int fail(const std::string& status, const std::string& error, bool usage) {
  print_json(Json{{"status", status}, {"error", error}});
  return usage ? 2 : 1;
}

int fail(Status status, const std::string& error, bool usage) { return fail(status_name(status), error, usage); }

int fail(const eval::Failure& f) { return fail(f.status, f.error, f.usage); }

int print_json(const Json& value) {
  std::printf("%s\n", host::dump_json(value).c_str());
  return 0;
}

std::string usage_line(const CLI::App& app) {
  std::string name = app.get_name();
  for (const CLI::App* p = app.get_parent(); p != nullptr; p = p->get_parent()) name = p->get_name() + " " + name;
  std::string out = "usage: " + name;
  for (const CLI::Option* o : app.get_options([](const CLI::Option* o) { return o->get_positional(); })) {
    out += " " + o->get_name();
  }
  std::string subcommands;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    subcommands += (subcommands.empty() ? "" : "|") + sub->get_name();
  }
  if (!subcommands.empty()) out += " " + subcommands;
  std::vector<const CLI::Option*> options = app.get_options([](const CLI::Option* o) { return o->nonpositional(); });
  if (app.get_fallthrough() && app.get_parent() != nullptr) {  // the parent's options are this one's too
    for (const CLI::Option* o : app.get_parent()->get_options([](const CLI::Option* o) { return o->nonpositional(); })) {
      options.push_back(o);
    }
  }
  for (const CLI::Option* o : options) {
    const std::string flag = o->get_name();
    if (flag == "--help") continue;
    const std::string type = o->get_type_name().substr(0, o->get_type_name().find(':'));  // no validator's text
    std::string text = flag + (type.empty() ? "" : " " + type);
    if (o->get_items_expected_max() > 1000) text += "...";  // repeatable
    out += " " + (o->get_required() ? text : "[" + text + "]");
  }
  return out;
}

std::string wrap(const std::string& text, std::size_t width) {
  std::string out, line;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find(' ', at), text.size());
    const std::string word = text.substr(at, end - at);
    if (!line.empty() && line.size() + 1 + word.size() > width) out += line + "\n", line.clear();
    line += (line.empty() ? "" : " ") + word;
    at = end + 1;
  }
  return out + line;
}

// The help's usage line is usage_line().
std::string UsageFormatter::make_usage(const CLI::App* app, std::string) const { return usage_line(*app) + "\n"; }

std::string UsageFormatter::make_option_desc(const CLI::Option* option) const {
  return wrap(option->get_description(), 78 - get_column_width());
}

}  // namespace cli
}  // namespace turf
