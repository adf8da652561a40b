#include "eval/avoidance_report.hpp"

#include "eval/stats.hpp"
#include "eval/table.hpp"

namespace turf {
namespace eval {

Json avoidance_json(const char* task, const sim::AvoidOptions& o) {
  Json j{{"task", task}, {"observe", sim::observe_name(o.observe)}, {"seed", o.seed}, {"minutes", num(o.minutes)}};
  if (o.fault != sim::FaultClass::none) j["fault"] = sim::fault_name(o.fault);
  return j;
}

void add_line_avoidance(const sim::LineAvoidance& r, Json* out) {
  const int encounters = r.line_encounters + r.wall_encounters, avoided = r.line_avoided + r.wall_avoided;
  Json& o = *out;
  o["encounters"] = {{"lines", r.line_encounters}, {"walls", r.wall_encounters}, {"total", encounters}};
  o["avoided"] = {{"lines", r.line_avoided}, {"walls", r.wall_avoided}, {"total", avoided}};
  o["share_avoided"] = share(avoided, encounters);
  o["feet_out"] = r.feet_out;
  o["wall_hits"] = r.wall_hits;
  o["stops"] = r.stops;
  o["early_stops"] = r.early_stops;
  o["steps"] = r.steps;
  if (r.fault_windows > 0) {
    o["fault_windows"] = r.fault_windows;
    o["fault_encounters"] = r.fault_encounters;
    o["fault_avoided"] = r.fault_avoided;
  }
  if (r.broken > 0) o["broken"] = Json{{"count", r.broken}, {"first", r.first_broken}};
}

std::string line_avoidance_table(const sim::LineAvoidance& r) {
  Table t({"event (Table 6.1)", "count"});
  t.row({"line encounters", cell(r.line_encounters)});
  t.row({"wall encounters", cell(r.wall_encounters)});
  t.row({"two or more feet out of a line", cell(r.feet_out)});
  t.row({"walls met", cell(r.wall_hits)});
  t.row({"stopped more than 200 mm + a step before", cell(r.early_stops)});
  t.row({"avoided", percent(r.line_avoided + r.wall_avoided, r.line_encounters + r.wall_encounters)});
  return t.markdown();
}

void add_robot_avoidance(const sim::RobotAvoidance& r, Json* out) {
  Json& o = *out;
  o["encounters"] = r.encounters;
  o["avoided"] = r.avoided;
  o["collisions"] = r.collisions;
  o["share_avoided"] = share(r.avoided, r.encounters);
  o["stops"] = r.stops;
  o["side_steps"] = r.side_steps;
  o["line_stops"] = r.line_stops;
  o["waits"] = r.waits;
  o["touched_while_turning"] = r.touch_turning;
  o["touched_unseen"] = r.touch_unseen;
  o["steps"] = r.steps;
}

std::string robot_avoidance_table(const sim::RobotAvoidance& r) {
  Table t({"event (Table 6.2)", "count"});
  t.row({"encounters", cell(r.encounters)});
  t.row({"avoided", cell(r.avoided)});
  t.row({"touched", cell(r.collisions)});
  t.row({"avoided, share", percent(r.avoided, r.encounters)});
  return t.markdown();
}

}  // namespace eval
}  // namespace turf
