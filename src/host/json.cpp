#include "host/json.hpp"

#include <cmath>
#include <cstddef>
#include <iterator>
#include <set>
#include <utility>
#include <vector>

namespace turf {
namespace host {

namespace {

// The parser's input, counting how far it has read: where a refusal of the
// callback (which knows no position) happened.
struct CountingIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  const char* at;
  const char** furthest;

  reference operator*() const { return *at; }
  CountingIterator& operator++() {
    ++at;
    if (at > *furthest) *furthest = at;
    return *this;
  }
  bool operator==(const CountingIterator& o) const { return at == o.at; }
  bool operator!=(const CountingIterator& o) const { return at != o.at; }
};

struct Refused {
  std::string what;
};

// "line L, column C" of the byte offset `at` (both from 1; C counts bytes).
std::string position(const std::string& text, std::size_t at) {
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, line_start = i + 1;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(at - line_start + 1);
}

// nlohmann's message without its "[json.exception...] parse error at " prefix.
std::string parse_message(const std::string& what, const std::string& text, std::size_t at) {
  const std::size_t line = what.find("line ");
  if (line != std::string::npos) return what.substr(line);
  const std::size_t bracket = what.find("] ");
  return position(text, at) + ": " + (bracket == std::string::npos ? what : what.substr(bracket + 2));
}

}  // namespace

bool parse_json(const std::string& text, Json* out, std::string* error) {
  const char* begin = text.data();
  const char* furthest = begin;
  std::vector<std::set<std::string>> keys;  // of each object being read
  const Json::parser_callback_t refuse_duplicates = [&](int depth, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        if (depth >= kMaxJsonDepth) throw Refused{"nesting too deep"};
        if (event == Json::parse_event_t::object_start) keys.emplace_back();
        break;
      case Json::parse_event_t::object_end: keys.pop_back(); break;
      case Json::parse_event_t::key:
        if (!keys.back().insert(parsed.get<std::string>()).second) {
          throw Refused{"duplicate key \"" + parsed.get<std::string>() + "\""};
        }
        break;
      default: break;
    }
    return true;
  };
  try {
    Json value = Json::parse(CountingIterator{begin, &furthest}, CountingIterator{begin + text.size(), &furthest},
                             refuse_duplicates);
    *out = std::move(value);
    return true;
  } catch (const Refused& r) {
    *error = position(text, static_cast<std::size_t>(furthest - begin)) + ": " + r.what;
  } catch (const Json::exception& e) {
    *error = parse_message(e.what(), text, static_cast<std::size_t>(furthest - begin));
  }
  return false;
}

std::string dump_json(const Json& value) { return value.dump(-1, ' ', false, Json::error_handler_t::replace); }

const Json* member(const Json& value, const char* key) {
  if (!value.is_object()) return nullptr;
  const auto it = value.find(key);
  return it == value.end() ? nullptr : &*it;
}

bool number_member(const Json& value, const char* key, double* out) {
  const Json* m = member(value, key);
  if (m == nullptr || !m->is_number()) return false;
  const double v = m->get<double>();
  if (!std::isfinite(v)) return false;
  *out = v;
  return true;
}

}  // namespace host
}  // namespace turf
