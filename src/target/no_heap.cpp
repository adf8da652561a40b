// The target program's heap: closed once main() starts (docs/embedding.md).
//
// These definitions replace the C library's malloc family in the linked
// program. Anything the C library asks for before main() (start-up) is served
// from a small static arena and counted; from main() on, every request
// writes a message to stderr and aborts, so that a run which finishes shows
// that nothing was allocated while frames were processed.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <unistd.h>

#include "target/no_heap.hpp"

namespace {

constexpr std::size_t kArenaBytes = 4096;
alignas(16) unsigned char g_arena[kArenaBytes];
std::size_t g_arena_used = 0;
bool g_closed = false;
HeapCount g_count{0, 0};

[[noreturn]] void refuse(const char* what) {
  write_text(2, "turf_firmware: heap closed: ");
  write_text(2, what);
  write_text(2, " called after start-up\n");
  abort();
}

void* take(std::size_t size, std::size_t align, const char* what) {
  if (g_closed) refuse(what);
  if (align < 16) align = 16;
  const std::size_t start = (g_arena_used + align - 1) & ~(align - 1);
  if (start > kArenaBytes || size > kArenaBytes - start) return nullptr;
  g_arena_used = start + size;
  ++g_count.calls;
  g_count.bytes += size;
  return g_arena + start;
}

}  // namespace

void write_text(int fd, const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  while (n > 0) {
    const ssize_t done = write(fd, text, n);
    if (done <= 0) return;
    text += done;
    n -= static_cast<std::size_t>(done);
  }
}

void close_heap() { g_closed = true; }
HeapCount heap_count() { return g_count; }

extern "C" {
void* malloc(std::size_t size) { return take(size, 16, "malloc"); }
void* calloc(std::size_t n, std::size_t size) {
  if (size != 0 && n > static_cast<std::size_t>(-1) / size) return nullptr;
  return take(n * size, 16, "calloc");  // the arena is static: already zero, and never reused
}
void* realloc(void* p, std::size_t size) {
  (void)size;
  if (g_closed) refuse("realloc");
  (void)p;
  return nullptr;  // start-up does not grow blocks; refused rather than guessed
}
void free(void* p) {
  if (g_closed && p != nullptr) refuse("free");
}
void* memalign(std::size_t align, std::size_t size) { return take(size, align, "memalign"); }
void* aligned_alloc(std::size_t align, std::size_t size) { return take(size, align, "aligned_alloc"); }
int posix_memalign(void** out, std::size_t align, std::size_t size) {
  void* p = take(size, align, "posix_memalign");
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void* valloc(std::size_t size) { return take(size, 4096, "valloc"); }
void* pvalloc(std::size_t size) { return take(size, 4096, "pvalloc"); }
}
