// printf into a std::string (host side).
#ifndef TURF_REFERENCE_TEXT_HPP
#define TURF_REFERENCE_TEXT_HPP

#include <cstdarg>
#include <cstdio>
#include <string>

namespace turf {

__attribute__((format(printf, 1, 2))) inline std::string format(const char* fmt, ...) {
  char buf[256];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

}  // namespace turf

#endif  // TURF_REFERENCE_TEXT_HPP
