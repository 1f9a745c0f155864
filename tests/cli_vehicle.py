"""`slasim analyze CAR.json` and `slasim optimize CAR.json TARGETS.json` end to end: the shipped car's
console, JSON, CSV and report; the optimizer meets the shipped balance targets and its vehicle file
reads back to the values it reports; every bad input fails with one line naming the file and the
field, exit 2, nothing written. Run by ctest: cli_vehicle.py SLASIM SOURCE_DIR WORK_DIR."""
import csv
import json
import os
import sys
import xml.dom.minidom

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import CliChecks, finite_everywhere  # noqa: E402


SLASIM, SOURCE, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
EXAMPLES = os.path.join(SOURCE, "examples")
CAR = os.path.join(EXAMPLES, "fsae_car.json")
TARGETS = os.path.join(SOURCE, "targets", "fsae_car_balance.json")
checks = CliChecks(SLASIM, WORK)
check, run, write = checks.check, checks.run, checks.write
with open(CAR) as f:
    car = json.load(f)
# The shipped car with its axle files by absolute path, so that edits written elsewhere find them.
car["front"], car["rear"] = (os.path.join(EXAMPLES, car[k]) for k in ("front", "rear"))
with open(os.path.join(EXAMPLES, "fsae_pushrod.json")) as f:
    front = json.load(f)
with open(os.path.join(EXAMPLES, "fsae_rear_pushrod.json")) as f:
    rear = json.load(f)

# --- the shipped car ---------------------------------------------------------------------------
out_json, out_csv, out_html = (os.path.join(WORK, n) for n in ("car.json", "car.csv", "car.html"))
r = run("analyze", CAR, "--json", out_json, "--csv", out_csv, "--report", out_html)
check("car analyses", r.returncode == 0, r.stderr)
for expected in ["== Front axle: fsae_pushrod.json ==", "== Rear axle: fsae_rear_pushrod.json ==", "roll stiffness distribution (front)",
                 "lateral load transfer distribution (front)", "ride frequency, rear", "Body motions", "roll with steer (last step)"]:
    check(f"console shows '{expected}'", expected in r.stdout, r.stdout[-1500:])
with open(out_json) as f:
    j = json.load(f)
check("json: no NaN, no infinity", finite_everywhere(j))
v = j["vehicle"]
for key in ["ride_rate_front", "ride_frequency_rear", "roll_stiffness_distribution", "roll_gradient", "lltd_front", "pitch_stiffness"]:
    check(f"json: vehicle.{key}", isinstance(v.get(key), float), v.get(key))
check("json: units of the values", v["value_units"]["ride_frequency_front"] == "Hz" and v["value_units"]["roll_gradient"] == "deg/g")
for motion in ["heave", "pitch", "roll"]:
    positions = v[motion]
    check(f"json: {motion} has 2 steps + 1 positions", len(positions) == 21, len(positions))
    check(f"json: {motion} ascends", all(a[motion] < b[motion] for a, b in zip(positions, positions[1:])))
    for wheel in ["front_left", "front_right", "rear_left", "rear_right"]:
        check(f"json: {motion} {wheel} travel and camber", "travel" in positions[0][wheel] and "camber" in positions[0][wheel])
mid = v["heave"][10]
check("json: ride position has no travel", all(abs(mid[w]["travel"]) < 1e-9 for w in ["front_left", "rear_right"]), mid["front_left"]["travel"])
check("json: named motions", sorted(v["motions"]) == sorted(car["analysis"]["motions"]), list(v["motions"]))
check("json: both axles' analyses", j["front"]["static"]["camber"] is not None and "roll" in j["rear"])
with open(out_csv) as f:
    rows = list(csv.reader(f))
check("csv: one row per body position", len(rows) == 1 + 3 * 21 + 4 + 3, len(rows))
check("csv: header with units", rows[0][2] == "heave [in]" and "front_left.travel [in]" in rows[0], rows[0][:8])
with open(out_html) as f:
    html = f.read()
try:
    xml.dom.minidom.parseString(html)
except Exception as e:  # noqa: BLE001
    check("report is well-formed XHTML", False, str(e))
check("report: the car's values and both axles", "The car at ride height" in html and "Both axles in heave" in html)

# --- the optimizer meets the shipped balance targets -----------------------------------------
out_car, out_result = os.path.join(WORK, "car_opt.json"), os.path.join(WORK, "car_opt_result.json")
r = run("optimize", CAR, TARGETS, "--out", out_car, "--json", out_result)
check("optimize meets the balance targets (exit 0)", r.returncode == 0, r.stdout + r.stderr)
with open(out_result) as f:
    res = json.load(f)
check("optimize: every target met", res["all_met"] and all(t["met"] for t in res["targets"]), res)
r = run("analyze", out_car, "--json", os.path.join(WORK, "car_opt_analysis.json"))
check("the optimized car analyses", r.returncode == 0, r.stderr)
with open(os.path.join(WORK, "car_opt_analysis.json")) as f:
    again = json.load(f)["vehicle"]
for t in res["targets"]:
    check(f"optimized car reads back to {t['label']}", abs(again[t["label"]] - t["result"]) <= 1e-9 * max(1.0, abs(t["result"])),
          (again[t["label"]], t["result"]))

# --- sensitivity of the car's values -------------------------------------------------------
out_sens = os.path.join(WORK, "car_sensitivity.json")
r = run("sensitivity", CAR, "--json", out_sens)
check("car sensitivity runs", r.returncode == 0, r.stderr)
with open(out_sens) as f:
    sens = json.load(f)
rows = {row["value"]: row for row in sens["derivatives"]}
check("sensitivity: every defined value", "roll_stiffness_distribution" in rows and "lltd_front" in rows, list(rows))
rsd = rows["roll_stiffness_distribution"]
# Stiffening the front (its spring's rocker point up) raises the front share; the rear's lowers it.
check("sensitivity: front and rear act oppositely on the split",
      rsd["front"]["spring.rocker.y"] * rsd["rear"]["spring.rocker.y"] < 0, (rsd["front"]["spring.rocker.y"], rsd["rear"]["spring.rocker.y"]))
check("sensitivity: console names the axle", "front.rod.inner.y" in r.stdout, r.stdout[:300])

# --- no output overwrites an axle file the car is read from ------------------------------------
own = os.path.join(WORK, "own")
os.makedirs(own)
for name in ("fsae_pushrod.json", "fsae_rear_pushrod.json"):
    with open(os.path.join(EXAMPLES, name)) as src, open(os.path.join(own, name), "w") as dst:
        dst.write(src.read())
own_car = write("own/car.json", dict(car, front="fsae_pushrod.json", rear="fsae_rear_pushrod.json"))
front_file = os.path.join(own, "fsae_pushrod.json")
with open(front_file) as f:
    front_text = f.read()
for command in (["analyze", own_car, "--json", front_file], ["sensitivity", own_car, "--json", front_file],
                ["optimize", own_car, TARGETS, "--out", front_file]):
    r = run(*command)
    check(f"{command[0]} refuses to write over the car's front axle file", r.returncode == 2 and "fsae_pushrod.json" in r.stderr, r.stderr)
with open(front_file) as f:
    check("the front axle file is untouched", f.read() == front_text)

# --- bad input: one line, the file and the field, exit 2, nothing written ---------------------


def bad(name, vehicle, expected, *extra, command="analyze"):
    path = write(name + ".json", vehicle)
    out = os.path.join(WORK, name + ".out.json")
    args = [command, path, *extra, "--json", out] if command == "analyze" else [command, path, *extra, "--out", out]
    r = run(*args)
    check(f"{name}: exit 2", r.returncode == 2, (r.returncode, r.stderr))
    lines = r.stderr.strip().splitlines()
    check(f"{name}: one line", len(lines) == 1, r.stderr)
    check(f"{name}: names '{expected}'", expected in r.stderr, r.stderr)
    check(f"{name}: nothing written", not os.path.exists(out))


def inline_car(**edits):
    c = json.loads(json.dumps(car))
    c["front"], c["rear"] = json.loads(json.dumps(front)), json.loads(json.dumps(rear))
    for k, f in edits.items():
        f(c)
    return c


both_front = inline_car(a=lambda c: c["rear"]["vehicle"].__setitem__("axle", "front"))
bad("both_front", both_front, "rear.vehicle.axle: is \"front\"")
bad("missing_axle_file", dict(car, rear="nowhere.json"), "rear: names the design file \"nowhere.json\", which cannot be read")
bad("units_differ", dict(car, units="mm"), "fsae_pushrod.json: units: is \"in\" but the vehicle file")
bad("weight_front_100", dict(car, vehicle=dict(car["vehicle"], weight_front=100)), "vehicle.weight_front:")
bad("weight_zero", dict(car, vehicle=dict(car["vehicle"], weight=0)), "vehicle.weight:")
bad("tyre_rate_negative", dict(car, vehicle=dict(car["vehicle"], tyre_rate=-700)), "vehicle.tyre_rate:")
bad("wheelbase_differs", dict(car, vehicle=dict(car["vehicle"], wheelbase=61)), "vehicle.wheelbase: is 75 but the vehicle file's vehicle.wheelbase is 61")
no_spring = inline_car(a=lambda c: c["rear"].pop("actuation"))
bad("rear_without_spring", no_spring, "rear.actuation: the rear axle needs a spring")
bad("steps_option", car, "--steps", "--steps", "5")
corner_target = write("corner_vehicle_target.json", {"units": "in", "frame": "slasim",
                                                      "variables": [{"point": "upper_outer", "axis": "y", "range": 0.5}],
                                                      "targets": [{"motion": "vehicle", "metric": "roll_gradient", "max": 1.0}]})
path = os.path.join(EXAMPLES, "fsae_pushrod.json")
r = run("optimize", path, corner_target, "--out", os.path.join(WORK, "never.json"))
check("vehicle target on a corner file: exit 2", r.returncode == 2, r.stderr)
check("vehicle target on a corner file: names the field", "targets[0].motion: is a target on the whole car" in r.stderr, r.stderr)
heavy = dict(car, vehicle=dict(car["vehicle"], weight=60.0))  # a 600 lbf car typed as 60: ride frequencies near 10 Hz
r = run("analyze", write("light.json", heavy))
check("unit-mistake warning names the spring rate", r.returncode == 0 and "actuation.spring.rate: gives a front ride frequency" in r.stderr, r.stderr)
r = run("analyze", write("light_strict.json", heavy), "--strict")
check("unit-mistake warning is an error with --strict", r.returncode == 2, r.stderr)

checks.finish("cli_vehicle")
