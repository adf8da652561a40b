// FNV-1a over 32-bit words, byte order fixed (little-endian) so that the
// digest is a property of the values, not of the machine: the golden digests
// of the test suite (tests/test_golden.cpp) and of the target program.
#ifndef TURF_TARGET_DIGEST_HPP
#define TURF_TARGET_DIGEST_HPP

#include <cstdint>

#include "turf/status.hpp"

namespace turf {

struct Digest {
  std::uint64_t h = 1469598103934665603ull;
  void add(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
      h ^= (v >> (8 * i)) & 0xFFu;
      h *= 1099511628211ull;
    }
  }
  void add(std::int32_t v) { add(static_cast<std::uint32_t>(v)); }
  void add(Status s) { add(static_cast<std::uint32_t>(s)); }
};

}  // namespace turf

#endif  // TURF_TARGET_DIGEST_HPP
