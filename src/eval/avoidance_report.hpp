// The avoidance experiments' outputs (sec. 6.2: Table 6.1 and 6.2;
// docs/experiments.md): the results JSON and the table (host only).
#ifndef TURF_EVAL_AVOIDANCE_REPORT_HPP
#define TURF_EVAL_AVOIDANCE_REPORT_HPP

#include <string>

#include "host/json.hpp"
#include "sim/avoidance.hpp"

namespace turf {
namespace eval {

// The members every avoidance result starts with.
host::Json avoidance_json(const char* task, const sim::AvoidOptions& o);

void add_line_avoidance(const sim::LineAvoidance& r, host::Json* out);
std::string line_avoidance_table(const sim::LineAvoidance& r);

void add_robot_avoidance(const sim::RobotAvoidance& r, host::Json* out);
std::string robot_avoidance_table(const sim::RobotAvoidance& r);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_AVOIDANCE_REPORT_HPP
