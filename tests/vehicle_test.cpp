// The whole car: the vehicle file, the body's motions and the vehicle values, against hand
// computations and the axles' own analyses.
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/input_error.hpp"
#include "slasim/io/vehicle_reader.hpp"
#include "slasim/vehicle_analysis.hpp"
#include "slasim/vehicle_sensitivity.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using nlohmann::json;

json exampleJson(const std::string& name) {
  std::ifstream in(test::examplePath(name));
  std::stringstream s;
  s << in.rdbuf();
  return json::parse(s.str());
}

// The pushrod front axle, and the same corner as a rear axle (unsteered, unpowered): a car whose
// two axles are identical.
json identicalAxlesCar(double weight_front) {
  json front = exampleJson("fsae_pushrod");
  json rear = front;
  rear["vehicle"]["axle"] = "rear";
  rear["vehicle"]["drive"] = "none";
  rear.erase("steering");
  return json{{"name", "twins"},
              {"units", "in"},
              {"front", front},
              {"rear", rear},
              {"vehicle", {{"wheelbase", 75.0}, {"weight", 600.0}, {"weight_front", weight_front}, {"cg_height", 12.0}}},
              {"analysis", {{"steps", 4}}}};
}

VehicleDesign vehicleOf(const json& j) { return io::vehicleFromJson(j, "car.json", test::sourcePath("examples")); }

std::string errorOf(const json& j) {
  try {
    vehicleOf(j);
  } catch (const io::InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    return m;
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

// The axle's printed summary value (the corner analysis's own), by key.
double summaryOf(const Design& d, const Analysis& a, const std::string& key) {
  for (const SummaryItem& i : summaryItems(d, a))
    if (i.name == key && i.value) return *i.value;
  ADD_FAILURE() << "no summary value " << key;
  return 0.0;
}

TEST(Vehicle, IdenticalAxlesWithTheCgMidWheelbaseSplitEverythingEvenly) {
  const VehicleDesign v = vehicleOf(identicalAxlesCar(50.0));
  const VehicleAnalysis a = analyzeVehicle(v);
  ASSERT_TRUE(a.values);
  const VehicleValues<double>& x = *a.values;
  EXPECT_NEAR(x[VehicleValue::RollStiffnessDistribution], 50.0, 1e-9);
  EXPECT_NEAR(x[VehicleValue::LltdFront], 50.0, 1e-9);
  EXPECT_NEAR(x[VehicleValue::RideFrequencyFront], x[VehicleValue::RideFrequencyRear], 1e-12);
  EXPECT_NEAR(x[VehicleValue::RollAxisHeight], a.front.ride()[Metric::KinematicRollCenterHeight], 1e-12);
}

TEST(Vehicle, RatesAndLoadTransferFollowTheFormulasByHand) {
  const VehicleDesign v = vehicleOf(identicalAxlesCar(40.0));
  const VehicleAnalysis a = analyzeVehicle(v);
  ASSERT_TRUE(a.values);
  const VehicleValues<double>& x = *a.values;
  // From the front axle's own printed values: wheel rate, roll stiffness of springs and bar,
  // kinematic roll centre, track.
  const double k = a.front.ride()[Metric::WheelRate];
  const double K = summaryOf(v.front, a.front, "roll_stiffness_springs") + summaryOf(v.front, a.front, "roll_stiffness_bar");
  const double h = a.front.ride()[Metric::KinematicRollCenterHeight];
  const double t = 2.0 * v.front.hardpoints[HardPoint::ContactPatch].x;
  const double W = 600.0, L = 75.0, cg = 12.0, g = 9.80665 / 0.0254;
  const double a_cg = L * 0.6, b_cg = L * 0.4;  // 40 % front: the CG 45 in behind the front axle
  EXPECT_NEAR(x[VehicleValue::RideRateFront], k, 1e-9);  // rigid tyres
  EXPECT_NEAR(x[VehicleValue::RideFrequencyFront], std::sqrt(k * g / (W * 0.40 / 2.0)) / (2.0 * M_PI), 1e-12);
  EXPECT_NEAR(x[VehicleValue::RideFrequencyRear], std::sqrt(k * g / (W * 0.60 / 2.0)) / (2.0 * M_PI), 1e-12);
  EXPECT_NEAR(x[VehicleValue::RollStiffnessFront], K, 1e-6);
  const double K_rad = K * 180.0 / M_PI;
  const double H = cg - h;
  EXPECT_NEAR(x[VehicleValue::RollGradient], 180.0 / M_PI * W * H / (2.0 * K_rad - W * H), 1e-9);
  const double dWf = W / t * (H * K_rad / (2.0 * K_rad - W * H) + b_cg / L * h);
  const double dWr = W / t * (H * K_rad / (2.0 * K_rad - W * H) + a_cg / L * h);
  EXPECT_NEAR(x[VehicleValue::LltdFront], 100.0 * dWf / (dWf + dWr), 1e-9);
  EXPECT_NEAR(x[VehicleValue::PitchStiffness], 2.0 * (k * a_cg * a_cg + k * b_cg * b_cg), 1e-6);
}

TEST(Vehicle, AVeryStiffTyreGivesTheRigidTyreValues) {
  json j = identicalAxlesCar(47.0);
  const VehicleAnalysis rigid = analyzeVehicle(vehicleOf(j));
  j["vehicle"]["tyre_rate"] = 1e12;
  const VehicleAnalysis stiff = analyzeVehicle(vehicleOf(j));
  j["vehicle"]["tyre_rate"] = 700.0;
  const VehicleAnalysis soft = analyzeVehicle(vehicleOf(j));
  for (const VehicleValueInfo& i : kVehicleValueInfo) {
    if (!rigid.values->has(i.value)) continue;
    const double r = (*rigid.values)[i.value];
    EXPECT_NEAR((*stiff.values)[i.value], r, 1e-6 * std::max(1.0, std::abs(r))) << i.key;
  }
  // A 700 lbf/in tyre in series with the wheel rate: 1/k = 1/k_w + 1/k_t.
  const double kw = rigid.front.ride()[Metric::WheelRate];
  EXPECT_NEAR((*soft.values)[VehicleValue::RideRateFront], 1.0 / (1.0 / kw + 1.0 / 700.0), 1e-9);
}

TEST(Vehicle, PureHeaveTravelsEveryWheelByTheHeave) {
  const VehicleDesign v = vehicleOf(identicalAxlesCar(47.0));
  const VehicleAnalysis a = analyzeVehicle(v);
  const BodyMotionResult& heave = a.body[0];
  ASSERT_TRUE(heave.complete());
  ASSERT_EQ(heave.positions.size(), 9u);
  for (const BodyPosition& p : heave.positions)
    for (const WheelPosition& w : p.wheels) EXPECT_NEAR(w.travel, p.step.heave, 1e-9);
}

TEST(Vehicle, SmallPitchMovesTheAxlesByAThetaAndBTheta) {
  json j = identicalAxlesCar(47.0);
  j["analysis"]["pitch"] = 0.01;
  j["analysis"]["steps"] = 1;
  const VehicleDesign v = vehicleOf(j);
  const VehicleAnalysis a = analyzeVehicle(v);
  const BodyPosition& nose_down = a.body[1].positions.back();
  const double theta = 0.01 * M_PI / 180.0;
  const double front = v.vehicle.a() * theta, rear = -v.vehicle.b() * theta;
  for (Wheel w : kWheels) {
    const double expected = axleOf(w) == Axle::Front ? front : rear;
    // First order in theta: the contact point's own fore-aft offset and the wheel's pitch add theta^2 terms.
    EXPECT_NEAR(nose_down.wheels[static_cast<int>(w)].travel, expected, 2e-4 * std::abs(expected)) << name(w);
  }
}

TEST(Vehicle, EveryWheelStandsOnTheBodysGround) {
  const VehicleDesign v = io::readVehicle(test::examplePath("fsae_car"));
  const VehicleAnalysis a = analyzeVehicle(v);
  std::vector<const BodyMotionResult*> motions;
  for (const BodyMotionResult& r : a.body) motions.push_back(&r);
  for (const BodyMotionResult& r : a.motions) motions.push_back(&r);
  ASSERT_EQ(motions.size(), 5u);
  for (const BodyMotionResult* r : motions) {
    ASSERT_TRUE(r->complete()) << r->name;
    for (const BodyPosition& p : r->positions)
      for (Wheel w : kWheels) {
        const WheelGround g = wheelGround(p.step, w, v.vehicle);
        const Corner<double>& c = axleOf(w) == Axle::Front ? a.front.corner : a.rear.corner;
        Pose<double> pose;
        ASSERT_EQ(poseAt(c, Inputs<double>{p.wheels[static_cast<int>(w)].angle, g.rack}, pose), Assembly::Ok);
        const Vec3<double> lowest = lowestPoint(pose.wheel_center, pose.spin_axis, c.tyre_radius, g.normal);
        EXPECT_NEAR(dot(g.normal, lowest), g.height, 1e-9) << r->name << " " << name(w);
        EXPECT_NEAR(pose.travel, p.wheels[static_cast<int>(w)].travel, 1e-12);
      }
  }
}

TEST(Vehicle, TheCarsRollStartsAsEachAxlesOwnRoll) {
  // At small angles the car's roll about the ground under the CG and the axle's roll with equal
  // and opposite travel coincide to first order: the same d travel_left / d roll.
  json j = identicalAxlesCar(47.0);
  j["analysis"]["roll"] = 1e-3;
  j["analysis"]["steps"] = 1;
  const VehicleDesign v = vehicleOf(j);
  const VehicleAnalysis a = analyzeVehicle(v);
  const BodyMotionResult& roll = a.body[2];
  for (Wheel w : {Wheel::FrontLeft, Wheel::RearLeft}) {
    const int i = static_cast<int>(w);
    const double slope = (roll.positions.back().wheels[i].travel - roll.positions.front().wheels[i].travel) / 2e-3;
    const Analysis& axle = axleOf(w) == Axle::Front ? a.front : a.rear;
    EXPECT_NEAR(slope, axle.result(Motion::Roll)->gains[Metric::TravelLeft], 1e-6) << name(w);
  }
  // ... and the right wheels mirror the left ones.
  EXPECT_NEAR(roll.positions.back().wheels[1].travel, roll.positions.front().wheels[0].travel, 1e-9);
}

TEST(Vehicle, DerivativesOfTheValuesMatchCentralDifferences) {
  const VehicleDesign v = io::readVehicle(test::examplePath("fsae_car"));
  const std::optional<VehicleSensitivity> s = vehicleSensitivity(v);
  ASSERT_TRUE(s);
  // A few coordinates of each axle: an arm's outer joint, the rocker's spring point, the contact patch.
  struct Probe {
    int axle;
    HardPoint point;
    int axis;
  };
  for (const Probe probe : {Probe{0, HardPoint::UpperOuter, 1}, Probe{0, HardPoint::SpringRocker, 0}, Probe{1, HardPoint::LowerOuter, 1},
                            Probe{1, HardPoint::RodInner, 0}, Probe{1, HardPoint::ContactPatch, 0}}) {
    const std::vector<Variable>& coordinates = s->coordinates[probe.axle];
    std::size_t col = coordinates.size();
    for (std::size_t i = 0; i < coordinates.size(); ++i)
      if (coordinates[i].point == probe.point && coordinates[i].axis == probe.axis) col = i;
    ASSERT_LT(col, coordinates.size());
    const double h = 1e-5;
    auto valuesAt = [&](double delta) {
      VehicleDesign moved = v;
      Design& d = probe.axle == 0 ? moved.front : moved.rear;
      d.hardpoints[probe.point][probe.axis] += delta;
      if (probe.point == HardPoint::ContactPatch) d.hardpoints[HardPoint::WheelCenter][0] += delta;  // the wheel with it
      return *analyzeVehicle(moved).values;
    };
    if (probe.point == HardPoint::ContactPatch) continue;  // moves with the wheel centre in a design: not one coordinate
    const VehicleValues<double> up = valuesAt(h), down = valuesAt(-h);
    for (std::size_t r = 0; r < s->rows.size(); ++r) {
      const double numeric = (up[s->rows[r]] - down[s->rows[r]]) / (2.0 * h);
      const double exact = s->jacobian[probe.axle][r][col];
      EXPECT_NEAR(exact, numeric, 1e-5 * std::max(1.0, std::abs(numeric)) + 1e-7 * std::abs(s->values[r]))
          << info(s->rows[r]).key << " by " << coordinates[col].label << " of axle " << probe.axle;
    }
  }
}

TEST(VehicleReader, ReadsTheShippedCar) {
  const VehicleDesign v = io::readVehicle(test::examplePath("fsae_car"));
  EXPECT_EQ(v.front.vehicle.axle, Axle::Front);
  EXPECT_EQ(v.rear.vehicle.axle, Axle::Rear);
  EXPECT_EQ(v.vehicle.weight, 600.0);
  EXPECT_NEAR(v.vehicle.a(), 75.0 * 0.53, 1e-12);
  EXPECT_EQ(v.analysis.motions.size(), 2u);
  EXPECT_EQ(v.front_source.given, "fsae_pushrod.json");
  EXPECT_TRUE(io::isVehicleFile(test::examplePath("fsae_car")));
  EXPECT_FALSE(io::isVehicleFile(test::examplePath("fsae_pushrod")));
}

TEST(VehicleReader, RefusesBadInputNamingTheField) {
  auto edit = [](const std::function<void(json&)>& f) {
    json j = identicalAxlesCar(47.0);
    f(j);
    return errorOf(j);
  };

  EXPECT_NE(edit([](json& j) { j["rear"]["vehicle"]["axle"] = "front"; }).find("car.json: rear.vehicle.axle: is \"front\""), std::string::npos);
  EXPECT_NE(edit([](json& j) { j["front"] = "no_such_file.json"; }).find("car.json: front: names the design file \"no_such_file.json\", which cannot be read"),
            std::string::npos);
  EXPECT_NE(edit([](json& j) { j["rear"]["units"] = "mm"; }).find("rear.units: is \"mm\""), std::string::npos);
  EXPECT_NE(edit([](json& j) { j["vehicle"]["weight_front"] = 100.0; }).find("vehicle.weight_front: "), std::string::npos);
  EXPECT_NE(edit([](json& j) { j["vehicle"]["weight_front"] = 0.0; }).find("vehicle.weight_front: "), std::string::npos);
  EXPECT_NE(edit([](json& j) { j["vehicle"]["weight"] = -1.0; }).find("vehicle.weight: "), std::string::npos);
  EXPECT_NE(edit([](json& j) { j["vehicle"]["tyre_rate"] = 0.0; }).find("vehicle.tyre_rate: "), std::string::npos);
  EXPECT_NE(edit([](json& j) { j["front"]["vehicle"]["wheelbase"] = 60.0; })
                .find("front.vehicle.wheelbase: is 60 but the vehicle file's vehicle.wheelbase is 75 (car.json)"),
            std::string::npos);
  EXPECT_NE(edit([](json& j) { j["rear"]["actuation"]["spring"].erase("rate"); }).find("rear.actuation"), std::string::npos);
  EXPECT_NE(edit([](json& j) { j["analysis"]["motions"] = {{"turn", json::array({{{"rack", 0.5}, {"yaw", 1}}})}}; })
                .find("analysis.motions.turn[0].yaw: unknown key"),
            std::string::npos);
  EXPECT_NE(edit([](json& j) { j.erase("rear"); }).find("\"rear\" is missing"), std::string::npos);
}

TEST(VehicleReader, AnAxleMayLeaveTheCarsValuesOut) {
  json j = identicalAxlesCar(47.0);
  j["front"]["vehicle"].erase("wheelbase");
  j["front"]["vehicle"].erase("cg_height");
  j["vehicle"]["wheelbase"] = 70.0;
  j["rear"]["vehicle"]["wheelbase"] = 70.0;
  const VehicleDesign v = vehicleOf(j);
  EXPECT_EQ(v.front.vehicle.wheelbase, 70.0);
  EXPECT_EQ(v.front.vehicle.cg_height, 12.0);
}

}  // namespace
}  // namespace slasim
