// Planted for the core-purity check's self-test: floating-point arithmetic.
// check-core must say: FPU instruction
int scale(int v) { return static_cast<int>(static_cast<double>(v) * 1.5); }
