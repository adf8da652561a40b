// Planted for the core-purity check's self-test: allocates on the heap.
// check-core must say: undefined symbol not allowed: _Znwj
int* make_counter() { return new int(0); }
