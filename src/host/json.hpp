// JSON for the host side (side files, corpus indexes, logs, every command's
// output) through nlohmann-json. Objects keep their members in insertion
// order (ordered_json), so what is written is deterministic byte for byte.
#ifndef TURF_HOST_JSON_HPP
#define TURF_HOST_JSON_HPP

#include <nlohmann/json.hpp>
#include <string>

namespace turf {
namespace host {

using Json = nlohmann::ordered_json;

// Parses one JSON value (RFC 8259) strictly: no comments, no trailing text,
// finite numbers only, at most kMaxJsonDepth levels of nesting, and no key
// twice in one object. On failure returns false, leaves *out alone and sets
// *error to "line L, column C: what".
constexpr int kMaxJsonDepth = 64;
bool parse_json(const std::string& text, Json* out, std::string* error);

// Compact text; a number in the shortest form that reads back as the same
// double, NaN and infinities as null (JSON has neither), bytes that are not
// UTF-8 replaced (a message may quote a file's name).
std::string dump_json(const Json& value);

// A member of an object, or nullptr (also when `value` is no object).
const Json* member(const Json& value, const char* key);
// The member as a finite number: false (and *out untouched) otherwise.
bool number_member(const Json& value, const char* key, double* out);

}  // namespace host
}  // namespace turf

#endif  // TURF_HOST_JSON_HPP
