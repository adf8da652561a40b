// The log that `turf localize` reads (docs/localization.md, "Command
// line"): one JSON value a line, parsed by host::parse_json, then read here as
// the init line or a step. Host side; its fuzz target is
// tests/fuzz/fuzz_localize_log.cpp.
#ifndef TURF_EVAL_LOCALIZE_LOG_HPP
#define TURF_EVAL_LOCALIZE_LOG_HPP

#include <cstdint>
#include <string>

#include "host/json.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace eval {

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
bool parse_init(const host::Json& line, Init* out, Problem* p);
// {"odometry":{...},"observations":[...]}: true with readings srl_step takes
// (check_step_readings) and odometry within its range, or false with *p filled.
bool parse_step(const host::Json& line, Odometry* odometry, StepReadings* readings, Problem* p);
bool is_init_line(const host::Json& line);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_LOCALIZE_LOG_HPP
