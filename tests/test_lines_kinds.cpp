// Which line is it (docs/lines.md, "Kind"): walls and painted
// lines of the noisy corpus (build/corpus, seed 1), each with the kind the
// band rule must give, and the thesis's rule on the same frames where it
// fails. Truth distances are the frames' side files (docs/accuracy.md).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "corpus_files.hpp"
#include "turf/lines.hpp"

namespace turf {
namespace {

struct Seen {
  LineResult result;
  std::string error;
};

// The corpus frame through extract_lines with the robot's camera reading.
std::unique_ptr<Seen> see(const std::string& name, const LineParams& params) {
  auto seen = std::make_unique<Seen>();
  auto file = std::make_unique<testing::CorpusFile>();
  if (!testing::load_corpus_file(testing::kCorpusDir, name, file.get(), &seen->error)) return seen;
  CameraModel model{};
  CameraTransform transform{};
  auto workspace = std::make_unique<LineWorkspace>();
  if (make_camera_model(kErs1100Camera, file->kind, &model) != Status::ok ||
      camera_transform(kErs1100, host::head_angles(file->reading), host::leg_heights(file->reading), &transform) !=
          Status::ok ||
      extract_lines(file->frame, transform, model, params, workspace.get(), &seen->result) != Status::ok) {
    seen->error = name + ": the wall/line step failed";
  }
  return seen;
}

// The usable segments of a kind whose lambda is within 60 mm of `lambda_mm`.
int usable(const LineResult& r, LineKind kind, double lambda_mm) {
  int n = 0;
  for (int k = 0; k < r.count; ++k) {
    const LineObservation& o = r.observations[k];
    n += o.status == Status::ok && r.segments[k].kind == kind && std::fabs(o.lambda / 16.0 - lambda_mm) < 60;
  }
  return n;
}

TEST(LineKinds, AWallsFootIsAWall) {
  // The touch wall 400 mm ahead, seen at an angle: white rises to the border.
  const auto s = see("touch_d0400_t-15_p-30", kDefaultLineParams);
  ASSERT_TRUE(s->error.empty()) << s->error;
  EXPECT_EQ(usable(s->result, LineKind::wall, 400), 1);
  EXPECT_FALSE(s->result.painted.paired);
}

TEST(LineKinds, ANearPaintedLineIsOneLineAtItsCentre) {
  // Exp. 1's penalty line, both edges in view (centre 400 mm; this frame's
  // camera reading puts it at 377).
  const auto s = see("line400_t-15_p+00", kDefaultLineParams);
  ASSERT_TRUE(s->error.empty()) << s->error;
  EXPECT_EQ(usable(s->result, LineKind::line, 400), 2);
  ASSERT_TRUE(s->result.painted.paired);
  EXPECT_NEAR(s->result.painted.lambda / 16.0, 400, 30);
  // The thesis's rule cannot tell: fewer than 1000 carpet pixels beyond the line.
  const auto thesis = see("line400_t-15_p+00", kThesisLineParams);
  EXPECT_EQ(usable(thesis->result, LineKind::unknown, 400), 2);
}

TEST(LineKinds, AFarPaintedLineIsStillALine) {
  // Both edges of a line 1 m away (1005 and 1030 mm): sub-pixel bands.
  const auto s = see("random_0974", kDefaultLineParams);
  ASSERT_TRUE(s->error.empty()) << s->error;
  EXPECT_EQ(usable(s->result, LineKind::line, 1017), 2);
  EXPECT_EQ(usable(s->result, LineKind::wall, 1017), 0);
}

TEST(LineKinds, ALineAtTheTopOfTheImageIsUnknownNotAWall) {
  // The penalty line's near edge along the image's top border: nothing shows
  // whether carpet follows. The thesis's rule calls it a wall.
  const auto s = see("table51_d250_p+15_t-25", kDefaultLineParams);
  ASSERT_TRUE(s->error.empty()) << s->error;
  ASSERT_GE(s->result.count, 1);
  EXPECT_EQ(usable(s->result, LineKind::unknown, 400), 1);
  EXPECT_EQ(usable(s->result, LineKind::wall, 400), 0);
  const auto thesis = see("table51_d250_p+15_t-25", kThesisLineParams);
  EXPECT_GE(usable(thesis->result, LineKind::wall, 400), 1);
}

TEST(LineKinds, ALineBehindARobotIsALine) {
  // Table 5.1: two robots 100 mm before the penalty line hide part of it.
  const auto s = see("table51_d100_p+00_t-15", kDefaultLineParams);
  ASSERT_TRUE(s->error.empty()) << s->error;
  EXPECT_EQ(usable(s->result, LineKind::line, 400), 2);
  EXPECT_EQ(usable(s->result, LineKind::wall, 400), 0);
  EXPECT_TRUE(s->result.painted.paired);
}

TEST(LineKinds, ASegmentShorterThanTheMinimumIsNotUsable) {
  LineParams params = kDefaultLineParams;
  params.min_length = 1000 * kMmOne;  // longer than any segment of this frame on the field
  const auto s = see("table51_none_p+00_t-15", params);
  ASSERT_TRUE(s->error.empty()) << s->error;
  ASSERT_GE(s->result.count, 1);
  for (int k = 0; k < s->result.count; ++k) {
    EXPECT_EQ(s->result.observations[k].status, Status::too_short);
    EXPECT_EQ(s->result.segments[k].kind, LineKind::unknown);  // nothing to measure the band against
  }
  EXPECT_FALSE(s->result.painted.paired);
  params.min_length = 1000 * kMmOne + 1;
  EXPECT_EQ(check_line_params(params), Status::invalid_argument);
  params.min_length = -1;
  EXPECT_EQ(check_line_params(params), Status::invalid_argument);
}

}  // namespace
}  // namespace turf
