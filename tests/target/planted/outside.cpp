// Planted for tests/target/run: toolchain/memory-report must refuse to bound this stack.
extern "C" int puts(const char*);
namespace turf { int process_frame(int n) { return puts("x") + n; } }
