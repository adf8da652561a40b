// Planted for the core-purity check's self-test: calls libm.
// check-core must say: undefined symbol not allowed: sin
#include <cmath>
double wave(double x) { return std::sin(x); }
