// Fuzz target: the side-file reader (src/sim/frame_files.hpp parse_sidecar,
// over src/sim/json.hpp parse_json) on arbitrary text.
// Properties: parse_json's failure comes with a message and leaves its
// output alone; what it parses dumps to text that parses again to the same
// dump, with every number finite; parse_sidecar fails with a message naming
// the file and leaves the state untouched, or returns exactly the side
// file's numbers (three angles, three legs).
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "sim/frame_files.hpp"
#include "sim/json.hpp"

namespace {

using turf::sim::Json;

bool finite_numbers(const Json& j) {
  if (j.type() == Json::Type::number) return std::isfinite(j.as_number());
  for (const Json& item : j.items()) {
    if (!finite_numbers(item)) return false;
  }
  for (const auto& m : j.members()) {
    if (!finite_numbers(m.second)) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace turf;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Json j = Json::boolean(true);
  std::string error;
  if (!sim::parse_json(text, &j, &error)) {
    FUZZ_CHECK(!error.empty());
    FUZZ_CHECK(j.type() == Json::Type::boolean && j.as_bool());
  } else {
    FUZZ_CHECK(finite_numbers(j));
    const std::string once = j.dump();
    Json again;
    std::string why;
    FUZZ_CHECK(sim::parse_json(once, &again, &why));
    FUZZ_CHECK(again.dump() == once);
  }

  sim::CameraState state;
  state.tilt_deg = 1234.5;
  Json all = Json::boolean(false);
  error.clear();
  if (!sim::parse_sidecar(text, "fuzz.json", &state, &all, &error)) {
    FUZZ_CHECK(error.rfind("fuzz.json: ", 0) == 0 && error.size() > 11);
    FUZZ_CHECK(state.tilt_deg == 1234.5 && all.type() == Json::Type::boolean);
    return 0;
  }
  FUZZ_CHECK(all.type() == Json::Type::object);
  FUZZ_CHECK(state.tilt_deg == all.find("tilt_deg")->as_number() && state.pan_deg == all.find("pan_deg")->as_number() &&
             state.roll_deg == all.find("roll_deg")->as_number());
  for (int i = 0; i < 3; ++i) {
    FUZZ_CHECK(state.legs_mm[static_cast<std::size_t>(i)] ==
               all.find("legs_mm")->items()[static_cast<std::size_t>(i)].as_number());
  }
  return 0;
}
