// The right-hand corner: a mirrored design file analyses to the same numbers with the per-side
// signs, its points come back on the right, and a corner on the wrong side is an error.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/input_error.hpp"
#include "slasim/io/loads_reader.hpp"
#include "slasim/studies.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using nlohmann::json;

// The design file with every point mirrored to the right-hand corner (slasim x -> -x, or
// ISO y -> -y) and declared as such.
json mirroredFile(const std::string& example) {
  const Design d = test::example(example);
  json j = json::parse(io::designFileText(d));
  const int lateral = d.frame == Frame::Slasim ? 0 : 1;
  auto flip = [&](json& p) { p[lateral] = -p[lateral].get<double>(); };
  for (auto& [name, xyz] : j["hardpoints"].items()) flip(xyz);
  if (j.contains("actuation")) {
    json& a = j["actuation"];
    for (const char* part : {"rod", "spring", "anti_roll_bar"}) {
      if (!a.contains(part)) continue;
      for (auto& [key, value] : a[part].items()) {
        if (key == "axis") {
          flip(value[0]);
          flip(value[1]);
        } else if (value.is_array()) {
          flip(value);
        }
      }
    }
    if (a.contains("rocker")) {
      flip(a["rocker"]["axis"][0]);
      flip(a["rocker"]["axis"][1]);
    }
  }
  j["side"] = "right";
  return j;
}

class RightHandCorner : public ::testing::TestWithParam<const char*> {};

TEST_P(RightHandCorner, AnalysesToTheSameNumbersWithItsPointsOnTheRight) {
  const Design left = test::example(GetParam());
  const Design right = io::parseDesign(mirroredFile(GetParam()).dump(), "right.json");
  EXPECT_EQ(right.side, Side::Right);
  const Analysis a = analyze(left), b = analyze(right);
  const json ja = io::analysisToJson(left, a), jb = io::analysisToJson(right, b);
  // Every per-side number keeps its ISO meaning for its side: the same values.
  for (const char* key : {"camber", "toe", "caster", "kingpin_inclination", "scrub_radius", "spindle_length", "mechanical_trail",
                          "roll_center_height", "kinematic_roll_center_height"})
    EXPECT_NEAR(jb["static"][key].get<double>(), ja["static"][key].get<double>(), 1e-12) << key;
  EXPECT_EQ(ja["summary"].dump(), jb["summary"].dump());
  for (std::size_t k = 0; k < ja["sweep"].size(); ++k) {
    for (const char* key : {"camber", "toe", "track_change"})
      EXPECT_NEAR(jb["sweep"][k][key].get<double>(), ja["sweep"][k][key].get<double>(), 1e-12);
    // Points come back in the file's frame, on the right.
    const int lateral = left.frame == Frame::Slasim ? 0 : 1;
    const json& pa = ja["sweep"][k]["points"]["wheel_center"];
    const json& pb = jb["sweep"][k]["points"]["wheel_center"];
    EXPECT_NEAR(pb[lateral].get<double>(), -pa[lateral].get<double>(), 1e-12);
    EXPECT_LT(pb[lateral].get<double>(), 0.0);
  }
  // The written design file is a right-hand corner again, on the right.
  const json again = json::parse(io::designFileText(right));
  EXPECT_EQ(again["side"], "right");
  EXPECT_LT(again["hardpoints"]["wheel_center"][left.frame == Frame::Slasim ? 0 : 1].get<double>(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Examples, RightHandCorner,
                         ::testing::Values("fsae_baseline", "fsae_baseline_iso_mm", "rear_inboard_drive", "fsae_pushrod"), test::ExampleName());

TEST(Side, SteerMetricsOfARightHandDesignAreItsOwnCorners) {
  // The corner metrics of the steer sweep are the design's own corner: the right corner at rack
  // r is the left one at -r.
  const Analysis a = analyze(test::example("fsae_baseline"));
  const Analysis b = analyze(io::parseDesign(mirroredFile("fsae_baseline").dump(), "right.json"));
  const auto& pa = a.result(Motion::Steer)->sweep.positions;
  const auto& pb = b.result(Motion::Steer)->sweep.positions;
  for (std::size_t k = 0; k < pa.size(); ++k) {
    EXPECT_NEAR(pb[k].metrics[Metric::Camber], pa[pa.size() - 1 - k].metrics[Metric::Camber], 1e-12);
    EXPECT_NEAR(pb[k].metrics[Metric::SteerLeft], pa[k].metrics[Metric::SteerLeft], 1e-12);  // the axle is the same axle
  }
  // --rack R on a right-hand corner holds its own tie rod displaced by R.
  const Analysis rb = analyze(io::parseDesign(mirroredFile("fsae_baseline").dump(), "right.json"), AnalyzeOptions{0.5});
  const Analysis ra = analyze(test::example("fsae_baseline"), AnalyzeOptions{-0.5});
  EXPECT_NEAR(rb.ride()[Metric::Toe], ra.ride()[Metric::Toe], 1e-12);
}

TEST(Side, LoadsOnTheSteerAndRollSweepsOfARightHandDesignAreItsOwnCorners) {
  // The mirrored example under the mirrored cases: its corner is the right wheel of the steer and
  // roll sweeps, which at rack q (roll phi) sits as the left-hand design's corner does at -q (-phi):
  // the same member forces with the positions in reverse order.
  json l = json::parse(io::designFileText(test::example("fsae_pushrod")));
  json r = mirroredFile("fsae_pushrod");
  l["loads"] = {{{"name", "steered"}, {"force", {-390, 260, -100}}, {"moment", {10, -200, 30}}, {"motion", "steer"}},
                {{"name", "rolled"}, {"force", {-390, 260, 0}}, {"motion", "roll"}}};
  r["loads"] = {{{"name", "steered"}, {"force", {390, 260, -100}}, {"moment", {10, 200, -30}}, {"motion", "steer"}},
                {{"name", "rolled"}, {"force", {390, 260, 0}}, {"motion", "roll"}}};
  const Design left = io::parseDesign(l.dump(), "left.json"), right = io::parseDesign(r.dump(), "right.json");
  const LoadsAnalysis a = io::loadsOf("left.json", left, analyze(left)), b = io::loadsOf("right.json", right, analyze(right));
  ASSERT_EQ(a.cases.size(), 2u);
  ASSERT_EQ(a.present, b.present);
  for (std::size_t k = 0; k < a.cases.size(); ++k) {
    const auto& pa = a.cases[k].positions;
    const auto& pb = b.cases[k].positions;
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
      const LoadPosition& x = pa[i];
      const LoadPosition& y = pb[pb.size() - 1 - i];
      EXPECT_NEAR(y.at, -x.at, 1e-12);
      EXPECT_NEAR(y.travel, x.travel, 1e-9);
      for (int m = 0; m < kMemberCount; ++m) {
        if (a.has(static_cast<Member>(m))) {
          EXPECT_NEAR(y.loads.force[m], x.loads.force[m], 1e-9 * 450) << kMemberNames[m] << " at " << x.at;
        }
      }
    }
  }
  EXPECT_GT(std::abs(a.cases[1].positions.front().loads[Member::DropLink]), 100.0);  // the bar is twisted at full roll
}

TEST(Side, ACornerOnTheWrongSideIsAnError) {
  json left_declared_right = json::parse(io::designFileText(test::example("fsae_baseline")));
  left_declared_right["side"] = "right";
  try {
    io::parseDesign(left_declared_right.dump(), "d.json");
    ADD_FAILURE() << "expected an error";
  } catch (const io::InputError& e) {
    EXPECT_CONTAINS(e.what(), "d.json: hardpoints.wheel_center: lies on the wrong side of the centreline for side \"right\"");
  }
  json right_undeclared = mirroredFile("fsae_baseline");
  right_undeclared.erase("side");
  try {
    io::parseDesign(right_undeclared.dump(), "d.json");
    ADD_FAILURE() << "expected an error";
  } catch (const io::InputError& e) {
    EXPECT_CONTAINS(e.what(), "for side \"left\" (a left corner has its wheel at x > 0 in the slasim frame); set \"side\"");
  }
}

// A study of a right-hand corner speaks the file's coordinates: the design's own lateral value,
// derivatives against finite differences of the mirrored file, a scan through the design value.
TEST(Side, StudiesOfARightHandCornerAreInTheFilesCoordinates) {
  const json file = mirroredFile("fsae_baseline");
  const Design right = io::parseDesign(file.dump(), "right.json");
  const std::vector<StatisticRef> stats = {{Motion::Heave, Metric::Camber, Statistic::Gain}};
  const double x = file["hardpoints"]["upper_front_inner"][0].get<double>();  // -8.27
  EXPECT_NEAR(scannedCoordinate(right, HardPoint::UpperFrontInner, 0), x, 1e-12);
  auto gainWith = [&](double value) {
    json f = file;
    f["hardpoints"]["upper_front_inner"][0] = value;
    return analyze(io::parseDesign(f.dump(), "f.json")).heave().gains[Metric::Camber];
  };
  const double h = 1e-5;
  const double fd = (gainWith(x + h) - gainWith(x - h)) / (2 * h);
  const std::optional<Sensitivity> s = sensitivity(right, stats);
  ASSERT_TRUE(s);
  const auto at = std::find(s->coordinates.begin(), s->coordinates.end(), "upper_front_inner.x");
  ASSERT_NE(at, s->coordinates.end());
  const double exact = s->jacobian[0][at - s->coordinates.begin()];
  EXPECT_NEAR(exact, fd, 1e-6);
  EXPECT_GT(std::abs(exact), 0.01);  // a real influence, so that its sign is tested
  const std::vector<ScanRow> rows = scan(right, stats, HardPoint::UpperFrontInner, 0, x - 0.5, x + 0.5, 2);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NEAR(rows[1].statistics[0], gainWith(x), 1e-12);
  EXPECT_NEAR(rows[2].statistics[0], gainWith(x + 0.5), 1e-12);
}

}  // namespace
}  // namespace slasim
