// The seed's baseline corner (examples/fsae_baseline.json), built in code and analysed with the
// installed library: its caster and kingpin inclination at ride height must be the seed's. Then
// the same corner read from its design file (the first argument) through the facade, which must
// give the same caster, and a bad design, which must be refused as slasim::InputError.
#include <cmath>
#include <cstdio>
#include <string>

#include "slasim/analysis.hpp"
#include "slasim/api.hpp"
#include "slasim/design.hpp"
#include "slasim/serve/request_checks.hpp"
#include "slasim/studies.hpp"

int main(int argc, char** argv) {
  using P = slasim::HardPoint;
  slasim::Design d;
  d.name = "fsae_baseline (install consumer)";
  auto& h = d.hardpoints;
  h[P::UpperFrontInner] = {8.27, 11.75, 3.39};
  h[P::UpperRearInner] = {8.27, 11.75, -5.86};
  h[P::UpperOuter] = {23.40, 14.85, -0.92};
  h[P::LowerFrontInner] = {4.62, 4.92, 5.00};
  h[P::LowerRearInner] = {4.62, 4.92, -6.84};
  h[P::LowerOuter] = {24.07, 5.00, 0.00};
  h[P::WheelCenter] = {25.00, 9.75, 0.00};
  h[P::ContactPatch] = {25.00, 0.00, 0.00};
  h[P::TieRodInner] = {6.30, 4.92, 0.20};
  h[P::TieRodOuter] = {23.68, 6.58, 3.14};
  d.vehicle.axle = slasim::Axle::Front;
  d.vehicle.wheelbase = 75.0;
  d.vehicle.cg_height = 12.0;
  d.vehicle.rim_radius = 6.0;
  d.analysis.travel = 4.0;
  d.analysis.steps = 25;
  d.steering = slasim::SteeringSettings{2.0, 20, 3.5};

  if (const auto problem = slasim::checkGeometry(d.hardpoints, d.layout)) {
    std::printf("geometry: %s\n", problem->message.c_str());
    return 1;
  }
  const slasim::Analysis a = slasim::analyze(d);
  const double caster = a.ride()[slasim::Metric::Caster];
  const double kpi = a.ride()[slasim::Metric::KingpinInclination];
  std::printf("caster %.3f deg, kingpin inclination %.3f deg\n", caster, kpi);
  bool ok = std::abs(caster - 5.336) < 1e-3 && std::abs(kpi - 3.891) < 1e-3;

  // The studies library: exact sensitivities of the default statistics.
  const auto s = slasim::sensitivity(d, slasim::defaultStatistics(d.vehicle));
  if (!s || s->jacobian.empty() || s->coordinates.size() != 30) {
    std::printf("sensitivity: not evaluated, or not 30 coordinates\n");
    ok = false;
  } else {
    std::printf("sensitivity: %zu statistics x %zu coordinates\n", s->statistics.size(), s->coordinates.size());
  }

  // The facade (slasim::api) and io: the design file, read and analysed.
  if (argc < 2) {
    std::printf("design file: none given\n");
    ok = false;
  } else {
    try {
      const slasim::api::CheckedDesign file = slasim::api::readDesign(argv[1]);
      const slasim::Analysis fa = slasim::api::analyze(file.design);
      slasim::api::requireWholeMotions(argv[1], file.design, fa);
      const double file_caster = fa.ride()[slasim::Metric::Caster];
      const std::string json = slasim::api::analysisJson(file.design, fa);
      // run.cmake checks this line's number.
      std::printf("design file: caster %.3f deg, %zu warnings, analyze --json %zu bytes\n", file_caster,
                  file.warnings.size(), json.size());
      if (std::abs(file_caster - caster) > 1e-9 || json.find("\"caster\"") == std::string::npos) {
        std::printf("design file: not the corner built in code\n");
        ok = false;
      }
    } catch (const slasim::InputError& e) {
      std::printf("design file: %s\n", e.what());
      ok = false;
    }
  }
  try {
    slasim::api::parseDesign("{\"name\": \"no points\"}", "bad.json");
    std::printf("bad design: not refused\n");
    ok = false;
  } catch (const slasim::InputError& e) {
    std::printf("bad design: %s\n", e.what());
  }
  // slasim::serve links from the package too.
  if (slasim::serve::urlHost("::1") != "[::1]") {
    std::printf("serve: urlHost(\"::1\") is not [::1]\n");
    ok = false;
  }
  std::printf("%s\n", ok ? "ok" : "FAILED: expected caster 5.336 deg, kingpin inclination 3.891 deg, the same from the file");
  return ok ? 0 : 1;
}
