// turf: the names of the library's enums, one table each, for logs, files,
// command lines and documentation (as status_name is for Status). A name is
// stable, lower-case ASCII, and the same everywhere turf prints or reads it.
#ifndef TURF_NAMES_HPP
#define TURF_NAMES_HPP

#include <cstddef>

#include "turf/camera.hpp"
#include "turf/field.hpp"
#include "turf/lines.hpp"
#include "turf/localization.hpp"
#include "turf/process_frame.hpp"
#include "turf/robots.hpp"
#include "turf/status.hpp"

namespace turf {

template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
};

// A value's name in a table; "unknown_value" when the table has none.
template <typename Enum, std::size_t N>
constexpr const char* name_in(const EnumName<Enum> (&table)[N], Enum value) noexcept {
  for (const EnumName<Enum>& e : table) {
    if (e.value == value) return e.name;
  }
  return "unknown_value";
}

// The value of a name in a table (exact, case-sensitive); false (and *out
// untouched) for a null or unknown name.
template <typename Enum, std::size_t N>
constexpr bool value_in(const EnumName<Enum> (&table)[N], const char* name, Enum* out) noexcept {
  for (const EnumName<Enum>& e : table) {
    const char* a = e.name;
    const char* b = name;
    while (b != nullptr && *a != '\0' && *a == *b) ++a, ++b;
    if (b != nullptr && *a == *b) {
      *out = e.value;
      return true;
    }
  }
  return false;
}

// Every value of each enum, in declaration order.
extern const EnumName<CameraKind> kCameraKindNames[2];        // pinhole, thesis
extern const EnumName<FeatureKind> kFeatureKindNames[2];      // wall, line
extern const EnumName<PolarityRule> kPolarityRuleNames[2];    // thesis, gradient
extern const EnumName<EdgePixelRule> kEdgePixelRuleNames[2];  // boundary, mixed
extern const EnumName<KindRule> kKindRuleNames[2];            // thesis, band
extern const EnumName<HoughRule> kHoughRuleNames[2];          // full, windowed
extern const EnumName<Polarity> kPolarityNames[2];            // left, right
extern const EnumName<LineKind> kLineKindNames[3];            // wall, line, unknown
extern const EnumName<Team> kTeamNames[2];                    // red, blue
extern const EnumName<FootRule> kFootRuleNames[2];            // pixel, edge
extern const EnumName<ResetRule> kResetRuleNames[3];          // thesis, lenser, never
extern const EnumName<LineChoice> kLineChoiceNames[2];        // nearest, all

// The name of a value; "unknown_value" for a value with no name (never null).
const char* enum_name(CameraKind value) noexcept;
const char* enum_name(FeatureKind value) noexcept;
const char* enum_name(PolarityRule value) noexcept;
const char* enum_name(EdgePixelRule value) noexcept;
const char* enum_name(KindRule value) noexcept;
const char* enum_name(HoughRule value) noexcept;
const char* enum_name(Polarity value) noexcept;
const char* enum_name(LineKind value) noexcept;
const char* enum_name(Team value) noexcept;
const char* enum_name(FootRule value) noexcept;
const char* enum_name(ResetRule value) noexcept;
const char* enum_name(LineChoice value) noexcept;

// The value of a name (exact, case-sensitive). Statuses: invalid_argument
// for a null or unknown name (*out untouched).
Status enum_from_name(const char* name, CameraKind* out) noexcept;
Status enum_from_name(const char* name, FeatureKind* out) noexcept;
Status enum_from_name(const char* name, PolarityRule* out) noexcept;
Status enum_from_name(const char* name, EdgePixelRule* out) noexcept;
Status enum_from_name(const char* name, KindRule* out) noexcept;
Status enum_from_name(const char* name, HoughRule* out) noexcept;
Status enum_from_name(const char* name, Polarity* out) noexcept;
Status enum_from_name(const char* name, LineKind* out) noexcept;
Status enum_from_name(const char* name, Team* out) noexcept;
Status enum_from_name(const char* name, FootRule* out) noexcept;
Status enum_from_name(const char* name, ResetRule* out) noexcept;
Status enum_from_name(const char* name, LineChoice* out) noexcept;

}  // namespace turf

#endif  // TURF_NAMES_HPP
