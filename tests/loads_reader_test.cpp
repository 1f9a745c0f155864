// The design file's loads and tubes blocks (src/io/loads_reader.cpp): frames, the right-hand
// corner's mirroring (a force like a point, a moment as a pseudo-vector), the round trip through
// the design-file form, and a loads file.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "slasim/api.hpp"
#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/loads_reader.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

nlohmann::json pushrodFile() {
  std::ifstream f(test::examplePath("fsae_pushrod"));
  return nlohmann::json::parse(f);
}

TEST(LoadsReader, TheExampleHasItsFourCasesAndTubes) {
  const Design d = test::example("fsae_pushrod");
  ASSERT_EQ(d.loads.size(), 4u);
  EXPECT_EQ(d.loads[0].name, "bump 3 g");
  EXPECT_TRUE(test::near(d.loads[2].force, {0, 222, -333}, 0.0));
  ASSERT_TRUE(d.tubes.fallback);
  EXPECT_EQ(d.tubes.of(Member::TieRod), &*d.tubes.fallback);
  ASSERT_TRUE(d.tubes.own[static_cast<int>(Member::Rod)]);
  EXPECT_EQ(d.tubes.of(Member::Rod)->wall, 0.058);
}

TEST(LoadsReader, ARightCornerMirrorsAForceLikeAPointAndAMomentAsAPseudoVector) {
  nlohmann::json j = pushrodFile();
  j["loads"] = {{{"name", "a"}, {"force", {-300, 200, -100}}, {"moment", {10, -1800, 40}}}};
  const Design left = io::designFromJson(j, "left");
  EXPECT_TRUE(test::near(left.loads[0].moment, {10, -1800, 40}, 0.0));
  j["side"] = "right";
  for (auto& [key, p] : j["hardpoints"].items()) p[0] = -p[0].get<double>();
  auto& a = j["actuation"];
  for (auto* p : {&a["rod"]["outer"], &a["rod"]["inner"], &a["spring"]["rocker"], &a["spring"]["chassis"], &a["anti_roll_bar"]["rocker"],
                  &a["anti_roll_bar"]["arm_end"], &a["rocker"]["axis"][0], &a["rocker"]["axis"][1], &a["anti_roll_bar"]["axis"][0],
                  &a["anti_roll_bar"]["axis"][1]})
    (*p)[0] = -(*p)[0].get<double>();
  j["loads"] = {{{"name", "a"}, {"force", {300, 200, -100}}, {"moment", {10, 1800, -40}}}};
  const Design right = io::designFromJson(j, "right");
  EXPECT_TRUE(test::near(right.loads[0].force, left.loads[0].force, 0.0));
  EXPECT_TRUE(test::near(right.loads[0].moment, left.loads[0].moment, 0.0));
  // ... and writes them back as it read them.
  EXPECT_EQ(nlohmann::json::parse(io::loadsToJson(right).dump()), j["loads"]);
}

TEST(LoadsReader, AnIsoDesignGivesItsVectorsInIsoAxes) {
  // ISO: x forward, y left, z up; slasim (x, y, z) = iso (y, z, x).
  nlohmann::json j = nlohmann::json::parse(io::designFileText([] {
    Design d = test::example("fsae_pushrod");
    d.frame = Frame::Iso8855;
    return d;
  }()));
  j["loads"] = {{{"name", "a"}, {"force", {-330, -300, 200}}, {"moment", {1, 2, 3}}}};
  const Design d = io::designFromJson(j, "iso");
  EXPECT_TRUE(test::near(d.loads[0].force, {-300, 200, -330}, 0.0));
  EXPECT_TRUE(test::near(d.loads[0].moment, {2, 3, 1}, 0.0));
}

TEST(LoadsReader, TheDesignFileFormKeepsTheBlocks) {
  const Design d = test::example("fsae_pushrod");
  const Design again = api::checkDesign(d).design;
  ASSERT_EQ(again.loads.size(), d.loads.size());
  for (std::size_t i = 0; i < d.loads.size(); ++i) {
    EXPECT_EQ(again.loads[i].name, d.loads[i].name);
    EXPECT_TRUE(test::near(again.loads[i].force, d.loads[i].force, 0.0));
  }
  EXPECT_TRUE(again.tubes.fallback == d.tubes.fallback);
  EXPECT_TRUE(again.tubes.own == d.tubes.own);
  EXPECT_CONTAINS(io::designFileText(d), "    {\"name\":\"bump 3 g\",\"force\":[0.0,450.0,0.0]},\n");
}

TEST(LoadsReader, TubesAndLoadsAreCheckedAgainstTheDesign) {
  nlohmann::json j = pushrodFile();
  const auto refused = [](const nlohmann::json& design, const std::string& part) {
    try {
      io::designFromJson(design, "d");
    } catch (const InputError& e) {
      EXPECT_CONTAINS(e.what(), part);
      return;
    }
    ADD_FAILURE() << "accepted: " << part;
  };
  nlohmann::json t = j;
  t["tubes"]["drop_link"] = t["tubes"]["rod"];
  io::designFromJson(t, "d");  // the example has a bar
  t["actuation"].erase("anti_roll_bar");
  refused(t, "d: tubes.drop_link: the design has no anti-roll bar");
  t = j;
  t["tubes"]["lower_link"] = t["tubes"]["rod"];
  refused(t, "d: tubes.lower_link: unknown member (expected: default, upper_front");
  t = j;
  t["tubes"] = nlohmann::json::object();
  refused(t, "d: tubes: must give a default tube or a member's");
  t = j;
  t["tubes"]["default"].erase("yield");  // a yield strength is optional
  EXPECT_FALSE(io::designFromJson(t, "d").tubes.fallback->yield);
  t["tubes"]["default"]["od"] = -0.625;
  refused(t, "d: tubes.default.od: must be positive");
}

TEST(LoadsReader, ACaseNamesTheSweepItIsAppliedOver) {
  nlohmann::json j = pushrodFile();
  j["loads"].push_back({{"name", "steered"}, {"force", {-390, 260, 0}}, {"motion", "steer"}});
  j["loads"].push_back({{"name", "rolled"}, {"force", {-390, 260, 0}}, {"motion", "roll"}});
  const Design d = io::designFromJson(j, "d");
  EXPECT_EQ(d.loads[0].motion, Motion::Heave);  // by default
  EXPECT_EQ(d.loads[4].motion, Motion::Steer);
  EXPECT_EQ(d.loads[5].motion, Motion::Roll);
  EXPECT_EQ(nlohmann::json::parse(io::loadsToJson(d).dump()), j["loads"]);  // written back only where not heave
  const auto refused = [](const nlohmann::json& design, const std::string& part) {
    try {
      io::designFromJson(design, "d");
    } catch (const InputError& e) {
      EXPECT_CONTAINS(e.what(), part);
      return;
    }
    ADD_FAILURE() << "accepted: " << part;
  };
  nlohmann::json t = j;
  t.erase("steering");
  refused(t, "d: loads[4].motion: a steer case needs a design that steers (its steering block");
  t = j;
  t["actuation"]["anti_roll_bar"].erase("rate");
  refused(t, "d: loads[4].motion: a steer case twists the anti-roll bar: give its rate (actuation.anti_roll_bar.rate)");
  t["loads"].erase(4);
  refused(t, "d: loads[4].motion: a roll case twists the anti-roll bar");
  t = j;
  t["loads"][0]["motion"] = "pitch";
  refused(t, "d: loads[0].motion: \"pitch\" is not one of \"heave\", \"steer\", \"roll\"");
}

}  // namespace
}  // namespace slasim
