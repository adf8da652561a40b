// The log that `turf localize` reads (docs/localization.md, "Command
// line"): one JSON value a line, parsed by sim::parse_json, then read here as
// the init line or a step. Host side; its fuzz target is
// tests/fuzz/fuzz_localize_log.cpp.
#ifndef TURF_CLI_LOCALIZE_LOG_HPP
#define TURF_CLI_LOCALIZE_LOG_HPP

#include <cstdint>
#include <string>

#include "sim/json.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace cli {

// What is wrong with one line of the log: a status name (bad_line,
// invalid_argument, unknown_landmark) and a message.
struct Problem {
  std::string status;
  std::string error;
};

// Fills *p; returns false (so that a parser can `return bad(...)`).
bool bad(Problem* p, const char* status, const std::string& error);

// The init line's pose and spread.
struct Init {
  Pose mean;
  mm_q4 sd_mm;
  std::int32_t sd_deg_q16;
};

// {"init":{...}}: true, or false with *p filled. *out may be partly written on failure.
bool parse_init(const sim::Json& line, Init* out, Problem* p);
// {"odometry":{...},"observations":[...]}: true with readings srl_step takes
// (check_step_readings) and odometry within its range, or false with *p filled.
bool parse_step(const sim::Json& line, Odometry* odometry, StepReadings* readings, Problem* p);
bool is_init_line(const sim::Json& line);

}  // namespace cli
}  // namespace turf

#endif  // TURF_CLI_LOCALIZE_LOG_HPP
