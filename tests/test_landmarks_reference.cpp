// The landmark reference against the renderer's truth on the clean corpus
// (build/corpus-clean: the camera reading is the true camera) and, printed
// only, on the corpus with noise (every frame on the host, every 10th under
// qemu): each usable sighting names a pillar the renderer put in view, and its
// distance and bearing by each rule of docs/landmarks.md ("Why the apparent
// height") are those of the true pose.
// The core follows the reference (tests/test_landmarks_differential.cpp), so
// this is the step's accuracy as well as a check of the reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "corpus_files.hpp"
#include "reference/landmarks.hpp"
#include "sim/world.hpp"

namespace turf {
namespace {

constexpr const char* kCleanCorpus = "build/corpus-clean";
constexpr int kRuleCount = 4;
constexpr ref::LandmarkDistanceRule kRules[kRuleCount] = {
    ref::LandmarkDistanceRule::height, ref::LandmarkDistanceRule::boundary, ref::LandmarkDistanceRule::width,
    ref::LandmarkDistanceRule::centres};
constexpr const char* kRuleNames[kRuleCount] = {"height", "boundary", "width", "centres"};

// The errors of one rule against the truth.
struct Errors {
  std::vector<double> relative, bearing_deg;
  double signed_sum = 0;  // of the relative errors: the rule's bias
  double worst_relative = 0;
  std::string worst_at;
};

// The value below which `share` of them lie (0 for none).
double quantile(std::vector<double> v, double share) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(share * static_cast<double>(v.size() - 1))];
}

double worst(const std::vector<double>& v) { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }

// The names of the pillars the renderer saw in the frame.
std::vector<std::string> truth_names(const host::Json& side) {
  std::vector<std::string> names;
  for (const host::Json& l : side.at("truth").at("landmarks")) names.push_back(l.at("name").get<std::string>());
  return names;
}

void check_frame(const testing::CorpusFile& file, Errors (&errors)[kRuleCount], long* named) {
  const host::Json& pose = file.side.at("truth").at("pose");
  const sim::FieldPose truth{pose.at("x_mm").get<double>(), pose.at("y_mm").get<double>(),
                             pose.at("theta_deg").get<double>()};
  const std::vector<std::string> seen = truth_names(file.side);
  ref::Transform t{};
  ASSERT_EQ(ref::camera_transform(kErs1100, host::head_angles(file.reading), host::leg_heights(file.reading), &t),
            Status::ok);
  for (int rule = 0; rule < kRuleCount; ++rule) {
    const ref::LandmarksD r = ref::extract_landmarks(file.frame, t, kErs1100Camera, file.kind, kRules[rule]);
    for (const ref::SightingD& s : r.sightings.sightings) {
      if (s.status != Status::ok) continue;
      const Landmark& l = kLandmarks[s.landmark];
      if (rule == 0) {
        ASSERT_TRUE(std::find(seen.begin(), seen.end(), l.name) != seen.end())
            << file.name << ": " << l.name << " is not in view";
        ++*named;
      }
      double xr = 0, yr = 0;
      sim::field_to_robot(truth, l.x / 65536.0, l.y / 65536.0, &xr, &yr);
      const double rel = std::fabs(s.distance_mm / std::hypot(xr, yr) - 1);
      errors[rule].signed_sum += s.distance_mm / std::hypot(xr, yr) - 1;
      errors[rule].relative.push_back(rel);
      errors[rule].bearing_deg.push_back(
          std::fabs(std::remainder(s.bearing_deg - std::atan2(-xr, yr) * 180 / M_PI, 360.0)));
      if (rel > errors[rule].worst_relative) {
        errors[rule].worst_relative = rel;
        errors[rule].worst_at = file.name;
      }
    }
  }
}

void print_errors(const char* dir, const Errors (&errors)[kRuleCount]) {
  std::printf("  %s, relative distance error (mean signed; |.| median, 90%%, worst) and bearing error (median, "
              "worst):\n",
              dir);
  for (int rule = 0; rule < kRuleCount; ++rule) {
    const Errors& e = errors[rule];
    std::printf("    %-8s %zu readings: %+.4f; %.4f %.4f %.4f (%s); %.3f %.3f deg\n", kRuleNames[rule],
                e.relative.size(), e.relative.empty() ? 0.0 : e.signed_sum / static_cast<double>(e.relative.size()),
                quantile(e.relative, 0.5), quantile(e.relative, 0.9), e.worst_relative, e.worst_at.c_str(),
                quantile(e.bearing_deg, 0.5), worst(e.bearing_deg));
  }
}

// Bounds of the height rule on the clean corpus, about 1.5x what the host
// measures (printed): median 0.020, 90% 0.066. The worst (0.42) is a pillar
// whose bottom band a wall hides in part (table51_d150_p-60_t+15: 3 of its 6
// rows seen, the widths agree), so only the shares are bounded.
constexpr double kHeightMedian = 0.03, kHeight90 = 0.10, kHeightWorstBearingDeg = 1.0;

TEST(LandmarksReference, ReadingsAreThoseOfTheTruePose) {
  for (const char* dir : {kCleanCorpus, testing::kCorpusDir}) {
    std::vector<std::string> names;
    std::string error;
    ASSERT_TRUE(testing::corpus_names(dir, &names, &error)) << error;
    auto file = std::make_unique<testing::CorpusFile>();
    Errors errors[kRuleCount];
    long named = 0;
    for (std::size_t i = 0; i < names.size(); i += static_cast<std::size_t>(testing::corpus_stride())) {
      ASSERT_TRUE(testing::load_corpus_file(dir, names[i], file.get(), &error)) << error;
      ASSERT_NO_FATAL_FAILURE(check_frame(*file, errors, &named));
    }
    print_errors(dir, errors);
    EXPECT_GT(named * testing::corpus_stride(), 300) << dir;
    if (dir != kCleanCorpus) continue;  // with noise in the reading: printed only
    EXPECT_LE(quantile(errors[0].relative, 0.5), kHeightMedian);
    EXPECT_LE(quantile(errors[0].relative, 0.9), kHeight90);
    EXPECT_LE(worst(errors[0].bearing_deg), kHeightWorstBearingDeg);
  }
}

}  // namespace
}  // namespace turf
