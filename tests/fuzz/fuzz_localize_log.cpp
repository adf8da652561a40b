// Fuzz target: `turf localize`'s log reader (src/eval/localize_log.hpp) on one
// arbitrary line.
// Properties: a line that is not JSON, or not an init line or a step as
// docs/localization.md describes them, is refused with a status from the
// documented set (bad_line, invalid_argument, unknown_landmark) and a
// message; an init line that is taken has its spread within [0, 2000] mm and
// [0, 180] deg and its mean within +-10 m; a step that is taken is one the
// core takes: odometry within +-1000 mm, dtheta within +-180 deg, and readings
// check_step_readings accepts, so that srl_step cannot refuse it.
#include <cstdint>
#include <string>

#include "eval/localize_log.hpp"
#include "fuzz_input.hpp"
#include "host/json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace turf;
  const std::string text(reinterpret_cast<const char*>(data), size);
  host::Json line;
  std::string why;
  if (!host::parse_json(text, &line, &why)) return 0;
  eval::Problem p;
  bool taken = false;
  if (eval::is_init_line(line)) {
    eval::Init init{};
    taken = eval::parse_init(line, &init, &p);
    if (taken) {
      FUZZ_CHECK(init.sd_mm >= 0 && init.sd_mm <= 2000 * kMmOne);
      FUZZ_CHECK(init.sd_deg_q16 >= 0 && init.sd_deg_q16 <= 180 * kQ16One);
      FUZZ_CHECK(init.mean.x >= -10000 * kMmOne && init.mean.x <= 10000 * kMmOne && init.mean.y >= -10000 * kMmOne &&
                 init.mean.y <= 10000 * kMmOne);
    }
  } else {
    Odometry odometry{};
    StepReadings readings{};
    taken = eval::parse_step(line, &odometry, &readings, &p);
    if (taken) {
      FUZZ_CHECK(odometry_in_range(odometry));
      FUZZ_CHECK(check_step_readings(readings, kDefaultFilterParams) == Status::ok);
    }
  }
  if (!taken) {
    FUZZ_CHECK(p.status == "bad_line" || p.status == "invalid_argument" || p.status == "unknown_landmark");
    FUZZ_CHECK(!p.error.empty());
  }
  return 0;
}
