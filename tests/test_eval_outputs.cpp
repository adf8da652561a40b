// The host side's formats (src/host/json, src/eval/stats, table, parallel):
// what every command and campaign prints, and runs that do not depend on
// the number of jobs.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "eval/parallel.hpp"
#include "eval/return_experiment.hpp"
#include "eval/stats.hpp"
#include "eval/table.hpp"
#include "host/camera_state.hpp"
#include "host/json.hpp"

namespace turf {
namespace {

using host::Json;

TEST(HostJson, StrictParsingSaysWhereAndWhy) {
  Json j = true;
  std::string error;
  EXPECT_FALSE(host::parse_json("{\"a\": 1,\n \"a\": 2}", &j, &error));
  EXPECT_EQ(error, "line 2, column 5: duplicate key \"a\"");
  EXPECT_TRUE(j.is_boolean());  // untouched
  EXPECT_FALSE(host::parse_json("[1e999]", &j, &error));
  EXPECT_NE(error.find("number overflow"), std::string::npos);
  EXPECT_FALSE(host::parse_json(std::string(65, '[') + std::string(65, ']'), &j, &error));
  EXPECT_NE(error.find("nesting too deep"), std::string::npos);
  EXPECT_TRUE(host::parse_json(std::string(64, '[') + std::string(64, ']'), &j, &error)) << error;
  EXPECT_FALSE(host::parse_json("[1] 2", &j, &error));
  EXPECT_FALSE(host::parse_json("{\"a\": 1} // no comments", &j, &error));
  EXPECT_TRUE(host::parse_json("{\"a\": {\"b\": 1}, \"b\": 2}", &j, &error)) << error;  // one key per object
}

TEST(HostJson, MembersAndNumbersAsTheFilesHaveThem) {
  Json j;
  std::string error;
  ASSERT_TRUE(host::parse_json("{\"x\": 1.5, \"n\": 3, \"s\": \"t\"}", &j, &error));
  double v = 0;
  EXPECT_TRUE(host::number_member(j, "x", &v));
  EXPECT_EQ(v, 1.5);
  EXPECT_TRUE(host::number_member(j, "n", &v));
  EXPECT_EQ(v, 3);
  EXPECT_FALSE(host::number_member(j, "s", &v));
  EXPECT_FALSE(host::number_member(j, "none", &v));
  EXPECT_EQ(host::member(Json::array(), "x"), nullptr);
  // Insertion order kept; NaN as null; bytes that are not UTF-8 replaced, not thrown.
  const Json out = {{"z", 1}, {"a", std::nan("")}, {"m", std::string("a\xff")}};
  EXPECT_EQ(host::dump_json(out), "{\"z\":1,\"a\":null,\"m\":\"a\xef\xbf\xbd\"}");
}

TEST(HostCameraState, UnitsToTheCoresFormatsOrARefusal) {
  Angle a{0};
  EXPECT_TRUE(host::degrees_to_angle(-15, &a));
  EXPECT_EQ(angle_to_deg_q16(a), -15 * 65536);
  EXPECT_FALSE(host::degrees_to_angle(32768, &a));
  EXPECT_FALSE(host::degrees_to_angle(std::nan(""), &a));
  std::int32_t q16 = 7;
  EXPECT_TRUE(host::degrees_to_q16(0.5 / 65536, &q16));  // ties round up
  EXPECT_EQ(q16, 1);
  mm_q4 mm = 0;
  EXPECT_TRUE(host::millimetres_to_q4(-1.0 / 32, &mm));
  EXPECT_EQ(mm, 0);
  host::CameraState s{-15, 0, 0, {{80, 75, 125}}};
  HeadAngles head{};
  LegHeights legs{};
  const char* why = nullptr;
  EXPECT_TRUE(host::to_core_camera(s, &head, &legs, &why));
  EXPECT_EQ(legs.h3, 125 * kMmOne);
  s.legs_mm[1] = 1e12;
  EXPECT_FALSE(host::to_core_camera(s, &head, &legs, &why));
  EXPECT_STREQ(why, "leg heights out of range");
  EXPECT_EQ(host::leg_heights(s).h2, 0);                      // what does not fit is zero ...
  EXPECT_EQ(host::leg_heights(s).h1, 80 * kMmOne);            // ... the rest converted
  EXPECT_EQ(angle_to_deg_q16(host::head_angles(s).tilt), -15 * 65536);
}

TEST(EvalStats, StatisticsAndTheirFormats) {
  eval::Stat s;
  EXPECT_TRUE(std::isnan(s.mean()));
  s.add(1);
  EXPECT_TRUE(std::isnan(s.sd()));
  s.add(3);
  EXPECT_EQ(s.mean(), 2);
  EXPECT_DOUBLE_EQ(s.sd(), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s.rms(), std::sqrt(5.0));
  EXPECT_EQ(eval::fmt(-0.04, 1), "0.0");  // no "-0"
  EXPECT_EQ(eval::fmt(-0.06, 1), "-0.1");
  EXPECT_EQ(eval::fmt(std::nan(""), 2), "-");
  EXPECT_EQ(eval::percent(1, 3), "33%");
  EXPECT_EQ(eval::percent(1, 3, 1), "33.3%");
  EXPECT_EQ(eval::percent(1, 0), "-");
  EXPECT_EQ(host::dump_json(eval::num(2.00004)), "2");  // 1e-4, whole numbers whole
  EXPECT_EQ(host::dump_json(eval::num(2.00006)), "2.0001");
  EXPECT_TRUE(eval::num(INFINITY).is_null());
  EXPECT_EQ(host::dump_json(eval::stat_json(s)), "{\"n\":2,\"mean\":2,\"sd\":1.4142}");
  EXPECT_TRUE(eval::share(1, 0).is_null());
}

TEST(EvalTable, MarkdownAndCsvFromTheSameRows) {
  eval::Table t({"a", "b", "c"});
  t.row({"1", "", "3"}).row({"x", "y", "z"});
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.markdown(), "| a | b | c |\n|---|---|---|\n| 1 | | 3 |\n| x | y | z |\n");
  EXPECT_EQ(t.csv(), "a,b,c\n1,,3\nx,y,z\n");
}

TEST(EvalParallel, EveryRunOnceWhateverTheJobs) {
  for (int jobs : {1, 2, 5}) {
    std::vector<int> slots(37, 0);
    std::atomic<int> calls{0};
    int last = 0;
    eval::run_parallel(
        37, jobs,
        [&](int i) {
          slots[static_cast<std::size_t>(i)] += i + 1;
          ++calls;
        },
        [&](int finished) {
          EXPECT_EQ(finished, last + 1);
          last = finished;
        });
    EXPECT_EQ(calls, 37);
    EXPECT_EQ(last, 37);
    for (std::size_t i = 0; i < slots.size(); ++i) EXPECT_EQ(slots[i], static_cast<int>(i) + 1) << jobs;
  }
}

TEST(EvalReturn, TheSameRunsOnOneJobAndOnThree) {
  eval::ReturnExperiment e;
  e.runs = 4;
  e.options.seed = 7;
  std::vector<sim::ReturnRun> one, three;
  eval::Failure f;
  e.jobs = 1;
  ASSERT_TRUE(eval::run_return_experiment(e, &one, &f)) << f.error;
  e.jobs = 3;
  ASSERT_TRUE(eval::run_return_experiment(e, &three, &f)) << f.error;
  const eval::ReturnSummary s = eval::summarize(one);
  EXPECT_EQ(host::dump_json(eval::return_json(e, one, s)),
            host::dump_json(eval::return_json(e, three, eval::summarize(three))));
  EXPECT_EQ(s.e_x.n(), 4);
  for (int r = 0; r < 4; ++r) EXPECT_EQ(one[static_cast<std::size_t>(r)].run, r);
  EXPECT_EQ(eval::return_csv(one).substr(0, 8), "run,fina");
}

}  // namespace
}  // namespace turf
