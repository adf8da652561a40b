#include "sim/json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace turf {
namespace sim {

Json Json::boolean(bool b) {
  Json j;
  j.type_ = Type::boolean;
  j.boolean_ = b;
  return j;
}
Json Json::number(double v) {
  Json j;
  j.type_ = Type::number;
  j.number_ = v;
  return j;
}
Json Json::string(std::string s) {
  Json j;
  j.type_ = Type::string;
  j.string_ = std::move(s);
  return j;
}
Json Json::array() {
  Json j;
  j.type_ = Type::array;
  return j;
}
Json Json::object() {
  Json j;
  j.type_ = Type::object;
  return j;
}

const Json* Json::find(const std::string& key) const {
  for (const auto& m : members_) {
    if (m.first == key) return &m.second;
  }
  return nullptr;
}

Json& Json::push(Json v) {
  items_.push_back(std::move(v));
  return *this;
}

Json& Json::set(const std::string& key, Json v) {
  for (auto& m : members_) {
    if (m.first == key) {
      m.second = std::move(v);
      return *this;
    }
  }
  members_.emplace_back(key, std::move(v));
  return *this;
}

namespace {

void dump_string(const std::string& s, std::string* out) {
  *out += '"';
  for (char c : s) {
    switch (c) {
      case '"': *out += "\\\""; break;
      case '\\': *out += "\\\\"; break;
      case '\n': *out += "\\n"; break;
      case '\t': *out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          *out += buf;
        } else {
          *out += c;
        }
    }
  }
  *out += '"';
}

void dump_number(double v, std::string* out) {
  if (!std::isfinite(v)) {  // JSON has no inf/nan
    *out += "null";
    return;
  }
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {  // shortest that reads back exactly
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  *out += buf;
}

void dump_value(const Json& j, std::string* out) {
  switch (j.type()) {
    case Json::Type::null: *out += "null"; break;
    case Json::Type::boolean: *out += j.as_bool() ? "true" : "false"; break;
    case Json::Type::number: dump_number(j.as_number(), out); break;
    case Json::Type::string: dump_string(j.as_string(), out); break;
    case Json::Type::array: {
      *out += '[';
      for (std::size_t i = 0; i < j.items().size(); ++i) {
        if (i) *out += ',';
        dump_value(j.items()[i], out);
      }
      *out += ']';
      break;
    }
    case Json::Type::object: {
      *out += '{';
      for (std::size_t i = 0; i < j.members().size(); ++i) {
        if (i) *out += ',';
        dump_string(j.members()[i].first, out);
        *out += ':';
        dump_value(j.members()[i].second, out);
      }
      *out += '}';
      break;
    }
  }
}

struct Parser {
  const std::string& text;
  std::size_t pos = 0;
  std::string error;

  bool fail(const std::string& what) {
    if (error.empty()) {
      int line = 1, column = 1;
      for (std::size_t i = 0; i < pos && i < text.size(); ++i) {
        if (text[i] == '\n') {
          ++line;
          column = 1;
        } else {
          ++column;
        }
      }
      error = "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what;
    }
    return false;
  }
  void skip_space() {
    while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\n' || text[pos] == '\t' || text[pos] == '\r')) {
      ++pos;
    }
  }
  bool literal(const char* word) {
    std::size_t n = 0;
    while (word[n] != '\0') ++n;
    if (text.compare(pos, n, word) != 0) return false;
    pos += n;
    return true;
  }
  bool parse_string(std::string* out) {
    ++pos;  // opening quote
    while (pos < text.size() && text[pos] != '"') {
      char c = text[pos++];
      if (static_cast<unsigned char>(c) < 0x20) return fail("control character in a string");
      if (c == '\\') {
        if (pos >= text.size()) break;
        const char e = text[pos++];
        switch (e) {
          case '"': c = '"'; break;
          case '\\': c = '\\'; break;
          case '/': c = '/'; break;
          case 'n': c = '\n'; break;
          case 't': c = '\t'; break;
          case 'r': c = '\r'; break;
          case 'b': c = '\b'; break;
          case 'f': c = '\f'; break;
          case 'u': {
            if (pos + 4 > text.size()) return fail("short \\u escape");
            const unsigned long code = std::strtoul(text.substr(pos, 4).c_str(), nullptr, 16);
            pos += 4;
            if (code >= 0x80) return fail("only ASCII \\u escapes are supported");
            c = static_cast<char>(code);
            break;
          }
          default: return fail("bad escape in a string");
        }
      }
      *out += c;
    }
    if (pos >= text.size()) return fail("unterminated string");
    ++pos;  // closing quote
    return true;
  }
  bool parse_number(Json* out) {
    const std::size_t start = pos;
    if (text[pos] == '-') ++pos;
    while (pos < text.size() && ((text[pos] >= '0' && text[pos] <= '9') || text[pos] == '.' || text[pos] == 'e' ||
                                 text[pos] == 'E' || text[pos] == '+' || text[pos] == '-')) {
      ++pos;
    }
    const std::string s = text.substr(start, pos - start);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v)) {
      pos = start;
      return fail("bad number");
    }
    *out = Json::number(v);
    return true;
  }
  bool parse_value(Json* out, int depth) {
    if (depth > 64) return fail("nesting too deep");
    skip_space();
    if (pos >= text.size()) return fail("unexpected end of the text");
    const char c = text[pos];
    if (c == '{') {
      ++pos;
      *out = Json::object();
      skip_space();
      if (pos < text.size() && text[pos] == '}') {
        ++pos;
        return true;
      }
      for (;;) {
        skip_space();
        if (pos >= text.size() || text[pos] != '"') return fail("expected a key in quotes");
        std::string key;
        if (!parse_string(&key)) return false;
        if (out->find(key) != nullptr) return fail("duplicate key \"" + key + "\"");
        skip_space();
        if (pos >= text.size() || text[pos] != ':') return fail("expected ':'");
        ++pos;
        Json v;
        if (!parse_value(&v, depth + 1)) return false;
        out->set(key, std::move(v));
        skip_space();
        if (pos < text.size() && text[pos] == ',') {
          ++pos;
          continue;
        }
        if (pos < text.size() && text[pos] == '}') {
          ++pos;
          return true;
        }
        return fail("expected ',' or '}'");
      }
    }
    if (c == '[') {
      ++pos;
      *out = Json::array();
      skip_space();
      if (pos < text.size() && text[pos] == ']') {
        ++pos;
        return true;
      }
      for (;;) {
        Json v;
        if (!parse_value(&v, depth + 1)) return false;
        out->push(std::move(v));
        skip_space();
        if (pos < text.size() && text[pos] == ',') {
          ++pos;
          continue;
        }
        if (pos < text.size() && text[pos] == ']') {
          ++pos;
          return true;
        }
        return fail("expected ',' or ']'");
      }
    }
    if (c == '"') {
      std::string s;
      if (!parse_string(&s)) return false;
      *out = Json::string(std::move(s));
      return true;
    }
    if (c == '-' || (c >= '0' && c <= '9')) return parse_number(out);
    if (literal("true")) {
      *out = Json::boolean(true);
      return true;
    }
    if (literal("false")) {
      *out = Json::boolean(false);
      return true;
    }
    if (literal("null")) {
      *out = Json();
      return true;
    }
    return fail("unexpected character");
  }
};

}  // namespace

std::string Json::dump() const {
  std::string out;
  dump_value(*this, &out);
  return out;
}

bool parse_json(const std::string& text, Json* out, std::string* error) {
  Parser p{text, 0, {}};
  Json v;
  if (!p.parse_value(&v, 0)) {
    *error = p.error;
    return false;
  }
  p.skip_space();
  if (p.pos != text.size()) {
    p.fail("text after the JSON value");
    *error = p.error;
    return false;
  }
  *out = std::move(v);
  return true;
}

}  // namespace sim
}  // namespace turf
