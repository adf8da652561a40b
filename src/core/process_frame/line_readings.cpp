// A frame's wall/line observations as SRL readings (process_frame.hpp).
#include <cstdint>

#include "turf/process_frame.hpp"

namespace turf {

Status line_readings(const LineResult& lines, LineChoice choice, StepReadings* out) noexcept {
  if (out == nullptr || (choice != LineChoice::nearest && choice != LineChoice::all) || lines.count < 0 ||
      lines.count > kMaxLineSegments) {
    return Status::invalid_argument;
  }
  static_assert(kMaxLineSegments <= kMaxReadings, "every segment of a frame fits a step's readings");
  std::int32_t count = 0;
  for (std::int32_t i = 0; i < lines.count; ++i) {
    LineReading reading{};
    if (segment_reading(lines, i, &reading) != Status::ok) continue;
    if (choice == LineChoice::all) {
      out->lines[count++] = reading;
    } else if (count == 0 || reading.lambda < out->lines[0].lambda) {
      out->lines[0] = reading;
      count = 1;
    }
  }
  out->line_count = count;
  return Status::ok;
}

}  // namespace turf
