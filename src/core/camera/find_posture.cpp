#include "turf/camera.hpp"

namespace turf {

namespace {

// strcmp without libc: the core calls nothing outside itself.
bool same_name(const char* a, const char* b) noexcept {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

}  // namespace

Status find_posture(const Posture* table, int count, const char* name, LegHeights* out) noexcept {
  if (table == nullptr || name == nullptr || out == nullptr || count < 0) return Status::invalid_argument;
  for (int i = 0; i < count; ++i) {
    if (table[i].name != nullptr && same_name(table[i].name, name)) {
      *out = table[i].legs;
      return Status::ok;
    }
  }
  return Status::unknown_posture;
}

}  // namespace turf
