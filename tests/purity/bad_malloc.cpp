// Planted for the core-purity check's self-test: calls malloc.
// check-core must say: undefined symbol not allowed: malloc
#include <cstdlib>
void* grab(unsigned n) { return std::malloc(n); }
