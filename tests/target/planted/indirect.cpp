// Planted for tests/target/run: toolchain/memory-report must refuse to bound this stack.
// (a pointer call)
namespace turf { int process_frame(int (*f)(int)) { return f(1) + 1; } }
