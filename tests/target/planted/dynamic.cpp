// Planted for tests/target/run: toolchain/memory-report must refuse to bound this stack.
namespace turf { int use(volatile char* p); int process_frame(int n) { volatile char* p = static_cast<volatile char*>(__builtin_alloca(n)); p[0] = 1; return p[0]; } }
