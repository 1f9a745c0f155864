#!/usr/bin/env python3
"""Regenerates fuzz/corpus/ and fuzz/json.dict: seed inputs for the libFuzzer targets.

Seeds are the tests' bad inputs, re-created from the test sources:
  - tests/cli_bad_input.cmake: its file(READ ...) / string(REPLACE ...) / expect_failure(...) are
    interpreted (a tiny subset of CMake), so new cases there are picked up by rerunning this;
  - tests/design_reader_test.cpp, tests/targets_reader_test.cpp: their JSON edits, transcribed
    below (keep in step when those tests grow);
plus a few good variants the examples do not show (wheel angles, a spindle, a right corner, a
direct-acting spring), and per-point tolerance files for readTolerances.
The examples/*.json and targets/*.json themselves are not copied here: scripts/fuzz.sh adds the
current ones to each run's corpus. Run from anywhere: python3 fuzz/make_corpus.py
"""
import copy
import hashlib
import json
import os
import re
import shutil

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "fuzz", "corpus")


def read(rel):
    with open(os.path.join(ROOT, rel), encoding="utf-8") as f:
        return f.read()


def dump(j):
    return json.dumps(j, separators=(",", ":"), ensure_ascii=False)


# --- tests/cli_bad_input.cmake, interpreted ---------------------------------------------------

def cmake_commands(text):
    """(name, [args]) for each command; quoted args keep a flag so ${} expands only in them."""
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == "#":
            while i < n and text[i] != "\n":
                i += 1
            continue
        m = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)\s*\(").match(text, i)
        if not m:
            i += 1
            continue
        name, i = m.group(1), m.end()
        args, depth = [], 0
        while i < n:
            c = text[i]
            if c == '"':
                j, buf = i + 1, []
                while text[j] != '"':
                    if text[j] == "\\":
                        buf.append(text[j:j + 2])
                        j += 2
                    else:
                        buf.append(text[j])
                        j += 1
                args.append(("q", "".join(buf)))
                i = j + 1
            elif c == "(":
                depth += 1
                i += 1
            elif c == ")":
                if depth == 0:
                    i += 1
                    break
                depth -= 1
                i += 1
            elif c.isspace():
                i += 1
            elif c == "#":
                while i < n and text[i] != "\n":
                    i += 1
            else:
                j = i
                while j < n and not text[j].isspace() and text[j] not in '()"':
                    j += 1
                args.append(("u", text[i:j]))
                i = j
        yield name, args


def cmake_value(arg, variables):
    kind, raw = arg
    out = re.sub(r"\$\{([A-Za-z0-9_]+)\}", lambda m: variables.get(m.group(1), ""), raw)
    if kind == "q":
        out = re.sub(r"\\(.)", lambda m: {"n": "\n", "t": "\t", "r": "\r"}.get(m.group(1), m.group(1)), out)
    return out


def cli_bad_inputs():
    variables = {"SOURCE_DIR": ROOT}
    seeds = {}
    in_function = False
    for name, args in cmake_commands(read("tests/cli_bad_input.cmake")):
        if name in ("function", "endfunction"):
            in_function = name == "function"
        elif in_function:
            continue  # the body of expect_failure itself
        elif name == "file" and args and args[0][1] == "READ":
            path = cmake_value(args[1], variables)
            with open(path, encoding="utf-8") as f:
                variables[args[2][1]] = f.read()
        elif name == "string" and args and args[0][1] == "REPLACE":
            match, repl, out, src = (cmake_value(a, variables) for a in args[1:5])
            if match not in src:
                print(f"warning: cli_bad_input.cmake: string(REPLACE) for {out} matches nothing")
            variables[out] = src.replace(match, repl)
        elif name == "expect_failure":
            seeds["cli_" + args[0][1]] = cmake_value(args[1], variables)
    return seeds


# --- tests/design_reader_test.cpp, transcribed ------------------------------------------------

def design_seeds():
    base_text = read("examples/fsae_baseline.json")
    base = json.loads(base_text)
    hp = lambda j: j["hardpoints"]
    edits = {
        # MissingUnknownAndDuplicateFields
        "no_tie_rod_outer": lambda j: hp(j).pop("tie_rod_outer"),
        "no_vehicle": lambda j: j.pop("vehicle"),
        "no_wheelbase": lambda j: j["vehicle"].pop("wheelbase"),
        "vehicel": lambda j: j.__setitem__("vehicel", 1),
        "stpes": lambda j: j["analysis"].__setitem__("stpes", 3),
        "tie_rod_outr": lambda j: hp(j).__setitem__("tie_rod_outr", [1, 2, 3]),
        # WrongTypesAndNonFiniteNumbers
        "wheelbase_string": lambda j: j["vehicle"].__setitem__("wheelbase", "75"),
        "name_number": lambda j: j.__setitem__("name", 3),
        "hardpoints_array": lambda j: j.__setitem__("hardpoints", []),
        "point_string": lambda j: hp(j).__setitem__("upper_outer", "23.4, 14.85, -0.92"),
        "coordinate_null": lambda j: hp(j)["upper_outer"].__setitem__(1, None),
        # HardPointsNeedThreeCoordinates
        "two_coordinates": lambda j: hp(j).__setitem__("lower_outer", [24.07, 5.0]),
        "four_coordinates": lambda j: hp(j).__setitem__("lower_outer", [24.07, 5.0, 0.0, 1.0]),
        # DegenerateGeometry
        "upper_pivots_coincide": lambda j: hp(j).__setitem__("upper_rear_inner", hp(j)["upper_front_inner"]),
        "lower_pivots_coincide": lambda j: hp(j).__setitem__("lower_rear_inner", hp(j)["lower_front_inner"]),
        "ball_joints_coincide": lambda j: hp(j).__setitem__("upper_outer", hp(j)["lower_outer"]),
        "patch_off_ground": lambda j: hp(j)["contact_patch"].__setitem__(1, 0.3),
        "patch_not_below": lambda j: hp(j)["contact_patch"].__setitem__(2, 0.5),
        "tie_rod_zero": lambda j: hp(j).__setitem__("tie_rod_outer", hp(j)["tie_rod_inner"]),
        "tie_rod_on_axis": lambda j: hp(j).__setitem__("tie_rod_outer", [23.735, 9.925, -0.46]),
        "upper_on_pivot_axis": lambda j: hp(j).__setitem__("upper_outer", [8.27, 11.75, 0.0]),
        "upper_level_with_lower": lambda j: hp(j)["upper_outer"].__setitem__(1, 5.0),
        "wheel_center_on_ground": lambda j: hp(j)["wheel_center"].__setitem__(1, 0.0),
        # ValuesOutsideTheirMeaning
        "travel_zero": lambda j: j["analysis"].__setitem__("travel", 0),
        "travel_negative": lambda j: j["analysis"].__setitem__("travel", -4),
        "steps_zero": lambda j: j["analysis"].__setitem__("steps", 0),
        "steps_fraction": lambda j: j["analysis"].__setitem__("steps", 2.5),
        "axle_middle": lambda j: j["vehicle"].__setitem__("axle", "middle"),
        "units_cm": lambda j: j.__setitem__("units", "cm"),
        "frame_sae": lambda j: j.__setitem__("frame", "sae"),
        "brakes_yes": lambda j: j["vehicle"].__setitem__("brakes", "yes"),
        "drive_rear": lambda j: j["vehicle"].__setitem__("drive", "rear"),
        "bias_160": lambda j: j["vehicle"].__setitem__("brake_bias_front", 160),
        "bias_negative": lambda j: j["vehicle"].__setitem__("brake_bias_front", -1),
        "cg_negative": lambda j: j["vehicle"].__setitem__("cg_height", -12),
        "wheelbase_zero": lambda j: j["vehicle"].__setitem__("wheelbase", 0),
        # DefaultsAsStated (good)
        "defaults_front": lambda j: ([j.pop(k) for k in ("analysis", "units", "frame", "name")],
                                     [j["vehicle"].pop(k) for k in ("brakes", "drive", "brake_bias_front")]),
        "defaults_rear": lambda j: (j["vehicle"].__setitem__("axle", "rear"), j["vehicle"].pop("drive"),
                                    j.pop("steering"), j.__setitem__("units", "mm"), j.pop("analysis")),
        # Good variants the examples do not show.
        "wheel_angles": lambda j: (hp(j).pop("contact_patch"),
                                   j.__setitem__("wheel", {"static_camber": -1.0, "static_toe": 0.2})),
        "spindle": lambda j: (hp(j).pop("contact_patch"), hp(j).__setitem__("spindle", [24.0, 9.75, 0.0])),
        "spindle_and_patch": lambda j: hp(j).__setitem__("spindle", [24.0, 9.75, 0.0]),
        "right_side": lambda j: (j.__setitem__("side", "right"),
                                 [p.__setitem__(0, -p[0]) for p in hp(j).values()]),
        "no_steering_c_factor": lambda j: j["steering"].pop("c_factor"),
        "fine_sweep": lambda j: j["analysis"].update({"steps": 200, "roll": 5.0, "roll_steps": 50}),
    }
    seeds = {}
    for name, edit in edits.items():
        j = copy.deepcopy(base)
        edit(j)
        seeds["test_" + name] = dump(j)
    seeds["test_malformed"] = '{\n  "name": "x",\n  oops\n}'
    seeds["test_empty"] = ""
    seeds["test_array"] = "[1, 2]"
    seeds["test_units_twice"] = base_text.replace('"units": "in",', '"units": "in", "units": "mm",', 1)
    seeds["test_overflow"] = base_text.replace("[23.40, 14.85, -0.92]", "[23.40, 1e999, -0.92]", 1)

    # A direct-acting spring on the pushrod example (no rocker, no bar).
    pushrod = json.loads(read("examples/fsae_pushrod.json"))
    pushrod["actuation"] = {"spring": {"on": "lower_arm", "outer": [20, 5.5, 0], "chassis": [8.0, 15.0, 0.0],
                                       "rate": 150.0, "preload": 10.0}}
    seeds["test_direct_spring"] = dump(pushrod)
    return seeds


# --- tests/targets_reader_test.cpp, transcribed -----------------------------------------------

GOOD_TARGETS = {
    "units": "in", "frame": "slasim",
    "variables": [{"point": "upper_outer", "axis": "y", "range": 1.0},
                  {"point": "tie_rod_inner", "axis": "x", "min": 5.0, "max": 7.0}],
    "targets": [{"metric": "camber", "statistic": "gain", "value": -2.0, "tolerance": 0.02},
                {"metric": "toe", "statistic": "max_abs_change", "max": 0.05, "window": [-1.0, 1.0]}],
}


def targets_seeds():
    v = lambda j, i: j["variables"][i]
    t = lambda j, i: j["targets"][i]
    edits = {
        "good": lambda j: None,
        "steer_and_roll": lambda j: (j["targets"].append({"motion": "steer", "metric": "ackermann", "statistic": "min",
                                                           "window": [0.5, 1.0], "min": 40.0}),
                                     j["targets"].append({"motion": "roll", "metric": "camber_ground_left",
                                                          "statistic": "gain", "value": -0.6, "tolerance": 0.05})),
        "steer_mean_steer": lambda j: t(j, 0).update({"motion": "steer", "metric": "mean_steer"}),
        "roll_camber": lambda j: t(j, 0).__setitem__("motion", "roll"),
        "motion_yaw": lambda j: t(j, 0).__setitem__("motion", "yaw"),
        "ackermann_max": lambda j: j["targets"].__setitem__(1, {"motion": "steer", "metric": "ackermann",
                                                                 "statistic": "max", "max": 60.0}),
        "roll_window": lambda j: j["targets"].__setitem__(1, {"motion": "roll", "metric": "toe_left", "statistic": "max",
                                                               "max": 1.0, "window": [0, 5]}),
        "motion_ratio": lambda j: t(j, 0).__setitem__("metric", "motion_ratio"),
        "iso_axis_z": lambda j: v(j, 0).__setitem__("axis", "z"),
        "linked_points": lambda j: j["variables"].__setitem__(0, {"points": ["upper_front_inner", "upper_rear_inner"],
                                                                  "axis": "z", "range": 1.0}),
        "one_linked_point": lambda j: j["variables"].__setitem__(0, {"points": ["upper_outer"], "axis": "y", "range": 1}),
        "linked_twice": lambda j: j["variables"].__setitem__(0, {"points": ["upper_outer", "tie_rod_inner"],
                                                                 "axis": "x", "range": 1}),
        "point_and_points": lambda j: v(j, 0).__setitem__("points", ["upper_outer"]),
        "camber_gain_name": lambda j: t(j, 0).__setitem__("metric", "camber_gain"),
        "statistic_mean": lambda j: t(j, 0).__setitem__("statistic", "mean"),
        "upper_ball": lambda j: v(j, 0).__setitem__("point", "upper_ball"),
        "axis_w": lambda j: v(j, 1).__setitem__("axis", "w"),
        "wieght": lambda j: t(j, 0).__setitem__("wieght", 2),
        "min_above_max": lambda j: t(j, 1).__setitem__("min", 0.1),
        "start_outside": lambda j: v(j, 1).__setitem__("min", 6.5),
        "max_below_min": lambda j: v(j, 1).__setitem__("max", 4.0),
        "window_outside": lambda j: t(j, 1).__setitem__("window", [-1.0, 3.0]),
        "window_reversed": lambda j: t(j, 1).__setitem__("window", [1.0, -1.0]),
        "range_negative": lambda j: v(j, 0).__setitem__("range", -1.0),
        "range_and_min": lambda j: v(j, 0).__setitem__("min", 1.0),
        "no_tolerance": lambda j: t(j, 0).pop("tolerance"),
        "no_max": lambda j: t(j, 1).pop("max"),
        "anti_squat": lambda j: t(j, 0).__setitem__("metric", "anti_squat"),
        "variable_twice": lambda j: j["variables"].__setitem__(1, copy.deepcopy(v(j, 0))),
        "contact_patch": lambda j: v(j, 0).__setitem__("point", "contact_patch"),
        "no_variables": lambda j: j.__setitem__("variables", []),
        # AxesAndValuesFollowTheTargetsFilesOwnFrameAndUnit
        "relative_to_design": lambda j: (j.update({"units": "design", "frame": "design"}), v(j, 0).__setitem__("axis", "z")),
        "no_units": lambda j: j.pop("units"),
        "frame_sae": lambda j: j.__setitem__("frame", "sae"),
        "mm_iso": lambda j: (j.update({"units": "mm", "frame": "iso8855"}), v(j, 0).update({"axis": "z", "range": 25.4}),
                             v(j, 1).update({"axis": "y", "min": 127.0, "max": 178.0})),
        # tests/hostile_input_test.cpp
        "range_tiny": lambda j: v(j, 0).__setitem__("range", 1e-300),
        # Beyond the tests: the spring linkage's points and metrics, weights, slope windows.
        "rod_inner": lambda j: (v(j, 0).__setitem__("point", "rod.inner"),
                                t(j, 0).update({"metric": "motion_ratio", "statistic": "static", "value": 1.0})),
        "slope_window": lambda j: t(j, 1).update({"statistic": "slope", "window": [0.0, 2.0], "weight": 3.0}),
    }
    seeds = {}
    for name, edit in edits.items():
        j = copy.deepcopy(GOOD_TARGETS)
        edit(j)
        seeds["test_" + name] = dump(j)
    return seeds


def tolerance_seeds():
    return {
        "readme": '{"upper_outer": 0.005, "tie_rod_inner": [0.001, 0.001, 0.003]}',
        "studies_test": '{ "tie_rod_inner": [0, 0.01, 0] }',
        "cli_unknown_point": '{ "upper_outr": 0.01 }',
        "linkage_points": '{"rod.inner": 0.01, "rocker.axis[0]": [0.002, 0, 0.002], "anti_roll_bar.axis[1]": 0.0}',
        "negative": '{"upper_outer": -0.005}',
        "two_axes": '{"upper_outer": [0.001, 0.002]}',
        "string": '{"upper_outer": "0.005"}',
        "null_axis": '{"upper_outer": [0.001, null, 0.002]}',
        "duplicate": '{"upper_outer": 0.001, "upper_outer": 0.002}',
        "overflow": '{"upper_outer": 1e999}',
        "array": "[0.001]",
        "empty_object": "{}",
        "empty": "",
        "malformed": '{"upper_outer": 0.005,',
    }


# --- the dictionary: JSON syntax and every name the readers know --------------------------------

def dictionary(all_seeds):
    words = set()
    for rel in ("include/slasim/metric_info.hpp", "include/slasim/hardpoints.hpp", "include/slasim/statistics.hpp",
                "src/core/names.cpp"):
        words.update(re.findall(r'"([a-z][a-z0-9_.\[\]]*)"', read(rel)))
    for text in all_seeds:
        try:
            j = json.loads(text)
        except ValueError:
            continue
        stack = [j]
        while stack:
            x = stack.pop()
            if isinstance(x, dict):
                words.update(x.keys())
                stack.extend(x.values())
            elif isinstance(x, list):
                stack.extend(x)
            elif isinstance(x, str) and len(x) < 40:
                words.add(x)
    lines = ["# JSON syntax and the names slasim's readers know (fuzz/make_corpus.py)."]
    for tok in ["{", "}", "[", "]", ":", ",", '"', "true", "false", "null", "-0", "1e308", "1e-308", "4.9e-324",
                "1e999", "-1", "0.5", "2147483648", "100000", "\\u0000", "\\ud800"]:
        lines.append(json.dumps(tok))
    for w in sorted(words):
        if w and all(32 <= ord(c) < 127 for c in w):
            lines.append(json.dumps('"' + w + '"'))
    return "\n".join(lines) + "\n"


def write_corpus(name, seeds):
    folder = os.path.join(OUT, name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    seen = set()
    for key in sorted(seeds):
        data = seeds[key].encode("utf-8")
        digest = hashlib.sha1(data).hexdigest()
        if digest in seen:
            continue
        seen.add(digest)
        with open(os.path.join(folder, key + ".json"), "wb") as f:
            f.write(data)
    print(f"{name}: {len(seen)} seeds")


def main():
    design = {**cli_bad_inputs(), **design_seeds()}
    targets = targets_seeds()
    tolerances = tolerance_seeds()
    write_corpus("fuzz_design_reader", design)
    write_corpus("fuzz_targets_reader", targets)
    write_corpus("fuzz_study_inputs", tolerances)
    shipped = [read(os.path.join(d, f)) for d in ("examples", "targets") for f in os.listdir(os.path.join(ROOT, d))]
    with open(os.path.join(ROOT, "fuzz", "json.dict"), "w", encoding="utf-8") as f:
        f.write(dictionary(list(design.values()) + list(targets.values()) + list(tolerances.values()) + shipped))


if __name__ == "__main__":
    main()
