// Planted for the core-purity check's self-test: a thread_local, which on
// non-PIC MIPS needs no symbol (rdhwr reads the thread pointer) and lives in
// .tbss, not .bss.
// check-core must say: thread-local data in .tbss
thread_local int g_calls_this_thread = 0;
int count_call() { return ++g_calls_this_thread; }
