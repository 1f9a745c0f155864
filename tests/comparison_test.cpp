// compare(): two analysed designs side by side.
#include <fstream>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/comparison_writer.hpp"
#include "slasim/comparison.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

const ComparisonRow& row(const Comparison& c, ComparisonSection section, const std::string& name) {
  for (const ComparisonRow& r : c.rows)
    if (r.section == section && r.name == name) return r;
  throw std::runtime_error("no row " + name);
}

TEST(Comparison, ADesignWithItselfHasNoDifferences) {
  const Design d = test::example("fsae_pushrod");  // the most rows: actuation, steering, roll
  const Analysis a = analyze(d), b = analyze(d);
  const Comparison c = compare(d, a, d, b);
  EXPECT_EQ(c.differing(), 0u);
  // Every hard point the design gives (and its derived contact patch), each coordinate a row.
  std::size_t points = 0;
  for (const ComparisonRow& r : c.rows) {
    points += r.section == ComparisonSection::HardPoint;
    if (r.a) {
      ASSERT_TRUE(r.difference()) << r.name;
      EXPECT_EQ(*r.difference(), 0.0) << r.name;
    }
  }
  int given = 0;
  for (int i = 0; i < kHardPointCount; ++i) given += d.points.has(static_cast<HardPoint>(i)) || i == int(HardPoint::ContactPatch);
  EXPECT_EQ(points, 3u * given);
  EXPECT_TRUE(row(c, ComparisonSection::Static, "motion_ratio").a);
  EXPECT_TRUE(row(c, ComparisonSection::Summary, "roll_camber").a);
}

TEST(Comparison, BaselineAgainstTheImprovedDesign) {
  const Design da = test::example("fsae_baseline"), db = test::example("fsae_improved");
  const Analysis a = analyze(da), b = analyze(db);
  const Comparison c = compare(da, a, db, b);
  // The seed's Table 6 against Tables 4 and 5: camber at ride height 0 -> -1.469 deg.
  const ComparisonRow& camber = row(c, ComparisonSection::Static, "camber");
  EXPECT_NEAR(*camber.a, 0.0, 1e-9);
  EXPECT_NEAR(*camber.b, -1.469, 1e-3);
  EXPECT_TRUE(camber.differs());
  EXPECT_NEAR(*row(c, ComparisonSection::Summary, "camber_gain").difference(), -2.146 - -1.221, 2e-3);
  const ComparisonRow& moved = row(c, ComparisonSection::HardPoint, "upper_outer.y");
  EXPECT_DOUBLE_EQ(*moved.difference(), 16.85 - 14.85);
  EXPECT_FALSE(row(c, ComparisonSection::HardPoint, "upper_outer.x").differs());
  // The baseline has a steering block, the improved design none: a value only one side has.
  const ComparisonRow& ackermann = row(c, ComparisonSection::Summary, "ackermann_full_lock");
  EXPECT_TRUE(ackermann.a);
  EXPECT_FALSE(ackermann.b);
  EXPECT_TRUE(ackermann.differs());
  // 11 coordinates were moved by the seed's hand redesign.
  std::size_t moved_coordinates = 0;
  for (const ComparisonRow& r : c.rows) moved_coordinates += r.section == ComparisonSection::HardPoint && r.differs();
  EXPECT_EQ(moved_coordinates, 11u);
}

TEST(Comparison, TheSameDesignInAnotherFrameIsTheSame) {
  // The baseline written in ISO 8855 axes (x forward, y left, z up), same unit: every metric is
  // frame independent, and hard points are compared on A's axes.
  std::ifstream in(test::examplePath("fsae_baseline"));
  nlohmann::json j = nlohmann::json::parse(in);
  j["frame"] = "iso8855";
  for (auto& [name, p] : j["hardpoints"].items()) p = {p[2], p[0], p[1]};
  const Design da = test::example("fsae_baseline"), db = io::parseDesign(j.dump(), "iso.json");
  const Analysis a = analyze(da), b = analyze(db);
  const Comparison c = compare(da, a, db, b);
  for (const ComparisonRow& r : c.rows) EXPECT_FALSE(r.differs()) << r.name << ": " << r.a.value_or(-1) << " vs " << r.b.value_or(-1);
  // Compared the other way round, on the ISO design's axes: upper_outer.z is its height.
  const Comparison back = compare(db, b, da, a);
  EXPECT_DOUBLE_EQ(*row(back, ComparisonSection::HardPoint, "upper_outer.z").b, 14.85);
  EXPECT_EQ(back.differing(), 0u);
}

TEST(Comparison, AMirroredCornerIsTheSameCorner) {
  // The pushrod example (actuation points too) given as a right-hand corner: every lateral
  // coordinate negated. Compared on A's side, nothing differs, either way round.
  std::ifstream in(test::examplePath("fsae_pushrod"));
  nlohmann::json j = nlohmann::json::parse(in);
  std::function<void(nlohmann::json&)> flip = [&](nlohmann::json& v) {
    if (v.is_array() && v.size() == 3 && v[0].is_number()) v[0] = -v[0].get<double>();
    else if (v.is_array() || v.is_object())
      for (auto& child : v) flip(child);
  };
  flip(j["hardpoints"]);
  flip(j["actuation"]);
  j["side"] = "right";
  const Design left = test::example("fsae_pushrod"), right = io::parseDesign(j.dump(), "right.json");
  ASSERT_EQ(right.side, Side::Right);
  const Analysis a = analyze(left), b = analyze(right);
  const Comparison c = compare(left, a, right, b);
  for (const ComparisonRow& r : c.rows) EXPECT_FALSE(r.differs()) << r.name << ": " << r.a.value_or(-1) << " vs " << r.b.value_or(-1);
  EXPECT_EQ(c.differing(), 0u);
  EXPECT_GT(c.rows.size(), 90u);
  // The other way round, both on the right: the right-hand file's own numbers.
  const Comparison back = compare(right, b, left, a);
  EXPECT_EQ(back.differing(), 0u);
  EXPECT_DOUBLE_EQ(*row(back, ComparisonSection::HardPoint, "upper_outer.x").a, -23.40);
  EXPECT_DOUBLE_EQ(*row(back, ComparisonSection::HardPoint, "upper_outer.x").b, -23.40);
  EXPECT_DOUBLE_EQ(*row(c, ComparisonSection::HardPoint, "upper_outer.x").b, 23.40);
}

TEST(ComparisonWriter, JsonAndCsvCarryEveryRow) {
  const Design da = test::example("fsae_baseline"), db = test::example("fsae_improved");
  const Analysis a = analyze(da), b = analyze(db);
  const Comparison c = compare(da, a, db, b);
  const nlohmann::json j = nlohmann::json::parse(io::comparisonJson({"a.json", "b.json", &da, &db}, c));
  EXPECT_EQ(j["rows"].size(), c.rows.size());
  EXPECT_EQ(j["differing"], c.differing());
  EXPECT_EQ(j["a"]["file"], "a.json");
  const nlohmann::json& first = j["rows"][0];
  EXPECT_EQ(first["section"], "hard_point");
  EXPECT_EQ(first["name"], "upper_front_inner.x");
  EXPECT_EQ(first["unit"], "in");
  std::istringstream csv(io::comparisonCsv(c));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "section,name,unit,a,b,difference,differs");
  std::size_t lines = 0;
  bool ackermann = false;
  while (std::getline(csv, line)) {
    ++lines;
    if (line.rfind("summary,ackermann_full_lock,%,", 0) == 0) {
      ackermann = true;
      EXPECT_NE(line.find(",,,yes"), std::string::npos) << line;  // B has none: empty b and difference
    }
  }
  EXPECT_EQ(lines, c.rows.size());
  EXPECT_TRUE(ackermann);
}

}  // namespace
}  // namespace slasim
