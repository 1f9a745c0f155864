// The analyses `slasim serve` keeps (src/serve/analysis_cache.cpp): designs are told apart by
// every value they hold and by nothing else, a kept analysis is the one the facade makes, and a
// repeated request for the same design is answered without analysing it again.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/api.hpp"
#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/serve/analysis_cache.hpp"
#include "slasim/serve/api.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using nlohmann::json;
using serve::designHash;
using serve::sameDesign;
using P = HardPoint;

json fileForm(const Design& d) { return json(io::designToJson(d)); }

// The shipped examples, and the forms of the file none of them uses: wheel angles (with camber,
// and without, where toe does not move the contact patch), a spindle point, a right-hand corner,
// a direct-acting spring.
std::vector<std::pair<std::string, Design>> designs() {
  std::vector<std::pair<std::string, Design>> out;
  for (const char* name : {"fsae_baseline", "fsae_improved", "fsae_optimized", "fsae_baseline_iso_mm", "fsae_pushrod",
                           "rear_inboard_drive"})
    out.emplace_back(name, test::example(name));
  const json base = fileForm(test::example("fsae_baseline"));
  json angles = base, toe = base, spindle = base, right = base;
  angles["hardpoints"].erase("contact_patch");
  angles["wheel"] = {{"static_camber", -1.5}, {"static_toe", 0.25}};
  toe["hardpoints"].erase("contact_patch");
  toe["wheel"] = {{"static_camber", 0.0}, {"static_toe", 0.25}};
  spindle["hardpoints"].erase("contact_patch");
  const std::vector<double> w = base["hardpoints"]["wheel_center"];
  spindle["hardpoints"]["spindle"] = {w[0] - 3.0, w[1], w[2]};
  right["side"] = "right";
  for (auto& [key, xyz] : right["hardpoints"].items()) xyz[0] = -xyz[0].get<double>();
  out.emplace_back("angles", io::designFromJson(angles, "angles"));
  out.emplace_back("toe", io::designFromJson(toe, "toe"));
  out.emplace_back("spindle", io::designFromJson(spindle, "spindle"));
  out.emplace_back("right", io::designFromJson(right, "right"));
  Design direct = test::example("fsae_baseline");
  direct.layout.actuation.kind = ActuationKind::Direct;
  direct.layout.actuation.body = Body::Upright;
  direct.hardpoints[P::SpringOuter] = {22.5, 8.0, 1.0};
  direct.hardpoints[P::SpringChassis] = {12.0, 16.0, 1.0};
  direct.points.add(P::SpringOuter);
  direct.points.add(P::SpringChassis);
  direct.layout.actuation.rate = 120.0;
  direct.layout.actuation.preload = 25.0;
  out.emplace_back("direct", api::checkDesign(direct).design);
  return out;
}

// Every change of one value of a design file that a reader accepts: each number moved, each
// whole number stepped, each word swapped for the others a file may use, each name edited,
// each member left out.
void eachChange(const json& j, const std::function<void(const json&)>& changed) {
  static const std::vector<std::vector<std::string>> kWords = {
      {"in", "mm"}, {"slasim", "iso8855"}, {"left", "right"}, {"front", "rear"}, {"outboard", "inboard", "none"},
      {"lower_arm", "upper_arm", "upright"}};
  std::function<void(json&, json&)> walk = [&](json& root, json& v) {
    if (v.is_number_integer() || v.is_number_unsigned()) {
      const long long n = v.get<long long>();
      for (long long step : {-1, 1}) {
        v = n + step;
        changed(root);
      }
      v = n;
    } else if (v.is_number_float()) {
      const double x = v.get<double>();
      for (double dx : {1e-3, -1e-3, 0.1 * std::abs(x) + 0.5}) {
        v = x + dx;
        changed(root);
      }
      v = x;
    } else if (v.is_string()) {
      const std::string s = v.get<std::string>();
      bool word = false;
      for (const auto& words : kWords)
        for (const std::string& w : words)
          if (w == s) {
            word = true;
            for (const std::string& other : words) {
              if (other == s) continue;
              v = other;
              changed(root);
            }
          }
      if (!word) {
        v = s + " (edited)";
        changed(root);
      }
      v = s;
    } else if (v.is_array()) {
      for (json& e : v) walk(root, e);
    } else if (v.is_object()) {
      std::vector<std::string> keys;
      for (auto& [key, member] : v.items()) keys.push_back(key);
      for (const std::string& key : keys) {
        walk(root, v[key]);
        const json member = v[key];
        v.erase(key);
        changed(root);
        v[key] = member;
      }
    }
  };
  json copy = j;
  walk(copy, copy);
}

TEST(ServeCache, DesignsAreToldApartByEveryValueTheyHold) {
  int told_apart = 0, same = 0;
  for (const auto& [name, design] : designs()) {
    const Design again = io::designFromJson(fileForm(design), name);
    EXPECT_TRUE(sameDesign(design, again)) << name;
    EXPECT_EQ(designHash(design), designHash(again)) << name;
    const json original = fileForm(design);
    eachChange(original, [&, name = name, &design = design](const json& changed) {
      Design d;
      try {
        d = io::designFromJson(changed, name);
      } catch (const InputError&) {
        return;  // not a design: nothing to key
      }
      // The file form says everything a design holds (it is what Save writes and the reader
      // reads back): the cache must tell two designs apart exactly when their files differ.
      const bool differs = fileForm(d) != original;
      EXPECT_EQ(sameDesign(d, design), !differs) << name << ": " << changed.dump();
      if (differs) {
        EXPECT_NE(designHash(d), designHash(design)) << name << ": " << changed.dump();
        ++told_apart;
      } else {
        EXPECT_EQ(designHash(d), designHash(design)) << name << ": " << changed.dump();
        ++same;
      }
    });
  }
  EXPECT_GT(told_apart, 500);  // the changes did reach the designs
  EXPECT_GT(same, 10);         // a member left out that held its default
}

// The frame and the side change how a file writes the points, not the points a Design holds (the
// slasim frame, the left corner): no change of one value of a file makes such a pair.
TEST(ServeCache, TheFileFrameAndTheSideTellDesignsApart) {
  for (const auto& [name, design] : designs()) {
    Design framed = design, sided = design;
    framed.frame = design.frame == Frame::Slasim ? Frame::Iso8855 : Frame::Slasim;
    sided.side = design.side == Side::Left ? Side::Right : Side::Left;
    for (const Design* other : {&framed, &sided}) {
      const Design read = api::checkDesign(*other, name).design;  // a design a file can give
      EXPECT_NE(fileForm(read), fileForm(design)) << name;
      EXPECT_FALSE(sameDesign(read, design)) << name;
      EXPECT_NE(designHash(read), designHash(design)) << name;
    }
  }
}

TEST(ServeCache, KeepsTheFacadesAnalysisAndForgetsTheLeastRecentlyUsed) {
  const serve::AnalysisCache cache(2);
  const Design a = test::example("fsae_baseline");
  Design b = a, c = a;
  b.analysis.steps = 10;
  c.name = "another name";  // the values a design holds, whatever they change
  const auto first = cache.analysisOf(a);
  EXPECT_EQ(api::analysisJson(a, first->analysis), api::analysisJson(a, api::analyze(a)));
  EXPECT_EQ(cache.analysisOf(Design(a)), first);  // the same values: kept
  EXPECT_EQ(cache.misses(), 1u);
  EXPECT_EQ(cache.hits(), 1u);
  cache.analysisOf(b);
  cache.analysisOf(a);  // a is now the most recently used, b the least
  cache.analysisOf(c);  // ... so b goes
  EXPECT_EQ(cache.misses(), 3u);
  EXPECT_EQ(cache.analysisOf(a), first);
  cache.analysisOf(b);
  EXPECT_EQ(cache.misses(), 4u);
  EXPECT_EQ(cache.hits(), 3u);
}

// What the page does: /api/plots on every edit with the start design as reference, then a
// report of the design it shows. The reference is analysed once, the design once.
TEST(ServeCache, RepeatedRequestsForTheSameDesignSkipTheAnalysis) {
  serve::Session session;
  session.design = test::example("fsae_baseline");
  const serve::Api server(session);
  const json start = fileForm(session.design);
  json edited = start;
  edited["hardpoints"]["upper_outer"][1] = edited["hardpoints"]["upper_outer"][1].get<double>() + 0.05;
  const std::string body = json{{"design", edited}, {"reference", start}}.dump();
  const auto without_timing = [](const std::string& reply) {
    json j = json::parse(reply);
    j.erase("timing");
    j.erase("plots_id");  // each reply's own
    return j;
  };
  const serve::Reply first = server.plots(body);
  ASSERT_EQ(first.status, 200) << first.body;
  EXPECT_EQ(server.analyses().misses(), 2u);  // the reference and the design
  const serve::Reply second = server.plots(body);
  EXPECT_EQ(server.analyses().misses(), 2u);
  EXPECT_EQ(without_timing(second.body), without_timing(first.body));
  // Without a reference the start design is the grey curve: the one already kept.
  const serve::Reply unreferenced = server.plots(json{{"design", edited}}.dump());
  EXPECT_EQ(without_timing(unreferenced.body), without_timing(first.body));
  const serve::Reply analysed = server.analyze(edited.dump(), false);
  EXPECT_EQ(analysed.body, api::analysisJson(io::designFromJson(edited, "design"), api::analyze(io::designFromJson(edited, "design"))));
  EXPECT_EQ(server.analyses().misses(), 2u);
  EXPECT_EQ(server.analyses().hits(), 5u);
}

}  // namespace
}  // namespace slasim
