// Planted for the core-purity check's self-test: a mutable global in a
// section of its own name, which a list of .data/.bss names would miss.
// check-core must say: writable data in .turf_state
__attribute__((section(".turf_state"))) int g_state = 1;
int bump_state() { return ++g_state; }
