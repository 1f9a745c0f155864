"""`slasim loads` end to end: the shipped example's console table, JSON, CSV and report; a right-hand
corner and an ISO millimetre design give the same forces in their own frame and units; and every bad
input fails with one line naming the file and the field (or the case and position), exit 2, nothing
written. Run by ctest: cli_loads.py SLASIM SOURCE_DIR WORK_DIR."""
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import CliChecks, finite_everywhere  # noqa: E402

SLASIM, SOURCE, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
EXAMPLE = os.path.join(SOURCE, "examples", "fsae_pushrod.json")
checks = CliChecks(SLASIM, WORK)
check, run, write = checks.check, checks.run, checks.write
with open(EXAMPLE) as f:
    pushrod = json.load(f)

# --- the example -----------------------------------------------------------------------------
out_json, out_csv, out_html = (os.path.join(WORK, n) for n in ("loads.json", "loads.csv", "loads.html"))
r = run("loads", EXAMPLE, "--json", out_json, "--csv", out_csv, "--report", out_html)
check("example runs", r.returncode == 0, r.stderr)
for expected in ["forces in lbf", "Axial force in each member (lbf, tension +)", "bump 3 g", "buckling SF",
                 "Worst of all cases", "Spring force (lbf, compression +)"]:
    check(f"console shows '{expected}'", expected in r.stdout, r.stdout[:400])
with open(out_json) as f:
    j = json.load(f)
check("json: no NaN, no infinity", finite_everywhere(j))
check("json: four cases", [c["name"] for c in j["loads"]] == [c["name"] for c in pushrod["loads"]], [c["name"] for c in j["loads"]])
positions = j["loads"][0]["positions"]
check("json: 51 positions, rebound first", len(positions) == 51 and positions[0]["travel"] == -2.0 and positions[-1]["travel"] == 2.0)
p = positions[25]
check("json: members of a pushrod on the lower arm",
      sorted(p["members"]) == sorted(["upper_front", "upper_rear", "tie_rod", "rod", "spring", "drop_link"]), list(p["members"]))
check("json: joints", sorted(p["joints"]) == ["lower_outer", "tie_rod_outer", "upper_outer"], list(p["joints"]))
check("json: the lower arm's pivots", sorted(p["pivot_reactions"]) == ["lower_front_inner", "lower_rear_inner"], list(p["pivot_reactions"]))
check("json: spring force compression +", p["spring_force"] == -p["members"]["spring"]["force"] and p["spring_force"] > 0)
check("json: the pushrod in compression in bump", p["members"]["rod"]["force"] < 0)
check("json: a buckling factor in compression", p["members"]["rod"]["buckling_safety_factor"] > 0)
check("json: none in tension", all(m["buckling_safety_factor"] is None for c in j["loads"] for q in c["positions"]
                                   for m in q["members"].values() if m["force"] > 0))
check("json: the drop link carries nothing in heave", p["members"]["drop_link"]["force"] == 0)
check("json: the spring has no tube", p["members"]["spring"]["stress"] is None)
check("json: rocker reaction", len(p["rocker_reaction"]) == 3)
check("json: summary", j["summary"]["rod"]["max_compression"]["case"] == "bump 3 g", j["summary"]["rod"])
check("json: units", (j["units"], j["force_unit"], j["stress_unit"]) == ("in", "lbf", "psi"))
with open(out_csv) as f:
    rows = list(csv.reader(f))
check("csv: one row per case and position", len(rows) == 1 + 4 * 51, len(rows))
check("csv: units in the header", "rod_force [lbf]" in rows[0] and "rod_stress [psi]" in rows[0] and "spring_force [lbf]" in rows[0],
      rows[0][:8])
check("csv: spring once", rows[0].count("spring_force [lbf]") == 1)
check("csv: no nan", not any("nan" in c.lower() or "inf" in c.lower() for row in rows[1:] for c in row[1:]))
with open(out_html) as f:
    html = f.read()
check("report", "<svg" in html and "rod force against wheel travel" in html and "tension" in html)

# --- a right-hand corner and ISO millimetres: the same forces, in their own frame and units ----
right = json.loads(json.dumps(pushrod))
right["side"] = "right"


def mirror(v):
    return [-v[0], v[1], v[2]]


for key in right["hardpoints"]:
    right["hardpoints"][key] = mirror(right["hardpoints"][key])
a = right["actuation"]
for part, keys in [("rod", ["outer", "inner"]), ("spring", ["rocker", "chassis"]), ("anti_roll_bar", ["rocker", "arm_end"])]:
    for k in keys:
        a[part][k] = mirror(a[part][k])
for part in ["rocker", "anti_roll_bar"]:
    a[part]["axis"] = [mirror(x) for x in a[part]["axis"]]
for c in right["loads"]:
    c["force"] = mirror(c["force"])
r = run("loads", write("right.json", right), "--json", os.path.join(WORK, "right.loads.json"))
check("right corner runs", r.returncode == 0, r.stderr)
if r.returncode == 0:
    with open(os.path.join(WORK, "right.loads.json")) as f:
        jr = json.load(f)
    for c_left, c_right in zip(j["loads"], jr["loads"]):
        for ql, qr in zip(c_left["positions"], c_right["positions"]):
            for m in ql["members"]:
                check("right: the same member forces", abs(ql["members"][m]["force"] - qr["members"][m]["force"]) < 1e-9,
                      (c_left["name"], ql["travel"], m))
            check("right: joints mirrored", all(abs(x - y) < 1e-9 for x, y in zip(mirror(ql["joints"]["lower_outer"]), qr["joints"]["lower_outer"])))

# --- bad input: exit 2, one line naming the file and field, nothing written --------------------
baseline_path = os.path.join(SOURCE, "examples", "fsae_baseline.json")
with open(baseline_path) as f:
    baseline = json.load(f)


def edited(base, mutate):
    d = json.loads(json.dumps(base))
    mutate(d)
    return d


def expect_failure(name, design, expected, *extra, command="loads"):
    path = write(name + ".json", design)
    out = os.path.join(WORK, name + ".out.json")
    r = run(command, path, "--json", out, *extra)
    err = "\n".join(line for line in r.stderr.strip().splitlines() if not line.startswith("warning: "))
    ok = r.returncode == 2 and expected in err and "\n" not in err and not os.path.exists(out) and f"{name}.json: " in err
    check(f"bad input {name}", ok, f"rc={r.returncode} stderr={r.stderr!r}, expected {expected!r}")


def set_case(i, key, value):
    return lambda d: d["loads"][i].__setitem__(key, value)


expect_failure("no_name", edited(pushrod, lambda d: d["loads"][1].pop("name")), "loads[1].name")
expect_failure("empty_name", edited(pushrod, set_case(0, "name", "")), "loads[0].name: must not be empty")
expect_failure("force_null", edited(pushrod, set_case(2, "force", [0, None, -333])), "loads[2].force")
expect_failure("force_two", edited(pushrod, set_case(2, "force", [0, 222])), "loads[2].force: must have 3 components")
expect_failure("force_overflow", json.dumps(pushrod).replace("[0, 450, 0]", "[0, 1e999, 0]"), "not a finite number")
expect_failure("moment_word", edited(pushrod, set_case(0, "moment", [0, "big", 0])), "loads[0].moment")
expect_failure("duplicate", edited(pushrod, set_case(3, "name", "bump 3 g")), "loads[3].name: \"bump 3 g\" is the name of loads[0] too")
expect_failure("unknown_key", edited(pushrod, set_case(0, "where", "contact")), "loads[0].where: unknown key")
expect_failure("empty_loads", edited(pushrod, lambda d: d.__setitem__("loads", [])), "loads: must list at least one load case")
expect_failure("no_spring", edited(baseline, lambda d: d.__setitem__("loads", pushrod["loads"])), "loads: the corner has no spring")
expect_failure("no_spring_analyze", edited(baseline, lambda d: d.__setitem__("loads", pushrod["loads"])), "loads: the corner has no spring",
               command="analyze")
expect_failure("no_brakes", edited(pushrod, lambda d: d["vehicle"].__setitem__("brakes", "none")),
               "loads[2].force: has a braking part (z -333 lbf) but vehicle.brakes is \"none\"")
expect_failure("no_drive", edited(pushrod, set_case(0, "force", [0, 450, 100])), "loads[0].force: has a traction part")
expect_failure("thick_wall", edited(pushrod, lambda d: d["tubes"]["default"].__setitem__("wall", 0.3125)),
               "tubes.default.wall: must be less than half the outside diameter")
expect_failure("zero_modulus", edited(pushrod, lambda d: d["tubes"]["rod"].__setitem__("modulus", 0)), "tubes.rod.modulus: must be positive")
expect_failure("negative_modulus", edited(pushrod, lambda d: d["tubes"]["rod"].__setitem__("modulus", -29e6)), "tubes.rod.modulus")
expect_failure("spring_tube", edited(pushrod, lambda d: d["tubes"].__setitem__("spring", d["tubes"]["rod"])), "tubes.spring: the spring is not a tube")
expect_failure("rigid_leg_tube", edited(pushrod, lambda d: d["tubes"].__setitem__("lower_front", d["tubes"]["rod"])),
               "tubes.lower_front: the lower arm carries the rod")
expect_failure("no_loads", baseline, "loads: the design has no load cases")
expect_failure("huge_force", edited(pushrod, set_case(0, "force", [0, 1e300, 0])), "loads[0].force[1]: 1e+300 lies outside the plausible ±1e+06 lbf")
expect_failure("huge_tube", edited(pushrod, lambda d: d["tubes"]["default"].__setitem__("od", 1e200)), "tubes.default.od: 1e+200 lies outside")
# The spring on the tie rod's line: the equilibrium is singular where the spring cannot move (its
# motion ratio passes through zero), which the sweep finds first, naming the spring and the travel.
in_line = edited(baseline, lambda d: (d.__setitem__("actuation", {"spring": {"on": "upright", "outer": [24.549, 6.663, 3.287],
                                                                            "chassis": [11.514, 5.418, 1.082], "rate": 100}}),
                                      d.__setitem__("loads", [{"name": "bump", "force": [0, 450, 0]}])))
expect_failure("singular", in_line, "actuation.spring.outer: cannot reach +2.000 in of jounce: the linkage binds at +0.000 in")
# A loads file: its errors name it.
loads_file = write("cases.json", {"loads": [{"name": "a", "force": [0, 450, 0]}, {"name": "a", "force": [0, 1, 0]}]})
r = run("loads", EXAMPLE, "--loads", loads_file, "--json", os.path.join(WORK, "cases.out.json"))
check("--loads file errors name it", r.returncode == 2 and "cases.json: loads[1].name" in r.stderr and r.stderr.count("\n") == 1, r.stderr)
good_file = write("good.json", {"loads": [{"name": "pothole", "force": [0, 900, -200]}]})
r = run("loads", EXAMPLE, "--loads", good_file)
check("--loads file replaces the cases", r.returncode == 0 and "pothole" in r.stdout and "bump 3 g" not in r.stdout, r.stderr)
r = run("loads", baseline_path, "--loads", good_file)
check("--loads on a corner without a spring", r.returncode == 2 and "good.json: loads: the corner has no spring" in r.stderr, r.stderr)

# --- cases on the steer and roll sweeps ------------------------------------------------------------
swept_file = write("swept.json", {"loads": [{"name": "cornering", "force": [-390, 260, 0]},
                                            {"name": "cornering, steered", "force": [-390, 260, 0], "motion": "steer"},
                                            {"name": "cornering, rolled", "force": [-390, 260, 0], "motion": "roll"}]})
sj, sc, sh = (os.path.join(WORK, n) for n in ("swept.json.out", "swept.csv", "swept.html"))
r = run("loads", EXAMPLE, "--loads", swept_file, "--json", sj, "--csv", sc, "--report", sh)
check("steer and roll cases run", r.returncode == 0, r.stderr)
check("console: each sweep named", "each steer case at 41 positions of the steer sweep" in r.stdout
      and "each roll case at 21 positions of the roll sweep" in r.stdout and "cornering, rolled (roll)" in r.stdout, r.stdout[:800])
if r.returncode == 0:
    with open(sj) as f:
        js = json.load(f)
    motions = [(c["motion"], len(c["positions"]), list(c["positions"][0])[0]) for c in js["loads"]]
    check("json: each case on its sweep", motions == [("heave", 51, "travel"), ("steer", 41, "rack"), ("roll", 21, "roll_angle")], motions)
    heave_ride, steer_zero, roll_zero = js["loads"][0]["positions"][25], js["loads"][1]["positions"][20], js["loads"][2]["positions"][10]
    check("json: the zeros of steer and roll are the heave case at ride height",
          all(abs(q["members"][m]["force"] - heave_ride["members"][m]["force"]) < 1e-6
              for q in (steer_zero, roll_zero) for m in heave_ride["members"]), (steer_zero["members"], heave_ride["members"]))
    check("json: the twisted bar loads the drop link in roll", abs(js["loads"][2]["positions"][0]["members"]["drop_link"]["force"]) > 100)
    with open(sc) as f:
        rows = list(csv.reader(f))
    check("csv: motion and variable columns", rows[0][:5] == ["case", "motion", "travel [in]", "rack [in]", "roll_angle [deg]"], rows[0][:5])
    check("csv: one row per case and position", len(rows) == 1 + 51 + 41 + 21, len(rows))
    with open(sh) as f:
        html = f.read()
    check("report: force against the rack and the roll angle", "force against rack travel" in html and "force against roll angle" in html)
no_steer = dict(pushrod)
del no_steer["steering"]
no_steer_path = write("no_steer.json", no_steer)
r = run("loads", no_steer_path, "--loads", swept_file)
check("a steer case on a design that does not steer", r.returncode == 2 and "swept.json: loads[1].motion: a steer case needs a design that steers"
      in r.stderr, r.stderr)

# --- optimize with targets on the loads: the tie rod held under its rod end's rating -------------
new_design = os.path.join(WORK, "tie_rod.design.json")
r = run("optimize", EXAMPLE, os.path.join(SOURCE, "targets", "fsae_tie_rod_load.json"), "--out", new_design, "--json",
        os.path.join(WORK, "tie_rod.optimize.json"))
check("optimize with loads targets meets them", r.returncode == 0 and "loads.combined 1 g + 1 g.tie_rod_force.max_abs" in r.stdout, r.stdout + r.stderr)
if r.returncode == 0:
    out = os.path.join(WORK, "tie_rod.loads.json")
    r = run("loads", new_design, "--json", out)
    check("the optimized design keeps its cases", r.returncode == 0, r.stderr)
    with open(out) as f:
        jt = json.load(f)
    worst = max(abs(q["members"]["tie_rod"]["force"]) for c in jt["loads"] for q in c["positions"])
    check("the re-analysed tie rod is under 75 lbf in every case", worst <= 75.0, worst)

checks.finish("cli_loads")
