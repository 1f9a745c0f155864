// libFuzzer target: the targets reader (io::parseProblem), against fixed good designs read once
// from examples/: the baseline (front, steering), the same in ISO 8855 and mm (the targets
// file's frame and unit converted), the pushrod corner (a spring linkage, for motion-ratio
// targets) and the rear corner (drive, for anti-squat).
//
// Findings: any exception other than io::InputError, an InputError message of more than one line
// or not naming the file, a sanitizer report, a leak, a timeout; a problem it accepts whose
// bounds are not finite or do not hold the design's start.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fuzz_support.hpp"
#include "json_mutator.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/targets_reader.hpp"

namespace slasim::fuzz {
namespace {

struct Fixture {
  const char* name;
  Design design;
};

std::vector<Fixture> readFixtures() {
  std::vector<Fixture> out;
  for (const char* name : {"fsae_baseline", "fsae_baseline_iso_mm", "fsae_pushrod", "rear_inboard_drive"}) {
    const std::string path = sourcePath(std::string("examples/") + name + ".json");
    try {
      out.push_back({name, io::parseDesign(readWholeFile(path), path)});
    } catch (const std::exception& e) {
      finding(std::string("a shipped example does not read: ") + e.what());
    }
  }
  return out;
}

void check(const Problem& p, const char* design) {
  const std::vector<double> x = p.start();
  if (x.size() != p.variables.size()) finding(fmt::format("{}: start() has {} values for {} variables", design, x.size(), p.variables.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Variable& v = p.variables[i];
    requireFinite(v.lower, v.label + " lower");
    requireFinite(v.upper, v.label + " upper");
    if (!(v.lower < v.upper) || x[i] < v.lower || x[i] > v.upper)
      finding(fmt::format("{}: {} accepted with start {} outside [{}, {}]", design, v.label, x[i], v.lower, v.upper));
  }
  const HardPoints<double> h = p.hardpointsAt(x);
  (void)h;
  for (const Target& t : p.targets) {
    (void)t.label();
    (void)t.desired();
    if (t.value) requireFinite(*t.value, t.label() + " value");
    requireFinite(t.tolerance, t.label() + " tolerance");
    requireFinite(t.weight, t.label() + " weight");
  }
}

}  // namespace
}  // namespace slasim::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<slasim::fuzz::Fixture> fixtures = slasim::fuzz::readFixtures();
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const auto& f : fixtures) {
    slasim::fuzz::expectOnlyInputErrors("fuzz.json", [&] {
      slasim::fuzz::check(slasim::io::parseProblem(f.design, text, "fuzz.json"), f.name);
    });
  }
  return 0;
}
