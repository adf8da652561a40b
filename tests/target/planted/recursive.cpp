// Planted for tests/target/run: toolchain/memory-report must refuse to bound this stack.
namespace turf {
__attribute__((noinline)) int walk(int n);
__attribute__((noinline)) int process_frame(int n) { return n > 0 ? walk(n - 1) * 3 + 1 : 0; }
__attribute__((noinline)) int walk(int n) { return n > 0 ? process_frame(n - 2) * 5 + 2 : 1; }
}
