// A small strict JSON reader and writer for the frame side files (host only).
// Objects keep their keys in insertion order, so written files are
// deterministic byte for byte.
#ifndef TURF_SIM_JSON_HPP
#define TURF_SIM_JSON_HPP

#include <string>
#include <utility>
#include <vector>

namespace turf {
namespace sim {

class Json {
 public:
  enum class Type { null, boolean, number, string, array, object };

  Json() = default;
  static Json boolean(bool b);
  static Json number(double v);
  static Json string(std::string s);
  static Json array();
  static Json object();

  Type type() const { return type_; }
  bool is_number() const { return type_ == Type::number; }
  double as_number() const { return number_; }
  bool as_bool() const { return boolean_; }
  const std::string& as_string() const { return string_; }
  const std::vector<Json>& items() const { return items_; }
  const std::vector<std::pair<std::string, Json>>& members() const { return members_; }

  // Object member by key, or nullptr.
  const Json* find(const std::string& key) const;
  // Builders: append to an array, set a member of an object (in order).
  Json& push(Json v);
  Json& set(const std::string& key, Json v);

  // Compact text with numbers in the shortest form that reads back exactly.
  std::string dump() const;

 private:
  Type type_ = Type::null;
  bool boolean_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

// Parses text; on failure returns false and sets *error to "line L, column C: what".
bool parse_json(const std::string& text, Json* out, std::string* error);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_JSON_HPP
