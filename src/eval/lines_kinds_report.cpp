// The kinds experiment (lines_experiment.hpp; docs/accuracy.md, "Which line
// is it"): every usable segment of every frame, matched to the truth as the
// other experiments match (lines_matching.hpp), counted by the kind the
// wall/line step gave it against the kind of what it measures.
#include <algorithm>

#include "eval/lines_experiment.hpp"
#include "eval/table.hpp"

namespace turf {
namespace eval {

namespace {

constexpr int kBeyond = static_cast<int>(kKindRangeMm);  // the band key of every distance beyond the range

void add(LineKind said, LineKind truth, KindTally* t) {
  if (said == LineKind::unknown) {
    ++t->unknown;
  } else if (said == truth) {
    ++t->right;
  } else {
    ++t->wrong;
  }
}

void add(LineKind said, LineKind truth, KindRow* r) {
  add(said, truth, truth == LineKind::wall ? &r->wall : &r->line);
  add(said, truth, &r->all);
}

std::string band_name(int lower) {
  return lower >= kKindRangeMm ? "> " + cell(static_cast<int>(kKindRangeMm))
                               : cell(lower) + "-" + cell(lower + static_cast<int>(kKindBandMm));
}

std::string tally_cell(const KindTally& t) { return cell(t.right) + " / " + cell(t.wrong) + " / " + cell(t.unknown); }

// The goals (issue 21): the right kind >= 98 % of the segments given one,
// unknown <= 10 % and a wrong kind <= 1 % of all.
struct KindGoals {
  bool right, unknown, wrong;
};
KindGoals kind_goals(const KindTally& t) {
  return {t.right * 100 >= 98 * (t.right + t.wrong), t.unknown * 10 <= t.total(), t.wrong * 100 <= t.total()};
}

Json tally_json(const KindTally& t) {
  return Json{{"right", t.right}, {"wrong", t.wrong}, {"unknown", t.unknown}, {"total", t.total()}};
}

Json row_json(const KindRow& r) {
  return Json{{"wall", tally_json(r.wall)}, {"line", tally_json(r.line)}, {"all", tally_json(r.all)}};
}

}  // namespace

KindsSummary summarize_kinds(const LinesExperiment& e) {
  KindsSummary s;
  for (const LinesView& v : e.views) {
    for (const KeptSegment& k : v.kept) {
      if (!k.matched) {
        ++s.unmatched[static_cast<int>(k.kind)];
        continue;
      }
      const LineKind truth = k.truth.kind == "wall" ? LineKind::wall : LineKind::line;
      if (k.truth.lambda_mm > kKindRangeMm) {
        add(k.kind, truth, &s.by_band[kBeyond]);
        continue;
      }
      const int band = static_cast<int>(k.truth.lambda_mm / kKindBandMm) * static_cast<int>(kKindBandMm);
      add(k.kind, truth, &s.by_band[std::min(band, kBeyond - static_cast<int>(kKindBandMm))]);  // 1500 itself: the last
      add(k.kind, truth, &s.within);
    }
  }
  return s;
}

void kinds_json(const LinesExperiment& e, Json* out) {
  const KindsSummary s = summarize_kinds(e);
  Json rows = Json::array();
  for (const auto& b : s.by_band) {
    Json row = row_json(b.second);
    row["from_mm"] = b.first;
    row["to_mm"] = b.first >= kKindRangeMm ? Json() : Json(b.first + static_cast<int>(kKindBandMm));
    rows.push_back(std::move(row));
  }
  (*out)["bands"] = std::move(rows);
  (*out)["within_range"] = row_json(s.within);
  (*out)["range_mm"] = kKindRangeMm;
  (*out)["unmatched"] = {{"wall", s.unmatched[0]}, {"line", s.unmatched[1]}, {"unknown", s.unmatched[2]}};
  const KindGoals g = kind_goals(s.within.all);
  (*out)["goals"] = {{"right_kind_98_percent_of_typed", g.right},
                     {"unknown_at_most_10_percent", g.unknown},
                     {"wrong_at_most_1_percent", g.wrong}};
}

std::string kinds_markdown(const LinesExperiment& e) {
  const KindsSummary s = summarize_kinds(e);
  Table t({"truth distance [mm]", "walls: right / wrong / unknown", "painted lines: right / wrong / unknown",
           "all: right", "wrong", "unknown"});
  const auto row = [&t](const std::string& name, const KindRow& r) {
    const KindTally& a = r.all;
    t.row({name, tally_cell(r.wall), tally_cell(r.line), percent(a.right, a.total(), 1),
           percent(a.wrong, a.total(), 1), percent(a.unknown, a.total(), 1)});
  };
  for (const auto& b : s.by_band) {
    if (b.first < kBeyond) row(band_name(b.first), b.second);
  }
  row("**up to " + cell(static_cast<int>(kKindRangeMm)) + "**", s.within);
  if (s.by_band.count(kBeyond) != 0) row(band_name(kBeyond), s.by_band.at(kBeyond));
  const KindGoals g = kind_goals(s.within.all);
  const KindTally& a = s.within.all;
  return "**kinds (every frame), " + std::string(e.clean ? "clean corpus" : "thesis-like noise") + ", " +
         (e.options.thesis_rules ? "thesis" : "default") + " rules**: " + cell(static_cast<int>(e.views.size())) +
         " frames; usable segments matched to a wall or a painted line, by the truth's distance. Up to " +
         cell(static_cast<int>(kKindRangeMm)) + " mm: right " + percent(a.right, a.right + a.wrong, 1) +
         " of those given a kind (>= 98 %: " + goal(g.right) + "), unknown " + percent(a.unknown, a.total(), 1) +
         " (<= 10 %: " + goal(g.unknown) + "), wrong " + percent(a.wrong, a.total(), 1) + " (<= 1 %: " +
         goal(g.wrong) + "). Unmatched (a robot, clutter, a poor fit), said wall / line / unknown: " +
         cell(s.unmatched[0]) + " / " + cell(s.unmatched[1]) + " / " + cell(s.unmatched[2]) + ".\n\n" + t.markdown();
}

std::string kinds_csv(const LinesExperiment& e) {
  const KindsSummary s = summarize_kinds(e);
  Table t({"from_mm", "to_mm", "wall_right", "wall_wrong", "wall_unknown", "line_right", "line_wrong",
           "line_unknown"});
  for (const auto& b : s.by_band) {
    const KindRow& r = b.second;
    t.row({cell(b.first), b.first >= kKindRangeMm ? "" : cell(b.first + static_cast<int>(kKindBandMm)),
           cell(r.wall.right), cell(r.wall.wrong), cell(r.wall.unknown), cell(r.line.right), cell(r.line.wrong),
           cell(r.line.unknown)});
  }
  return t.csv();
}

}  // namespace eval
}  // namespace turf
