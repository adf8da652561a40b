// Fuzz target: the active head (head.hpp) from an arbitrary filter
// (parameters, particles and weights, positions anywhere) and arbitrary views
// (any bearings, distances, kinds, counts), and make_head_view from raw head
// angles, legs and looks.
// Properties: each status is from the documented set; a failed call leaves
// *out untouched; choose_head's status is invalid_argument exactly when the
// documented checks fail (view count, a view's shape, the filter's params),
// else domain_error exactly when the weights sum to 0, else ok; on ok the
// choice is a view with the greatest score, the lowest such index, every
// score within its bound (kHeadViewSamples samples, one wall/line and six
// landmarks each, each worth at most 2 x 32 bits), and a second call gives the
// same bits; a view make_head_view gives is one choose_head takes.
#include <cstdint>
#include <cstring>

#include "fuzz_input.hpp"
#include "turf/head.hpp"

namespace {

using namespace turf;

ParticleFilter g_filter;
FilterWorkspace g_workspace;
HeadView g_views[kMaxHeadViews + 1];

bool view_ok(const HeadView& v) {
  const std::uint32_t width = v.bearing_left.bam - v.bearing_right.bam;
  return width > 0 && width < 0x80000000u && v.line_near >= 0 && v.line_far >= v.line_near && v.landmark_near >= 0 &&
         v.landmark_far >= v.landmark_near;
}

void check_make_head_view(fuzz::Input* in) {
  CameraModel model{};
  const CameraKind kind = in->u8() % 2 == 0 ? CameraKind::pinhole : CameraKind::thesis;
  if (make_camera_model(kErs1100Camera, kind, &model) != Status::ok) return;
  const HeadAngles head = head_angles_from_deg_q16(in->in(-100 * 65536, 60 * 65536), in->in(-100 * 65536, 100 * 65536),
                                                   in->in(-40 * 65536, 40 * 65536));
  const LegHeights legs{in->in(0, 400 * kMmOne), in->in(0, 400 * kMmOne), in->in(0, 400 * kMmOne)};
  const std::uint8_t kinds = in->u8();
  const HeadLooks looks{(kinds & 1) != 0, (kinds & 2) != 0, (kinds & 4) != 0, in->in(-16, 10000 * kMmOne),
                        in->in(-16, 10000 * kMmOne), in->in(-16, 60000 * kMmOne)};
  HeadView v{};
  std::memset(&v, 0x5A, sizeof v);
  HeadView before = v;
  const Status s = make_head_view(kErs1100, model, head, legs, looks, &v);
  FUZZ_CHECK(fuzz::is_one_of(s, {Status::ok, Status::invalid_argument, Status::joint_out_of_range,
                                 Status::impossible_posture}));
  if (s != Status::ok) {
    FUZZ_CHECK(std::memcmp(&v, &before, sizeof v) == 0);
    return;
  }
  FUZZ_CHECK(view_ok(v));
  FUZZ_CHECK(v.line_far <= looks.line_far && v.landmarks == looks.landmarks);
  FUZZ_CHECK((!v.walls || looks.walls) && (!v.painted_lines || looks.painted_lines));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Input in(data, size);
  check_make_head_view(&in);

  g_filter.params = kDefaultFilterParams;
  if (in.u8() >= 200) g_filter.params.line_zeta_sd_scale = static_cast<uq16>(in.u32());
  const std::uint8_t weights = in.u8();
  const std::int32_t reach = in.in(0, kPoseLimit);
  for (Particle& p : g_filter.particles) {
    p.pose = Pose{in.in(-reach, reach), in.in(-reach, reach), Angle{in.u32()}};
    p.weight = weights < 32 ? 0u : weights < 128 ? in.u32() >> (in.u8() % 32) : 1u;
  }
  const std::int32_t count = static_cast<std::int32_t>(in.u8() % (kMaxHeadViews + 2));
  bool views_ok = true;
  for (std::int32_t v = 0; v < count; ++v) {
    HeadView& h = g_views[v];
    h.bearing_right = Angle{in.u32()};
    h.bearing_left = Angle{in.u8() < 16 ? in.u32() : h.bearing_right.bam + 1u + in.u32() % 0x7FFFFFFEu};
    const std::uint8_t kinds = in.u8();
    h.walls = (kinds & 1) != 0, h.painted_lines = (kinds & 2) != 0, h.landmarks = (kinds & 4) != 0;
    h.line_near = in.in(-16, 10000 * kMmOne), h.line_far = in.in(-16, 10000 * kMmOne);
    h.landmark_near = in.in(-16, 10000 * kMmOne), h.landmark_far = in.in(-16, 60000 * kMmOne);
    views_ok = views_ok && view_ok(h);
  }
  std::uint64_t total = 0;
  for (const Particle& p : g_filter.particles) total += p.weight;

  HeadChoice a{}, b{};
  a.view = -77;
  const Status s = choose_head(g_filter, g_views, count, &g_workspace, &a);
  const bool args_ok = count >= 1 && count <= kMaxHeadViews && views_ok &&
                       check_filter_params(g_filter.params) == Status::ok;
  FUZZ_CHECK(s == (!args_ok ? Status::invalid_argument : total == 0 ? Status::domain_error : Status::ok));
  if (s != Status::ok) {
    FUZZ_CHECK(a.view == -77);
    return 0;
  }
  FUZZ_CHECK(choose_head(g_filter, g_views, count, &g_workspace, &b) == Status::ok);
  FUZZ_CHECK(a.view == b.view && a.view_count == count && a.view >= 0 && a.view < count);
  for (std::int32_t v = 0; v < count; ++v) {
    FUZZ_CHECK(a.score[v] == b.score[v]);
    FUZZ_CHECK(a.score[v] <= std::uint32_t{kHeadViewSamples} * 7 * 64 * 256);
    FUZZ_CHECK(a.score[v] < a.score[a.view] || (a.score[v] == a.score[a.view] && v >= a.view));
  }
  return 0;
}
