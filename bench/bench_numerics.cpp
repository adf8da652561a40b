// Google Benchmark: the integer numerics against libm in double, side by side.
// On the host these are host nanoseconds; under qemu only the ratios mean
// anything. Target cycles come from `make cycles`.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

#include "reference/numerics_grid.hpp"
#include "turf/numerics.hpp"

namespace {

using namespace turf;

constexpr std::uint32_t kMask = (1u << 12) - 1;  // cycle over 4096 grid points

void BM_sin_q30(benchmark::State& state) {
  std::uint32_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sin_q30(grid::angle_point(grid::kAngleEdges + (i++ & kMask) * 61)));
}
BENCHMARK(BM_sin_q30);

void BM_sin_libm(benchmark::State& state) {
  std::uint32_t i = 0;
  for (auto _ : state) {
    const double x = grid::angle_point(grid::kAngleEdges + (i++ & kMask) * 61).bam * (6.283185307179586 / 4294967296.0);
    benchmark::DoNotOptimize(std::sin(x));
  }
}
BENCHMARK(BM_sin_libm);

void BM_sincos_q30(benchmark::State& state) {
  std::uint32_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sincos_q30(grid::angle_point(grid::kAngleEdges + (i++ & kMask) * 61)));
}
BENCHMARK(BM_sincos_q30);

void BM_atan2_angle(benchmark::State& state) {
  std::uint32_t i = 0;
  for (auto _ : state) {
    const grid::Vector v = grid::vector_point(grid::kExtremePairs + grid::kBoxPoints + (i++ & kMask) * 11);
    Angle a{0};
    benchmark::DoNotOptimize(atan2_angle(v.y, v.x, &a));
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_atan2_angle);

void BM_atan2_libm(benchmark::State& state) {
  std::uint32_t i = 0;
  for (auto _ : state) {
    const grid::Vector v = grid::vector_point(grid::kExtremePairs + grid::kBoxPoints + (i++ & kMask) * 11);
    benchmark::DoNotOptimize(std::atan2(static_cast<double>(v.y), static_cast<double>(v.x)));
  }
}
BENCHMARK(BM_atan2_libm);

void BM_isqrt32(benchmark::State& state) {
  std::uint32_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(isqrt32(grid::scramble(i++)));
}
BENCHMARK(BM_isqrt32);

void BM_exp_neg_q30(benchmark::State& state) {
  std::uint32_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(exp_neg_q30(grid::exp_point((i++ & kMask) * 64)));
}
BENCHMARK(BM_exp_neg_q30);

void BM_exp_libm(benchmark::State& state) {
  std::uint32_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(std::exp(-grid::exp_point((i++ & kMask) * 64) / 65536.0));
}
BENCHMARK(BM_exp_libm);

void BM_udiv64_32(benchmark::State& state) {
  std::uint32_t i = 0;
  for (auto _ : state) {
    const grid::Division d = grid::division_point(i++ & kMask);
    std::uint32_t q = 0;
    benchmark::DoNotOptimize(udiv64_32(d.num, d.den, &q, nullptr));
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_udiv64_32);

// What the compiler would emit for the same division: libgcc's __udivdi3 on
// 32-bit targets (the reason udiv64_32 exists).
void BM_udiv64_libgcc(benchmark::State& state) {
  std::uint32_t i = 0;
  for (auto _ : state) {
    const grid::Division d = grid::division_point(i++ & kMask);
    std::uint64_t num = d.num;
    std::uint64_t den = d.den;
    benchmark::DoNotOptimize(num);
    benchmark::DoNotOptimize(den);
    benchmark::DoNotOptimize(num / den);
  }
}
BENCHMARK(BM_udiv64_libgcc);

}  // namespace

BENCHMARK_MAIN();
