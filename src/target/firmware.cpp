// The target program: turf linked the way the robot's firmware links it
// (docs/embedding.md). Static, every object in static storage, the heap
// closed from main() on (no_heap.cpp), one process_frame call a frame.
//
//   turf_firmware [--stride N] [--line-reset thesis|lenser|never] [--watermark] [--try-malloc]
//                 < build/corpus.pack
//
// Frames arrive on standard input as frame-pack records (bench/frame_pack.hpp:
// the camera reading, then the frame's planes), read one at a time into one
// static buffer, as a camera driver would fill it. Every N-th record is
// processed (default 1); the walk between two processed frames is a fixed
// step (60 mm forward, turning 5 deg alternately left and right), or in a
// TURFFP02 pack (the soak's frames) the processed record's own odometry (with
// --stride, the skipped records' steps are not walked), and the
// filter starts uniform over the field (seed 1) with the library's
// parameters (--line-reset: another rule after wall/line readings). Written
// on standard output:
// the counts and a digest (FNV-1a, little-endian words) of every result and
// of the filter at the end, the same bytes on every ISA; on standard error,
// how many heap requests start-up made, and with --watermark the deepest
// stack process_frame used (below). --try-malloc calls
// malloc once after start-up, to show that it aborts.
// Exit status: 0; 1 on a malformed input or a refused call; 2 on bad arguments.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <unistd.h>

#include "bench/frame_pack.hpp"
#include "target/digest.hpp"
#include "target/no_heap.hpp"
#include "turf/names.hpp"
#include "turf/process_frame.hpp"

namespace {

using namespace turf;

// ------------------------------------------------------------------ output
char g_out[1024];
std::size_t g_out_used = 0;

void flush() {
  std::size_t done = 0;
  while (done < g_out_used) {
    const ssize_t n = write(1, g_out + done, g_out_used - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  g_out_used = 0;
}
void put(const char* s) {
  for (; *s != '\0'; ++s) {
    if (g_out_used == sizeof g_out) flush();
    g_out[g_out_used++] = *s;
  }
}
void put_dec(std::int64_t v) {
  char digits[24];
  int n = 0;
  const bool negative = v < 0;
  std::uint64_t u = negative ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
  do {
    digits[n++] = static_cast<char>('0' + u % 10);
    u /= 10;
  } while (u != 0);
  if (negative) put("-");
  char s[2] = {0, 0};
  while (n > 0) {
    s[0] = digits[--n];
    put(s);
  }
}
void put_hex(std::uint64_t v) {
  char s[19] = "0x";
  for (int i = 0; i < 16; ++i) s[2 + i] = "0123456789abcdef"[(v >> (60 - 4 * i)) & 0xFu];
  s[18] = '\0';
  put(s);
}
void put_line(const char* name, std::int64_t v) {
  put(name);
  put(" ");
  put_dec(v);
  put("\n");
}
[[noreturn]] void fail(const char* message, int code) {
  flush();
  write_text(2, "turf_firmware: ");
  write_text(2, message);
  write_text(2, "\n");
  _exit(code);
}

// ------------------------------------------------------------------ digest
void digest_result(const FrameResult& r, Digest* d) {
  d->add(r.camera);
  d->add(r.lines.count);
  for (std::int32_t k = 0; k < r.lines.count; ++k) {
    const LineObservation& o = r.lines.observations[k];
    d->add(static_cast<std::uint32_t>(r.lines.segments[k].kind));
    d->add(o.status);
    d->add(o.lambda);
    d->add(o.zeta.bam);
  }
  d->add(static_cast<std::int32_t>(r.lines.painted.paired));
  d->add(r.robots.count);
  for (std::int32_t k = 0; k < r.robots.count; ++k) {
    const RobotObservation& o = r.robots.observations[k];
    d->add(o.status);
    d->add(o.position.x);
    d->add(o.position.y);
  }
  d->add(r.readings.line_count);
  const PoseEstimate& e = r.step.estimate;
  for (const std::int32_t v : {e.mean.x, e.mean.y, static_cast<std::int32_t>(e.mean.theta.bam), e.sd_x, e.sd_y,
                               e.sd_theta_deg_q16, r.step.replaced, r.step.rejected}) {
    d->add(v);
  }
}

// ------------------------------------------------------------------ input
bool read_exactly(void* buffer, std::size_t size) {
  auto* p = static_cast<unsigned char*>(buffer);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = read(0, p + done, size - done);
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

bool same(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) ++a, ++b;
  return *a == *b;
}

std::int32_t parse_positive(const char* s) {
  std::int32_t v = 0;
  if (*s == '\0') return 0;
  for (; *s != '\0'; ++s) {
    if (*s < '0' || *s > '9' || v > 100000) return 0;
    v = v * 10 + (*s - '0');
  }
  return v;
}

// ------------------------------------------------------------------ stack watermark
// --watermark: before each call the probe paints kStackProbe bytes below the
// caller's stack pointer, process_frame runs in the same place, and the
// probe then counts how many painted bytes are left at the bottom. Both
// probes and process_frame are called from the same noinline function, so
// their frames begin at the same address: kStackProbe minus the bytes left is
// what process_frame wrote below it, a lower bound (the probe's own few
// bytes above its array are not counted). Reading back the paint is outside
// the language (memory of a frame that has returned): this is a measuring
// tool of the target program, never part of the core.
constexpr std::size_t kStackProbe = 8192;
constexpr unsigned char kPaint = 0xA5;

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
__attribute__((noinline)) void paint_stack() {
  volatile unsigned char area[kStackProbe];
  for (std::size_t i = 0; i < kStackProbe; ++i) area[i] = kPaint;
}
__attribute__((noinline)) std::size_t unpainted_stack() {
  volatile unsigned char area[kStackProbe];
  std::size_t n = 0;
  while (n < kStackProbe && area[n] == kPaint) ++n;
  return kStackProbe - n;
}
#pragma GCC diagnostic pop

struct Call {
  Status status;
  std::size_t stack;  // bytes written below the caller (0 without --watermark)
};
__attribute__((noinline)) Call call_process_frame(const Frame& frame, const FrameInput& input,
                                                  const FrameSettings& settings, ParticleFilter* filter,
                                                  FrameWorkspace* workspace, FrameResult* result, bool measure) {
  if (measure) paint_stack();
  const Status s = process_frame(frame, input, settings, filter, workspace, result);
  return Call{s, measure ? unpainted_stack() : 0};
}

// ------------------------------------------------------------------ state
// Everything the loop touches, in static storage as on the robot.
bench::PackedFrame g_record;
std::uint8_t g_state[4 * (bench::kFramePackStateWords + bench::kFramePackOdometryWords)];
FrameSettings g_settings[2];  // [CameraKind]
ParticleFilter g_filter;
FrameWorkspace g_workspace;
FrameResult g_result;

// ------------------------------------------------------------------ the run
struct Options {
  std::int32_t stride = 1;
  bool try_malloc = false, measure_stack = false;
  FilterParams params = kDefaultFilterParams;
};

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    if (same(a, "--stride") && i + 1 < argc) {
      o.stride = parse_positive(argv[++i]);
      if (o.stride == 0) fail("--stride wants a whole number 1 .. 100000", 2);
    } else if (same(a, "--line-reset") && i + 1 < argc) {
      if (enum_from_name(argv[++i], &o.params.line_reset) != Status::ok) {
        fail("--line-reset wants thesis, lenser or never", 2);
      }
    } else if (same(a, "--try-malloc")) {
      o.try_malloc = true;
    } else if (same(a, "--watermark")) {
      o.measure_stack = true;
    } else {
      fail("usage: turf_firmware [--stride N] [--line-reset thesis|lenser|never] [--watermark] [--try-malloc] < FRAME_PACK", 2);
    }
  }
  return o;
}

// The frame pack's header: its record count, and whether its records hold odometry (TURFFP02).
std::uint32_t read_header(bool* with_odometry) {
  std::uint8_t header[bench::kFramePackHeader];
  if (!read_exactly(header, sizeof header)) fail("no frame-pack header on standard input", 1);
  bool v1 = true, v2 = true;
  for (int i = 0; i < 8; ++i) {
    v1 = v1 && header[i] == static_cast<std::uint8_t>(bench::kFramePackMagic[i]);
    v2 = v2 && header[i] == static_cast<std::uint8_t>(bench::kFramePackWithOdometryMagic[i]);
  }
  if (!v1 && !v2) fail("not a frame pack", 1);
  *with_odometry = v2;
  return bench::get_u32(header + 8);
}

struct Totals {
  std::int64_t processed = 0, camera_failures = 0, line_readings = 0, robots = 0, domain_errors = 0;
  std::size_t deepest = 0;  // the stack watermark's deepest
};

// Every stride-th record through process_frame, into the digest and the totals.
void process_records(std::uint32_t count, bool with_odometry, const Options& o, Digest* digest, Totals* totals) {
  const std::size_t state_bytes =
      4 * (bench::kFramePackStateWords + (with_odometry ? bench::kFramePackOdometryWords : 0));
  for (std::uint32_t i = 0; i < count; ++i) {
    if (!read_exactly(g_state, state_bytes) || !read_exactly(&g_record.frame, sizeof(Frame))) {
      fail("frame pack ends early", 1);
    }
    if (i % static_cast<std::uint32_t>(o.stride) != 0) continue;
    bench::decode_state(g_state, &g_record);
    FrameInput input{};
    input.head = g_record.head();
    input.legs = g_record.legs;
    input.odometry = with_odometry ? bench::decode_odometry(g_state + 4 * bench::kFramePackStateWords)
                                   : Odometry{0, 60 * kMmOne, angle_from_deg(totals->processed % 2 == 0 ? 5 : -5)};
    const Call call = call_process_frame(g_record.frame, input, g_settings[g_record.kind == CameraKind::thesis ? 1 : 0],
                                         &g_filter, &g_workspace, &g_result, o.measure_stack);
    const Status s = call.status;
    if (call.stack > totals->deepest) totals->deepest = call.stack;
    if (s == Status::domain_error) {
      ++totals->domain_errors;
    } else if (s != Status::ok) {
      fail(status_name(s), 1);
    }
    ++totals->processed;
    totals->camera_failures += g_result.camera != Status::ok;
    totals->line_readings += g_result.readings.line_count;
    totals->robots += g_result.robots.count;
    digest->add(s);
    digest_result(g_result, digest);
  }
}

// On stdout: the totals, the last estimate and the digest.
void report(const Totals& t, const Digest& digest) {
  put_line("frames", t.processed);
  put_line("camera_failures", t.camera_failures);
  put_line("line_readings", t.line_readings);
  put_line("robots", t.robots);
  put_line("domain_errors", t.domain_errors);
  put_line("resets", g_filter.resets);
  const PoseEstimate& e = g_result.step.estimate;
  put_line("estimate_x_mm_q4", e.mean.x);
  put_line("estimate_y_mm_q4", e.mean.y);
  put("digest ");
  put_hex(digest.h);
  put("\n");
  flush();
}

// On stderr: start-up differs between C libraries, the results must not.
void report_resources(const Options& o, const Totals& t) {
  const HeapCount heap = heap_count();
  g_out_used = 0;
  put("turf_firmware: heap: ");
  put_dec(static_cast<std::int64_t>(heap.calls));
  put(" requests (");
  put_dec(static_cast<std::int64_t>(heap.bytes));
  put(" bytes) before main(), none after\n");
  if (o.measure_stack) {
    put("turf_firmware: stack: ");
    put_dec(static_cast<std::int64_t>(t.deepest));
    put(" bytes written below process_frame's caller at the deepest (watermark)\n");
  }
  (void)!write(2, g_out, g_out_used);
  g_out_used = 0;
}

}  // namespace

int main(int argc, char** argv) {
  close_heap();
  const Options o = parse_options(argc, argv);
  if (o.try_malloc) {
    void* volatile p = std::malloc(16);  // aborts: the heap is closed
    (void)p;
    fail("malloc after start-up returned", 1);
  }
  bool with_odometry = false;
  const std::uint32_t count = read_header(&with_odometry);
  if (make_frame_settings(CameraKind::pinhole, &g_settings[0]) != Status::ok ||
      make_frame_settings(CameraKind::thesis, &g_settings[1]) != Status::ok ||
      init_uniform(1, o.params, &g_filter) != Status::ok) {
    fail("start-up refused", 1);
  }
  Digest digest;
  Totals totals;
  process_records(count, with_odometry, o, &digest, &totals);
  for (const Particle& p : g_filter.particles) {
    digest.add(p.pose.x);
    digest.add(p.pose.y);
    digest.add(p.pose.theta.bam);
    digest.add(p.weight);
  }
  report(totals, digest);
  report_resources(o, totals);
  return 0;
}
