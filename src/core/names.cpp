#include "turf/names.hpp"

namespace turf {

const EnumName<CameraKind> kCameraKindNames[2] = {{CameraKind::pinhole, "pinhole"}, {CameraKind::thesis, "thesis"}};
const EnumName<FeatureKind> kFeatureKindNames[2] = {{FeatureKind::wall, "wall"}, {FeatureKind::line, "line"}};
const EnumName<PolarityRule> kPolarityRuleNames[2] = {{PolarityRule::thesis, "thesis"},
                                                      {PolarityRule::gradient, "gradient"}};
const EnumName<EdgePixelRule> kEdgePixelRuleNames[2] = {{EdgePixelRule::boundary, "boundary"},
                                                        {EdgePixelRule::mixed, "mixed"}};
const EnumName<KindRule> kKindRuleNames[2] = {{KindRule::thesis, "thesis"}, {KindRule::band, "band"}};
const EnumName<HoughRule> kHoughRuleNames[2] = {{HoughRule::full, "full"}, {HoughRule::windowed, "windowed"}};
const EnumName<Polarity> kPolarityNames[2] = {{Polarity::left, "left"}, {Polarity::right, "right"}};
const EnumName<LineKind> kLineKindNames[3] = {
    {LineKind::wall, "wall"}, {LineKind::line, "line"}, {LineKind::unknown, "unknown"}};
const EnumName<Team> kTeamNames[2] = {{Team::red, "red"}, {Team::blue, "blue"}};
const EnumName<FootRule> kFootRuleNames[2] = {{FootRule::pixel, "pixel"}, {FootRule::edge, "edge"}};
const EnumName<ResetRule> kResetRuleNames[3] = {
    {ResetRule::thesis, "thesis"}, {ResetRule::lenser, "lenser"}, {ResetRule::never, "never"}};
const EnumName<LineChoice> kLineChoiceNames[2] = {{LineChoice::nearest, "nearest"}, {LineChoice::all, "all"}};


#define TURF_ENUM_NAMES(Enum, table)                                            \
  const char* enum_name(Enum value) noexcept { return name_in(table, value); } \
  Status enum_from_name(const char* name, Enum* out) noexcept {                \
    return out != nullptr && value_in(table, name, out) ? Status::ok : Status::invalid_argument; \
  }

TURF_ENUM_NAMES(CameraKind, kCameraKindNames)
TURF_ENUM_NAMES(FeatureKind, kFeatureKindNames)
TURF_ENUM_NAMES(PolarityRule, kPolarityRuleNames)
TURF_ENUM_NAMES(EdgePixelRule, kEdgePixelRuleNames)
TURF_ENUM_NAMES(KindRule, kKindRuleNames)
TURF_ENUM_NAMES(HoughRule, kHoughRuleNames)
TURF_ENUM_NAMES(Polarity, kPolarityNames)
TURF_ENUM_NAMES(LineKind, kLineKindNames)
TURF_ENUM_NAMES(Team, kTeamNames)
TURF_ENUM_NAMES(FootRule, kFootRuleNames)
TURF_ENUM_NAMES(ResetRule, kResetRuleNames)
TURF_ENUM_NAMES(LineChoice, kLineChoiceNames)

#undef TURF_ENUM_NAMES

}  // namespace turf
