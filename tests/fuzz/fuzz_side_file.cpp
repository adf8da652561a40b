// Fuzz target: the side-file reader (src/host/frame_files.hpp parse_sidecar,
// over src/host/json.hpp parse_json) on arbitrary text.
// Properties: parse_json's failure comes with a message and leaves its
// output alone; what it parses dumps to text that parses again to the same
// dump, with every number finite; parse_sidecar fails with a message naming
// the file and leaves the state untouched, or returns exactly the side
// file's numbers (three angles, three legs).
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "host/frame_files.hpp"
#include "host/json.hpp"

namespace {

using turf::host::Json;

bool finite_numbers(const Json& j) {
  if (j.is_number()) return std::isfinite(j.get<double>());
  if (!j.is_structured()) return true;  // (nlohmann iterates a primitive as itself)
  for (const Json& item : j) {
    if (!finite_numbers(item)) return false;
  }
  return true;
}

double number(const Json& all, const char* key) { return turf::host::member(all, key)->get<double>(); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace turf;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Json j = true;
  std::string error;
  if (!host::parse_json(text, &j, &error)) {
    FUZZ_CHECK(!error.empty());
    FUZZ_CHECK(j.is_boolean() && j.get<bool>());
  } else {
    FUZZ_CHECK(finite_numbers(j));
    const std::string once = host::dump_json(j);
    Json again;
    std::string why;
    FUZZ_CHECK(host::parse_json(once, &again, &why));
    FUZZ_CHECK(host::dump_json(again) == once);
  }

  host::CameraState state;
  state.tilt_deg = 1234.5;
  Json all = false;
  error.clear();
  if (!host::parse_sidecar(text, "fuzz.json", &state, &all, &error)) {
    FUZZ_CHECK(error.rfind("fuzz.json: ", 0) == 0 && error.size() > 11);
    FUZZ_CHECK(state.tilt_deg == 1234.5 && all.is_boolean());
    return 0;
  }
  FUZZ_CHECK(all.is_object());
  FUZZ_CHECK(state.tilt_deg == number(all, "tilt_deg") && state.pan_deg == number(all, "pan_deg") &&
             state.roll_deg == number(all, "roll_deg"));
  for (std::size_t i = 0; i < 3; ++i) {
    FUZZ_CHECK(state.legs_mm[i] == (*host::member(all, "legs_mm"))[i].get<double>());
  }
  return 0;
}
