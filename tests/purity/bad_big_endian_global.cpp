// Planted for the core-purity check's self-test: a mutable global in the
// big-endian branch only (as median_filter.cpp and make_field_mask.cpp
// branch on the byte order), so a scan of the mipsel objects alone misses
// it. The self-test wants it rejected on mips and accepted on mipsel.
// check-core must say on mips: a mutable global
#if __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
int g_swaps = 0;
int count_swap() { return ++g_swaps; }
#else
int count_swap() { return 0; }
#endif
