// Planted for the core-purity check's self-test: 64-bit division (libgcc).
// check-core must say: undefined symbol not allowed: __divdi3
#include <cstdint>
std::int64_t ratio(std::int64_t a, std::int64_t b) { return a / b; }
