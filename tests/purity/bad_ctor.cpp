// Planted for the core-purity check's self-test: a static constructor.
// check-core must say: static constructor section .init_array
struct Clock {
  Clock();
  int ticks;
};
const Clock kClock;
int ticks() { return kClock.ticks; }
