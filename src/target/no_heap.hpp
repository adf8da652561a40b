// The target program's closed heap (no_heap.cpp).
#ifndef TURF_TARGET_NO_HEAP_HPP
#define TURF_TARGET_NO_HEAP_HPP

#include <cstddef>

struct HeapCount {
  std::size_t calls, bytes;  // requests served before main(), and their bytes
};

// From now on every malloc, calloc, realloc, free (of a block) or memalign aborts.
void close_heap();
HeapCount heap_count();

// Writes a NUL-terminated text to a file descriptor (no stdio: its buffers
// come from the heap).
void write_text(int fd, const char* text);

#endif  // TURF_TARGET_NO_HEAP_HPP
