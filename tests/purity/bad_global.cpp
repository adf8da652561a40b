// Planted for the core-purity check's self-test: a mutable global.
// check-core must say: a mutable global
int g_calls = 1;
int count_call() { return ++g_calls; }
