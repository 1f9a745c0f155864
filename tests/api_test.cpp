// The facade (slasim/api.hpp): each way a design comes in gives the reader's design and its
// warnings, errors are slasim::InputError naming the label and the field, and the analysis and
// its JSON are the core's and io's.
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "slasim/api.hpp"
#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

std::string textOf(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The error of `f`, which must throw slasim::InputError.
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

class ApiExamples : public ::testing::TestWithParam<const char*> {};

// By path, by text and as a Design: the same design (its file form), no warnings for an
// example, and the JSON `analyze --json` writes.
TEST_P(ApiExamples, EveryWayInGivesTheReadersDesign) {
  const std::string path = test::examplePath(GetParam());
  const Design read = io::readDesign(path);
  const api::CheckedDesign by_path = api::readDesign(path);
  const api::CheckedDesign by_text = api::parseDesign(textOf(path), path);
  const api::CheckedDesign by_value = api::checkDesign(read, path);
  for (const api::CheckedDesign* c : {&by_path, &by_text, &by_value}) {
    EXPECT_EQ(io::designToJson(c->design), io::designToJson(read));
    EXPECT_TRUE(c->warnings.empty()) << c->warnings.front().field;
  }
  const Analysis a = api::analyze(by_value.design);
  EXPECT_NO_THROW(api::requireWholeMotions(path, by_value.design, a));
  EXPECT_EQ(api::analysisJson(by_value.design, a), io::analysisJson(read, analyze(read)));
}

INSTANTIATE_TEST_SUITE_P(Examples, ApiExamples,
                         ::testing::Values("fsae_baseline", "fsae_improved", "fsae_optimized", "fsae_baseline_iso_mm",
                                           "fsae_pushrod", "rear_inboard_drive"),
                         test::ExampleName());

TEST(Api, WarningsComeWithTheDesign) {
  std::string text = textOf(test::examplePath("fsae_baseline"));
  const std::string bias = "\"brake_bias_front\": 60.0";
  ASSERT_NE(text.find(bias), std::string::npos);
  text.replace(text.find(bias), bias.size(), "\"brake_bias_front\": 0.65");
  const api::CheckedDesign c = api::parseDesign(text, "biased.json");
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_FALSE(c.warnings[0].error);
  EXPECT_EQ(c.warnings[0].field, "vehicle.brake_bias_front");
  EXPECT_DOUBLE_EQ(c.design.vehicle.brake_bias_front, 0.65);  // a warning never changes a number
}

TEST(Api, ErrorsNameTheLabelAndTheField) {
  EXPECT_EQ(errorOf([] { api::parseDesign("{\"hardpoints\": 3}", "request"); }).rfind("request: ", 0), 0u);
  const std::string missing = errorOf([] { api::readDesign("no/such/design.json"); });
  EXPECT_EQ(missing.rfind("no/such/design.json: ", 0), 0u) << missing;

  // A Design built in code meets every rule a file does.
  Design d = test::example("fsae_baseline");
  d.analysis.steps = 0;
  const std::string steps = errorOf([&] { api::checkDesign(d, "built"); });
  EXPECT_EQ(steps.rfind("built: analysis.steps: ", 0), 0u) << steps;
  d = test::example("fsae_baseline");
  d.hardpoints[HardPoint::UpperOuter] = d.hardpoints[HardPoint::LowerOuter];
  const std::string points = errorOf([&] { api::checkDesign(d); });
  EXPECT_EQ(points.rfind("design: hardpoints.", 0), 0u) << points;

  // A motion that binds, as `analyze` refuses it.
  d = test::example("fsae_baseline");
  d.analysis.travel = 20000.0;
  const Analysis a = api::analyze(d);
  EXPECT_FALSE(a.heave().complete());
  EXPECT_EQ(errorOf([&] { api::requireWholeMotions("far.json", d, a); }).rfind("far.json: analysis.travel: cannot reach", 0), 0u);
}

}  // namespace
}  // namespace slasim
