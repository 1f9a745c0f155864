#!/usr/bin/env python3
"""slasim serve, end to end over HTTP (python3 standard library only).

Usage: serve_api_test.py SLASIM SOURCE_DIR WORK_DIR

Starts `slasim serve --port 0` on a copy of the baseline, reads the URL it prints, and checks
every endpoint against the command line (the same bytes as `analyze --json`, `sensitivity
--json`, `analyze --csv`, `optimize --pareto --json`), then bad input of every kind: malformed JSON (line and column),
bad designs and targets (the field named), oversize bodies (413), foreign Origin and Host (403),
raw garbage on the socket. Ends by checking that the server still answers, then stops it with
SIGTERM and expects a clean exit. The server is killed on any failure too.
"""
import http.client
import json
import os
import select
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.parse

SLASIM, SOURCE, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
EXAMPLES = os.path.join(SOURCE, "examples")
TARGETS = os.path.join(SOURCE, "targets", "fsae_improved.json")

passed, failed = 0, 0
servers = []


def check(name, condition, detail=""):
    global passed, failed
    if condition:
        passed += 1
    else:
        failed += 1
        print(f"FAIL {name}: {detail}", flush=True)


def start_server(*args):
    """Starts slasim serve with --port 0 and returns (process, host, port) once it prints its URL."""
    proc = subprocess.Popen([SLASIM, "serve", *args, "--port", "0"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    servers.append(proc)
    ready, _, _ = select.select([proc.stdout], [], [], 10)
    if not ready:
        raise RuntimeError("slasim serve printed no URL within 10 s")
    line = proc.stdout.readline().decode()
    if not line.startswith("slasim serve: http://"):
        raise RuntimeError(f"unexpected first line {line!r}; stderr: {proc.stderr.read1().decode()}")
    url = urllib.parse.urlparse(line.split(": ", 1)[1].strip())
    return proc, url.hostname, url.port


def request(port, method, path, body=None, headers=None, host=None):
    """One request on a fresh connection: (status, headers, body bytes)."""
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
    try:
        h = dict(headers or {})
        if host is not None:
            conn.putrequest(method, path, skip_host=True)
            conn.putheader("Host", host)
            data = body if isinstance(body, (bytes, type(None))) else json.dumps(body).encode()
            for k, v in h.items():
                conn.putheader(k, v)
            conn.putheader("Content-Length", str(len(data or b"")))
            conn.endheaders(data)
        else:
            data = body if isinstance(body, (bytes, type(None))) else json.dumps(body).encode()
            conn.request(method, path, body=data, headers=h)
        r = conn.getresponse()
        return r.status, {k.lower(): v for k, v in r.getheaders()}, r.read()
    finally:
        conn.close()


def as_json(b):
    try:
        return json.loads(b)
    except ValueError:
        return None


def cli(*args):
    return subprocess.run([SLASIM, *args], capture_output=True, timeout=60)


def load(path):
    with open(path) as f:
        return json.load(f)


def error_of(status, body):
    j = as_json(body)
    return j if isinstance(j, dict) and "error" in j and "field" in j else None


def run():
    os.makedirs(WORK, exist_ok=True)
    design_path = os.path.join(WORK, "design.json")
    shutil.copyfile(os.path.join(EXAMPLES, "fsae_baseline.json"), design_path)
    baseline = load(design_path)
    targets = load(TARGETS)
    proc, host, port = start_server(design_path)
    check("binds to 127.0.0.1 by default", host == "127.0.0.1", host)

    # --- the page and its files
    s, h, b = request(port, "GET", "/")
    check("GET / is the page", s == 200 and h.get("content-type", "").startswith("text/html") and b"app.js" in b, s)
    check("GET / has a content security policy", "default-src 'self'" in h.get("content-security-policy", ""), h)
    for asset in ["/app.js", "/views.js", "/style.css"]:
        s, h, b = request(port, "GET", asset)
        check(f"GET {asset}", s == 200 and len(b) > 100, s)
    for bad in ["/nope.js", "/web/index.html", "/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/api/nothing"]:
        s, h, b = request(port, "GET", bad)
        check(f"GET {bad} is 404 JSON", s == 404 and error_of(s, b) is not None, (s, b[:200]))

    # --- session
    s, h, b = request(port, "GET", "/api/session")
    j = as_json(b)
    check("session", s == 200 and j["can_save"] is True and j["file"] == "design.json", (s, b[:300]))
    check("session design in the file's form", j["design"]["hardpoints"]["upper_outer"] == baseline["hardpoints"]["upper_outer"], j)

    # --- analyze: exactly `analyze --json`, for any frame and units
    for example in ["fsae_baseline", "fsae_baseline_iso_mm", "fsae_pushrod", "rear_inboard_drive"]:
        path = os.path.join(EXAMPLES, example + ".json")
        out = os.path.join(WORK, example + ".analysis.json")
        r = cli("analyze", path, "--json", out)
        with open(path, "rb") as f:
            s, h, b = request(port, "POST", "/api/analyze", f.read(), {"Content-Type": "application/json"})
        with open(out, "rb") as f:
            expected = f.read()
        check(f"analyze {example} equals analyze --json", r.returncode == 0 and s == 200 and b == expected, (s, b[:200]))
    s, h, b = request(port, "POST", "/api/analyze?plots=1", baseline)
    j = as_json(b)
    with open(os.path.join(WORK, "fsae_baseline.analysis.json")) as f:
        expected = json.load(f)
    plots = j.pop("plots", None) if j else None
    check("analyze?plots=1 keeps the analysis", j == expected, "differs")
    check("analyze?plots=1 adds the plots", plots and all({"id", "title", "svg"} <= set(p) for p in plots)
          and any(p["id"] == "plot-camber" for p in plots), plots and plots[0].keys())

    # --- plots: the reference curves, the tables, the timing
    s, h, b = request(port, "POST", "/api/plots", {"design": baseline, "targets": targets})
    j = as_json(b)
    check("plots", s == 200 and len(j["plots"]) >= 12 and len(j["targets"]) == 5, (s, b[:300]))
    check("plots: every plot has the reference", all('data-series="reference"' in p["svg"] for p in j["plots"]
                                                       if p["id"].startswith("plot-camber")), "no reference series")
    check("plots: Server-Timing", "total;dur=" in h.get("server-timing", ""), h)
    check("plots: targets judged", [t["met"] for t in j["targets"]] == [False] * 5, j["targets"])
    summary = {r["name"]: r["value"] for r in j["summary"]}
    check("plots: camber gain as analyze", summary["camber_gain"] == expected["summary"]["camber_gain"], summary)
    # --- metadata: the registry, from which the page labels these tables; every row the plots'
    # reply lists (and every key of analyze --json) is described there, in the same words
    s, h, b = request(port, "GET", "/api/metadata")
    meta = as_json(b)
    check("metadata", s == 200 and h.get("content-type", "").startswith("application/json") and meta
          and {"quantities", "motions", "metrics", "statistics", "summary"} <= set(meta), (s, b[:300]))
    metrics = {m["name"]: m for m in meta["metrics"]}
    values = {v["key"]: v for v in meta["summary"]}
    check("metadata: every metric, once", len(metrics) == len(meta["metrics"]) == 46, len(meta["metrics"]))
    check("metadata: the motions in order", [m["name"] for m in meta["motions"]] == ["heave", "steer", "roll"], meta["motions"])
    check("metadata: every metric has a description and motions",
          all(m["description"].endswith(".") and m["motions"] and m["unit"]["in"] and m["unit"]["mm"] for m in meta["metrics"]),
          [m["name"] for m in meta["metrics"] if not m["description"]])
    for r in j["static"]:
        m = metrics.get(r["name"])
        check(f"metadata: static {r['name']}", m and m["label"] == r["label"] and m["unit"]["in"] == r["unit"], (r, m))
    for r in j["summary"]:
        v = values.get(r["name"])
        check(f"metadata: summary {r['name']}", v and v["label"] == r["label"] and v["unit"]["in"] == r["unit"], (r, v))
    check("metadata: every key of analyze --json", set(expected["static"]) - {"fvic", "svic"} <= set(metrics)
          and set(expected["summary"]) <= set(values), set(expected["summary"]) - set(values))
    check("metadata: camber", metrics["camber"]["label"] == "camber" and metrics["camber"]["unit"] == {"in": "deg", "mm": "deg"}
          and metrics["kingpin_inclination"]["short_label"] == "KPI", metrics["camber"])
    check("metadata: units per design unit", values["camber_gain"]["unit"] == {"in": "deg/in", "mm": "deg/mm"}
          and values["roll_stiffness_springs"]["unit"] == {"in": "lbf·in/deg", "mm": "N·mm/deg"}, values["camber_gain"])
    check("metadata: percentages to 2 decimals", metrics["anti_dive"]["decimals"] == 2 and values["ackermann_full_lock"]["decimals"] == 2
          and values["anti_dive_gain"]["decimals"] == 3 and metrics["camber"]["decimals"] == 3, values["ackermann_full_lock"])
    s, h, b = request(port, "POST", "/api/metadata", b"{}")
    check("POST /api/metadata is 405", s == 405 and error_of(s, b) is not None, (s, b[:200]))
    s, h, b = request(port, "HEAD", "/api/metadata")
    check("HEAD /api/metadata", s == 200 and b == b"", (s, b[:100]))

    timings = []
    for _ in range(20):
        s, h, b = request(port, "POST", "/api/plots", {"design": baseline, "reference": baseline})
        timings.append(float(h["server-timing"].split("total;dur=")[1]))
    timings.sort()
    print(f"/api/plots server time over 20 requests: median {timings[10]:.2f} ms, min {timings[0]:.2f} ms, max {timings[-1]:.2f} ms")

    # --- malformed JSON: 400 naming line and column, on every endpoint that takes a body
    bad_json = b'{\n  "name": "x",\n  "units": \n}'
    for path in ["/api/analyze", "/api/plots", "/api/optimize", "/api/sensitivity", "/api/scan", "/api/design-file",
                 "/api/report", "/api/csv", "/api/loads", "/api/save"]:
        s, h, b = request(port, "POST", path, bad_json)
        e = error_of(s, b)
        check(f"malformed JSON on {path}", s == 400 and e and e.get("line") == 4 and e.get("column") == 1
              and "line 4, column 1" in e["error"], (s, b[:300]))
    for body, what in [(b"", "empty"), (b"[1, 2]", "an array"), (b'{"a": NaN}', "NaN"), (b'{"a": 1e999}', "1e999"),
                       (b'{"name": "\xff"}', "invalid UTF-8"), (b"[" * 900000, "deep nesting"),
                       (b'{"a": 1, "a": 2}', "duplicate key"), (bytes(range(256)) * 10, "binary")]:
        s, h, b = request(port, "POST", "/api/plots", body)
        check(f"bad body ({what}) is 400 JSON", s == 400 and error_of(s, b) is not None, (s, b[:200]))

    # --- bad designs: 400 naming the field
    def bad(mutate):
        d = json.loads(json.dumps(baseline))
        mutate(d)
        return d

    cases = [
        (bad(lambda d: d["hardpoints"].pop("upper_outer")), "hardpoints.upper_outer"),
        (bad(lambda d: d["hardpoints"].__setitem__("upper_outer", [1, 2])), "hardpoints.upper_outer"),
        (bad(lambda d: d["vehicle"].__setitem__("cg_height", -12)), "vehicle.cg_height"),
        (bad(lambda d: d.__setitem__("colour", "red")), "colour"),
        (bad(lambda d: d["analysis"].__setitem__("travel", 40)), "analysis.travel"),  # the linkage binds
        (bad(lambda d: d["hardpoints"].__setitem__("lower_outer", d["hardpoints"]["lower_front_inner"])), "hardpoints."),
    ]
    for design, field in cases:
        s, h, b = request(port, "POST", "/api/analyze", design)
        e = error_of(s, b)
        check(f"bad design names {field}", s == 400 and e and e["field"].startswith(field) and e["error"], (s, b[:300]))
        s, h, b = request(port, "POST", "/api/plots", {"design": design})
        e = error_of(s, b)
        check(f"bad design in an envelope names design.{field}", s == 400 and e and e["field"].startswith("design." + field),
              (s, b[:300]))
    s, h, b = request(port, "POST", "/api/plots", {"design": baseline, "extra": 1})
    check("unknown envelope key", s == 400 and error_of(s, b)["field"] == "extra", b[:200])
    s, h, b = request(port, "POST", "/api/plots", {"design": 3})
    check("design not an object", s == 400 and error_of(s, b)["field"] == "design", b[:200])
    s, h, b = request(port, "POST", "/api/plots", {"design": baseline, "reference": cases[2][0]})
    check("bad reference names reference.", s == 400 and error_of(s, b)["field"].startswith("reference."), b[:200])
    bad_targets = json.loads(json.dumps(targets))
    bad_targets["targets"][0]["metric"] = "cambre"
    s, h, b = request(port, "POST", "/api/plots", {"design": baseline, "targets": bad_targets})
    check("bad targets name targets.", s == 400 and error_of(s, b)["field"].startswith("targets.targets[0]"), b[:300])

    page_edit_checks(port)
    drawing_checks(port, baseline)

    # --- loads: exactly `slasim loads --json`; a design without load cases is a 400 naming loads
    pushrod_path = os.path.join(EXAMPLES, "fsae_pushrod.json")
    out = os.path.join(WORK, "pushrod.loads.json")
    r = cli("loads", pushrod_path, "--json", out)
    with open(pushrod_path, "rb") as f:
        s, h, b = request(port, "POST", "/api/loads", f.read(), {"Content-Type": "application/json"})
    with open(out, "rb") as f:
        check("loads equals loads --json", r.returncode == 0 and s == 200 and b == f.read(), (s, b[:200]))
    # ... and the page's table: each case's member forces at ride height in /api/plots
    with open(out) as f:
        cli_loads = json.load(f)
    s, h, b = request(port, "POST", "/api/plots", {"design": load(pushrod_path)})
    page_loads = (as_json(b) or {}).get("loads") or []
    ride = cli_loads["loads"][1]["positions"][25]
    tie = [m for m in (page_loads[1]["members"] if len(page_loads) > 1 else []) if m["name"] == "tie_rod_force"]
    check("plots: the member forces at ride height", s == 200 and len(page_loads) == 4 and tie
          and close_to(tie[0]["force"], ride["members"]["tie_rod"]["force"]), (s, page_loads[:1]))
    spring = [m for m in (page_loads[0]["members"] if page_loads else []) if m["name"] == "spring_force"]
    check("plots: the spring force, compression +", spring and close_to(spring[0]["force"], cli_loads["loads"][0]["positions"][25]["spring_force"]),
          spring)
    s, h, b = request(port, "POST", "/api/plots", {"design": baseline})
    check("plots: no loads without load cases", s == 200 and (as_json(b) or {}).get("loads", 0) is None, b[:100])
    s, h, b = request(port, "POST", "/api/loads", baseline)
    e = error_of(s, b)
    check("loads of a design without cases", s == 400 and e and "loads: the design has no load cases" in e["error"], (s, b[:300]))

    # --- size, origin, host
    big = b'{"name": "' + b"x" * (1 << 20) + b'"}'
    s, h, b = request(port, "POST", "/api/analyze", big)
    check("oversize body is 413", s == 413 and error_of(s, b) is not None, (s, b[:200]))
    s, h, b = request(port, "POST", "/api/analyze", big, {"Content-Type": "application/x-www-form-urlencoded"})
    check("oversize form-encoded body is 413", s == 413, (s, b[:200]))
    s, h, b = request(port, "POST", "/api/analyze", json.dumps(baseline).encode(), {"Content-Type": "application/x-www-form-urlencoded"})
    check("a form-encoded type does not matter", s == 200, (s, b[:200]))
    for origin in ["http://evil.example", "null", f"http://127.0.0.1:{port + 1}", f"https://127.0.0.1:{port}"]:
        s, h, b = request(port, "POST", "/api/analyze", baseline, {"Origin": origin})
        check(f"Origin {origin} is 403", s == 403 and error_of(s, b) is not None, (s, b[:200]))
    for name in ["evil.example", f"evil.example:{port}", "127.0.0.1", f"localhost:{port + 1}", ""]:
        s, h, b = request(port, "GET", "/api/session", host=name)
        check(f"Host {name!r} is 403", s == 403, (s, b[:200]))
    s, h, b = request(port, "GET", "/", host=f"attacker.example:{port}")
    check("DNS rebinding: the page is 403 too", s == 403, s)
    for ok_origin, ok_host in [(f"http://127.0.0.1:{port}", f"127.0.0.1:{port}"), (f"http://localhost:{port}", f"localhost:{port}")]:
        s, h, b = request(port, "POST", "/api/analyze", json.dumps(baseline).encode(), {"Origin": ok_origin}, host=ok_host)
        check(f"Origin {ok_origin} is allowed", s == 200, (s, b[:200]))

    # --- optimize: start, second start refused, poll, cancel
    s, h, b = request(port, "POST", "/api/optimize", {"design": baseline, "targets": bad_targets})
    check("optimize with bad targets", s == 400 and error_of(s, b)["field"].startswith("targets."), b[:200])
    s, h, b = request(port, "POST", "/api/optimize", {"design": baseline, "targets": targets, "options": {"mode": "fast"}})
    check("optimize with a bad option", s == 400 and error_of(s, b)["field"] == "options.mode", b[:200])
    s, h, b = request(port, "POST", "/api/optimize", {"design": baseline, "targets": targets})
    check("optimize starts: 202", s == 202 and "job" in as_json(b), (s, b))
    job = as_json(b)["job"]
    s2, h2, b2 = request(port, "POST", "/api/optimize", {"design": baseline, "targets": targets})
    check("a second optimize while one runs: 409", s2 == 409 and error_of(s2, b2) is not None, (s2, b2))
    seen_running = False
    deadline = time.time() + 30
    while time.time() < deadline:
        s, h, b = request(port, "GET", f"/api/optimize/{job}")
        st = as_json(b)
        if st["state"] == "running":
            seen_running = True
            check("progress while running", {"stage", "evaluations", "best_merit"} <= set(st["progress"]), st)
        else:
            break
        time.sleep(0.02)
    check("optimize done", st["state"] == "done", st.get("state"))
    result = st["result"]
    check("optimize meets fsae_improved", result and result["all_met"] and len(result["targets"]) == 5, result and result["targets"])
    check("optimize result has the new design", result and "design" in result and "hardpoints" in result["design"], result.keys())
    out = os.path.join(WORK, "cli_optimized.json")
    cli_json = os.path.join(WORK, "cli_optimize_result.json")
    r = cli("optimize", design_path, TARGETS, "--out", out, "--json", cli_json)
    cli_result = load(cli_json)
    check("optimize as the CLI (same seed, same coordinates)",
          [v["result"] for v in cli_result["variables"]] == [v["result"] for v in result["variables"]],
          (cli_result["variables"][:2], result["variables"][:2]))
    check("optimize's design is the CLI's --out", result["design"] == load(out), "designs differ")
    s, h, b = request(port, "POST", "/api/analyze", result["design"])
    cli("analyze", out, "--json", os.path.join(WORK, "cli_optimized.analysis.json"))
    with open(os.path.join(WORK, "cli_optimized.analysis.json"), "rb") as f:
        check("the optimized design analyses as analyze --json of --out", s == 200 and b == f.read(), (s, b[:200]))
    print(f"optimize job: seen running {seen_running}, {result['evaluations']} evaluations, {result['seconds']:.3f} s")

    s, h, b = request(port, "POST", "/api/optimize",
                      {"design": baseline, "targets": targets, "options": {"max_evaluations": 5000000}})
    long_job = as_json(b)["job"]
    time.sleep(0.2)
    s, h, b = request(port, "DELETE", f"/api/optimize/{long_job}")
    st = as_json(b)
    check("cancel", s == 200 and st["state"] == "cancelled", (s, b[:300]))
    s, h, b = request(port, "POST", "/api/optimize", {"design": baseline, "targets": targets, "options": {"max_evaluations": 100}})
    check("after a cancel a new optimize starts", s == 202, (s, b))
    request(port, "DELETE", "/api/optimize/" + as_json(b)["job"])
    # --- a trade-off front: bad "pareto" members named, then the front as `optimize --pareto --json`
    for pareto, field in [(3, "pareto"), ({"b": 2}, "pareto.a"), ({"a": 4}, "pareto.b"), ({"a": "foo", "b": 2}, "pareto.a"),
                          ({"a": 4, "b": 99}, "pareto.b"), ({"a": -1, "b": 2}, "pareto.a"), ({"a": 1.5, "b": 2}, "pareto.a"),
                          ({"a": True, "b": 2}, "pareto.a"), ({"a": "99999999999999999999", "b": 2}, "pareto.a"),
                          ({"a": 4, "b": 4}, "pareto.b"), ({"a": "camber.gain", "b": 1}, "pareto.b"),
                          ({"a": 4, "b": 2, "points": 2}, "pareto.points"), ({"a": 4, "b": 2, "points": 51}, "pareto.points"),
                          ({"a": 4, "b": 2, "points": 4.5}, "pareto.points"), ({"a": 4, "b": 2, "colour": 1}, "pareto.colour")]:
        s, h, b = request(port, "POST", "/api/optimize", {"design": baseline, "targets": targets, "pareto": pareto})
        e = error_of(s, b)
        check(f"pareto {json.dumps(pareto)}: 400 naming {field}", s == 400 and e and e["field"] == field and e["error"], (s, b[:200]))
    t0 = time.time()
    s, h, b = request(port, "POST", "/api/optimize", {"design": baseline, "targets": targets,
                                                      "pareto": {"a": "anti_dive.static", "b": "toe.max_abs_change", "points": 4}})
    check("a pareto job starts: 202", s == 202 and "job" in (as_json(b) or {}), (s, b))
    job = as_json(b)["job"]
    stages = set()
    deadline = time.time() + 30
    while time.time() < deadline:
        st = as_json(request(port, "GET", f"/api/optimize/{job}")[2])
        if st["state"] != "running":
            break
        stages.add(st["progress"]["stage"].split(":")[0])
        time.sleep(0.02)
    front_seconds = time.time() - t0
    check("the pareto job is done", st["state"] == "done" and st["progress"]["evaluations"] > 0, (st["state"], st["progress"]))
    check("its progress names the searches", stages and stages <= {"starting", "feasible", "range of A", "point 1 of 4", "point 2 of 4",
                                                                   "point 3 of 4", "point 4 of 4"}, stages)
    front = st["result"] or {"pareto": {"points": []}}
    points = front["pareto"]["points"]
    check("the front has 4 points", len(points) == 4, len(points))
    check("the front is A's labels", front["pareto"]["a"]["label"] == "anti_dive.static" and front["pareto"]["a"]["index"] == 4
          and front["pareto"]["b"]["label"] == "toe.max_abs_change", front["pareto"])
    check("A increases along the front", all(p["a"] < q["a"] for p, q in zip(points, points[1:])), [p["a"] for p in points])
    check("each point: its design, every target and constraint judged",
          all("hardpoints" in p["design"] and len(p["targets"]) == 5 and p["constraints"] == [] for p in points), points and points[0].keys())
    check("the front lists the targets with their start", [t["label"] for t in front.get("targets", [])] ==
          ["camber.static", "camber.gain", "toe.max_abs_change", "roll_center_height.static", "anti_dive.static"], front.get("targets"))
    cli_front = os.path.join(WORK, "front.json")
    r = cli("optimize", design_path, TARGETS, "--pareto", "anti_dive.static,toe.max_abs_change", "--points", "4", "--json", cli_front)
    expected = load(cli_front)["pareto"] if r.returncode == 0 else {"points": []}
    check("the front is the CLI's (A, B, met and design of every point)",
          [(p["a"], p["b"], p["met"], p["design"]) for p in points] == [(p["a"], p["b"], p["met"], p["design"]) for p in expected["points"]],
          (r.returncode, [p["a"] for p in expected["points"]]))
    for k, p in enumerate(points):
        s, h, b = request(port, "POST", "/api/analyze", p["design"])
        check(f"point {k + 1}'s design analyses", s == 200, (s, b[:200]))
        s, h, b = request(port, "POST", "/api/plots", {"design": p["design"], "targets": targets})
        rows = (as_json(b) or {}).get("targets", [])
        check(f"point {k + 1}: its targets as /api/plots judges its design", len(rows) == 5 and all(
            abs(row["value"] - t["result"]) <= 1e-9 * max(1, abs(t["result"])) and row["met"] == t["met"]
            for row, t in zip(rows, p["targets"])), [(row["value"], t["result"]) for row, t in zip(rows, p["targets"])])
    check("A and B of every point are its targets' values", all(p["a"] == p["targets"][4]["result"] and p["b"] == p["targets"][2]["result"]
                                                               for p in points), "")
    print(f"pareto job: 4 points, {st['progress']['evaluations']} evaluations, {front_seconds:.2f} s from start to done")
    s, h, b = request(port, "POST", "/api/optimize", {"design": baseline, "targets": targets, "options": {"max_evaluations": 5000000},
                                                      "pareto": {"a": 4, "b": 2, "points": 50}})
    long_job = as_json(b)["job"]
    time.sleep(0.2)
    t0 = time.time()
    s, h, b = request(port, "DELETE", f"/api/optimize/{long_job}")
    st = as_json(b)
    reached = st["result"]["pareto"]["points"] if st.get("result") else None
    check("a pareto job cancels, with the points reached", s == 200 and st["state"] == "cancelled" and reached is not None
          and len(reached) < 50 and all(p["design"] for p in reached), (s, b[:300]))
    check("a pareto job cancels quickly", time.time() - t0 < 1.5, time.time() - t0)

    for path in ["/api/optimize/999999", "/api/optimize/abc"]:
        s, h, b = request(port, "GET", path)
        check(f"GET {path} is 404", s == 404 and error_of(s, b) is not None, (s, b[:100]))

    # --- sensitivity and scan
    metrics = ["camber.gain", "toe.max_abs_change", "roll_center_height.static"]
    out = os.path.join(WORK, "sensitivity.json")
    cli("sensitivity", design_path, "--metrics", ",".join(metrics), "--json", out)
    s, h, b = request(port, "POST", "/api/sensitivity", {"design": baseline, "metrics": metrics})
    with open(out, "rb") as f:
        check("sensitivity equals sensitivity --json", s == 200 and b == f.read(), (s, b[:200]))
    s, h, b = request(port, "POST", "/api/sensitivity", {"design": baseline})
    check("sensitivity with the default statistics", s == 200 and len(as_json(b)["statistics"]) == 10, b[:200])
    for m, what in [(["camber.gainx"], "unknown statistic"), ([], "empty"), (["camber.gain,toe.gain"], "comma"), ([3], "number")]:
        s, h, b = request(port, "POST", "/api/sensitivity", {"design": baseline, "metrics": m})
        check(f"sensitivity: bad metrics ({what})", s == 400 and error_of(s, b)["field"].startswith("metrics"), b[:200])
    s, h, b = request(port, "POST", "/api/scan", {"design": baseline, "point": "upper_outer", "axis": "y", "from": 14,
                                                  "to": 16, "steps": 4, "metrics": ["camber.gain"]})
    j = as_json(b)
    check("scan", s == 200 and len(j["rows"]) == 5 and j["coordinate"] == "upper_outer.y", b[:300])
    for extra, field in [({"point": "nowhere"}, "point"), ({"axis": "w"}, "axis"), ({"steps": 100000}, "steps"),
                         ({"to": 14}, "to"), ({"point": "contact_patch", "axis": "y"}, "point")]:
        body = {"design": baseline, "point": "upper_outer", "axis": "y", "from": 14, "to": 16}
        body.update(extra)
        s, h, b = request(port, "POST", "/api/scan", body)
        check(f"scan: bad {field}", s == 400 and error_of(s, b)["field"] == field, b[:200])

    # --- files
    s, h, b = request(port, "POST", "/api/design-file", baseline)
    check("design file download", s == 200 and "attachment" in h.get("content-disposition", "") and as_json(b)["hardpoints"]
          == baseline["hardpoints"], (s, h))
    s, h, b = request(port, "POST", "/api/report", baseline)
    check("report download", s == 200 and h["content-type"].startswith("text/html") and b"<svg" in b, s)
    out = os.path.join(WORK, "baseline.csv")
    cli("analyze", design_path, "--csv", out)
    s, h, b = request(port, "POST", "/api/csv", baseline)
    with open(out, "rb") as f:
        check("CSV equals analyze --csv", s == 200 and b == f.read(), s)

    # --- save: only the start file, only when asked, atomically
    before = sorted(os.listdir(WORK))
    edited = json.loads(json.dumps(baseline))
    edited["hardpoints"]["upper_outer"][1] = 15.1
    s, h, b = request(port, "POST", "/api/save", edited)
    check("save", s == 200 and as_json(b)["saved"] == "design.json", (s, b))
    check("save wrote the start file", load(design_path)["hardpoints"]["upper_outer"][1] == 15.1, load(design_path))
    check("save wrote no other file", sorted(os.listdir(WORK)) == before, set(os.listdir(WORK)) ^ set(before))
    r = cli("analyze", design_path)
    check("the saved file analyses", r.returncode == 0, r.stderr)
    s, h, b = request(port, "POST", "/api/save", bad(lambda d: d["analysis"].__setitem__("travel", 40)))
    check("a binding design is not saved", s == 400 and load(design_path)["hardpoints"]["upper_outer"][1] == 15.1, (s, b[:200]))
    elsewhere = os.path.join(WORK, "elsewhere.json")
    s, h, b = request(port, "POST", "/api/save", {"path": elsewhere})
    check("save takes no path from the request", s == 400 and not os.path.exists(elsewhere), b[:200])
    s, h, b = request(port, "POST", "/api/save?path=" + urllib.parse.quote(elsewhere), edited)
    check("nor from the query", s == 200 and not os.path.exists(elsewhere), b[:200])

    # --- garbage on the socket
    for raw in [b"GARBAGE\r\n\r\n", b"GET / HTTP/1.1\r\n" + b"X-A: b\r\n" * 2000 + b"\r\n", b"\x00\xff" * 5000,
                b"POST /api/analyze HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nContent-Length: 100\r\n\r\n{" % port,
                b"POST /api/analyze HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nContent-Length: -5\r\n\r\n" % port,
                b"GET /" + b"a" * 20000 + b" HTTP/1.1\r\n\r\n"]:
        with socket.create_connection(("127.0.0.1", port), timeout=15) as sock:
            try:
                sock.sendall(raw)
                sock.shutdown(socket.SHUT_WR)
                sock.recv(4096)
            except OSError:
                pass
        check(f"garbage {raw[:20]!r}...: the server lives", proc.poll() is None, proc.poll())
    # A client that goes away mid-request.
    with socket.create_connection(("127.0.0.1", port), timeout=5) as sock:
        sock.sendall(b"POST /api/plots HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nContent-Length: 5000\r\n\r\n{\"design\":" % port)

    # --- attacks (issue 19), each reproduction as found; the page is asked throughout and must
    # answer each time within a second
    attack_checks(proc, port, design_path, baseline, targets)

    # --- started without a design: the seed baseline, Save refused
    proc2, _, port2 = start_server()
    s, h, b = request(port2, "GET", "/api/session")
    j = as_json(b)
    check("no design: the built-in baseline", s == 200 and j["file"] is None and j["can_save"] is False
          and j["design"]["hardpoints"] == load(os.path.join(EXAMPLES, "fsae_baseline.json"))["hardpoints"], b[:300])
    s, h, b = request(port2, "POST", "/api/save", baseline)
    check("no design: save refused", s == 409 and error_of(s, b) is not None, (s, b[:200]))
    stop(proc2)

    # --- it still answers, and stops cleanly
    s, h, b = request(port, "GET", "/api/session")
    check("the server still answers at the end", s == 200 and proc.poll() is None, s)
    code = stop(proc)
    check("SIGTERM stops it cleanly", code == 0, code)
    signal_checks()


def close_to(a, b, rel=1e-9):
    return isinstance(a, (int, float)) and isinstance(b, (int, float)) and abs(a - b) <= rel * max(1.0, abs(b))


def page_edit_checks(port):
    """The numbers the page edits besides hard points: the wheel's static camber and toe, the
    spring's rate and preload, the bar's rate. Each edit is a design sent whole; its analysis must
    move as the physics says, and a bad value is refused naming the field, as the reader does."""
    pushrod = load(os.path.join(EXAMPLES, "fsae_pushrod.json"))

    def analysed(design):
        s, h, b = request(port, "POST", "/api/analyze", design)
        j = as_json(b)
        check("an edited design analyses", s == 200 and j and "static" in j, (s, b[:300]))
        return j if s == 200 else {"static": {}, "summary": {}}

    def edited(base, mutate):
        d = json.loads(json.dumps(base))
        mutate(d)
        return d

    # Spring rate: with no preload the wheel rate at ride height is rate x MR^2, so doubling the
    # rate doubles it (and the springs' roll stiffness).
    no_preload = edited(pushrod, lambda d: d["actuation"]["spring"].pop("preload"))
    a200 = analysed(no_preload)
    a400 = analysed(edited(no_preload, lambda d: d["actuation"]["spring"].__setitem__("rate", 400.0)))
    w200, w400 = a200["static"].get("wheel_rate"), a400["static"].get("wheel_rate")
    mr = a200["static"].get("motion_ratio")
    check("spring rate: wheel rate = rate x MR^2 without preload", close_to(w200, 200.0 * mr * mr), (w200, mr))
    check("spring rate 200 -> 400 doubles the wheel rate at ride height", close_to(w400, 2.0 * w200) and w200 > 0, (w200, w400))
    check("spring rate 200 -> 400 doubles the springs' roll stiffness",
          close_to(a400["summary"].get("roll_stiffness_springs"), 2.0 * a200["summary"].get("roll_stiffness_springs")),
          (a200["summary"].get("roll_stiffness_springs"), a400["summary"].get("roll_stiffness_springs")))
    check("spring rate leaves the motion ratio", close_to(a400["static"].get("motion_ratio"), mr), a400["static"].get("motion_ratio"))
    # Preload: wheel rate = rate x MR^2 + preload x dMR/dtravel at ride height.
    a_pre = analysed(edited(pushrod, lambda d: d["actuation"]["spring"].__setitem__("preload", 120.0)))
    gain = a200["summary"].get("motion_ratio_gain")
    w_pre = a_pre["static"].get("wheel_rate")
    check("preload 120: wheel rate gains preload x motion_ratio_gain", close_to(w_pre, w200 + 120.0 * gain, 1e-7) and gain != 0,
          (w_pre, w200, gain))
    # Bar rate: the bar's roll stiffness is rate x (d twist / d roll)^2.
    b30 = analysed(pushrod)
    b45 = analysed(edited(pushrod, lambda d: d["actuation"]["anti_roll_bar"].__setitem__("rate", 45.0)))
    k30, k45 = b30["summary"].get("roll_stiffness_bar"), b45["summary"].get("roll_stiffness_bar")
    check("bar rate 30 -> 45: the bar's roll stiffness x 1.5", close_to(k45, 1.5 * k30) and k30 > 0, (k30, k45))
    check("bar rate leaves the springs' roll stiffness",
          close_to(b45["summary"].get("roll_stiffness_springs"), b30["summary"].get("roll_stiffness_springs")), "")
    # Static camber and toe: the wheel given by angles (the contact patch then derived).
    angles = edited(pushrod, lambda d: (d["hardpoints"].pop("contact_patch"),
                                        d.__setitem__("wheel", {"static_camber": -1.5, "static_toe": 0.0})))
    c15 = analysed(angles)
    check("static camber -1.5 is camber.static", close_to(c15["static"].get("camber"), -1.5), c15["static"].get("camber"))
    c25 = analysed(edited(angles, lambda d: d["wheel"].__setitem__("static_camber", -2.5)))
    check("static camber -2.5 is camber.static", close_to(c25["static"].get("camber"), -2.5), c25["static"].get("camber"))
    t = analysed(edited(angles, lambda d: d["wheel"].__setitem__("static_toe", 0.25)))
    check("static toe 0.25 is toe.static", close_to(t["static"].get("toe"), 0.25), t["static"].get("toe"))
    check("static toe leaves camber.static", close_to(t["static"].get("camber"), -1.5), t["static"].get("camber"))
    s, h, b = request(port, "POST", "/api/plots", {"design": edited(angles, lambda d: d["wheel"].__setitem__("static_camber", -2.5))})
    j = as_json(b)
    row = next((r for r in (j or {}).get("static", []) if r["name"] == "camber"), None)
    check("plots: the static camber row is the edited camber", s == 200 and row and close_to(row["value"], -2.5), (s, row))

    # Bad values: one line, naming the field, as the design reader names it in a file.
    bad_cases = [
        (edited(pushrod, lambda d: d["actuation"]["spring"].__setitem__("rate", 0)), "actuation.spring.rate", "positive"),
        (edited(pushrod, lambda d: d["actuation"]["spring"].__setitem__("rate", 1e9)), "actuation.spring.rate", "plausible"),
        (edited(pushrod, lambda d: d["actuation"]["spring"].__setitem__("preload", 1e6)), "actuation.spring.preload", "plausible"),
        (edited(no_preload, lambda d: (d["actuation"]["spring"].pop("rate"), d["actuation"]["spring"].__setitem__("preload", 10))),
         "actuation.spring.preload", "needs a rate"),
        (edited(pushrod, lambda d: d["actuation"]["anti_roll_bar"].__setitem__("rate", -3)), "actuation.anti_roll_bar.rate", "positive"),
        (edited(pushrod, lambda d: d["actuation"]["spring"].__setitem__("rate", "200")), "actuation.spring.rate", "number"),
        (edited(angles, lambda d: d["wheel"].__setitem__("static_camber", 50)), "wheel.static_camber", "45"),
        (edited(angles, lambda d: d["wheel"].__setitem__("static_toe", -46)), "wheel.static_toe", "45"),
        (edited(angles, lambda d: d["wheel"].__setitem__("camber", -1)), "wheel.camber", ""),
    ]
    for design, field, words in bad_cases:
        for path, body, prefix in [("/api/analyze", design, ""), ("/api/plots", {"design": design}, "design.")]:
            s, h, b = request(port, "POST", path, body)
            e = error_of(s, b)
            check(f"{path}: a bad {field} is refused naming it", s == 400 and e and e["field"] == prefix + field
                  and words in e["error"] and "\n" not in e["error"], (s, b[:300]))


def drawing_checks(port, baseline):
    """The corner's drawing comes from the server: which named points each segment joins, and as
    what; the double wishbone's eleven, then the spring linkage's."""
    s, h, b = request(port, "GET", "/api/session")
    drawing = (as_json(b) or {}).get("drawing")
    dw = [("hardpoints.upper_front_inner", "hardpoints.upper_outer", "arm"), ("hardpoints.upper_rear_inner", "hardpoints.upper_outer", "arm"),
          ("hardpoints.upper_front_inner", "hardpoints.upper_rear_inner", "pivot_axis"),
          ("hardpoints.lower_front_inner", "hardpoints.lower_outer", "arm"), ("hardpoints.lower_rear_inner", "hardpoints.lower_outer", "arm"),
          ("hardpoints.lower_front_inner", "hardpoints.lower_rear_inner", "pivot_axis"),
          ("hardpoints.lower_outer", "hardpoints.upper_outer", "steering_axis"), ("hardpoints.upper_outer", "hardpoints.tie_rod_outer", "upright"),
          ("hardpoints.lower_outer", "hardpoints.tie_rod_outer", "steering_arm"), ("hardpoints.tie_rod_inner", "hardpoints.tie_rod_outer", "tie_rod"),
          ("hardpoints.wheel_center", "hardpoints.contact_patch", "wheel")]
    as_tuples = lambda d: [(x["a"], x["b"], x["kind"]) for x in d or []]
    check("session: the double wishbone's eleven segments", as_tuples(drawing) == dw, drawing)
    s, h, b = request(port, "POST", "/api/plots", {"design": baseline})
    check("plots: the same drawing", as_tuples((as_json(b) or {}).get("drawing")) == dw, b[:200])
    pushrod = load(os.path.join(EXAMPLES, "fsae_pushrod.json"))
    s, h, b = request(port, "POST", "/api/plots", {"design": pushrod})
    spring = as_tuples((as_json(b) or {}).get("drawing"))[11:]
    check("plots: a pushrod's rod, rocker, spring and bar", spring == [
        ("actuation.rod.outer", "actuation.rod.inner", "rod"), ("actuation.rocker.axis[0]", "actuation.rocker.axis[1]", "axis"),
        ("actuation.rod.inner", "actuation.spring.rocker", "rocker"), ("actuation.rod.inner", "actuation.anti_roll_bar.rocker", "rocker"),
        ("actuation.spring.rocker", "actuation.spring.chassis", "spring"), ("actuation.anti_roll_bar.rocker", "actuation.anti_roll_bar.arm_end", "rod"),
        ("actuation.anti_roll_bar.axis[0]", "actuation.anti_roll_bar.axis[1]", "axis")], spring)
    spindle = json.loads(json.dumps(baseline))
    spindle["hardpoints"].pop("contact_patch")
    spindle["hardpoints"]["spindle"] = [23.0, 9.75, 0.0]
    s, h, b = request(port, "POST", "/api/plots", {"design": spindle})
    segs = as_tuples((as_json(b) or {}).get("drawing"))
    check("plots: a spindle's line", s == 200 and segs[11:] == [("hardpoints.wheel_center", "hardpoints.spindle", "wheel")], (s, segs[11:]))


def raw_exchange(port, data, wait=5.0):
    """Sends raw bytes on a fresh connection (a list: each part on its own, 0.2 s apart, as a
    browser sends a head and then its body) and reads until the server closes it (or `wait` s
    pass): (bytes received, whether the server closed the connection)."""
    with socket.create_connection(("127.0.0.1", port), timeout=wait) as sock:
        for k, part in enumerate(data if isinstance(data, list) else [data]):
            if k:
                time.sleep(0.2)
            sock.sendall(part)
        got, closed, deadline = b"", False, time.time() + wait
        while time.time() < deadline:
            sock.settimeout(max(0.01, deadline - time.time()))
            try:
                chunk = sock.recv(65536)
            except socket.timeout:
                break
            except ConnectionResetError:
                closed = True
                break
            if not chunk:
                closed = True
                break
            got += chunk
        return got, closed


def replies_in(data):
    """The status codes of the HTTP replies in `data`, in order (each head, then its
    Content-Length of body)."""
    statuses = []
    while data.startswith(b"HTTP/1.1 ") and b"\r\n\r\n" in data:
        head, data = data.split(b"\r\n\r\n", 1)
        statuses.append(int(head.split(b" ")[1]))
        length = [int(line.split(b":")[1]) for line in head.split(b"\r\n") if line.lower().startswith(b"content-length:")]
        data = data[length[0] if length else 0:]
    return statuses if not data else statuses + ["trailing bytes"]


def peak_rss_mb(proc):
    with open(f"/proc/{proc.pid}/status") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def page_latency(port, baseline):
    """How long the page's two requests take now: (seconds, both answered 200)."""
    t0 = time.time()
    s1, _, _ = request(port, "GET", "/api/session")
    s2, _, _ = request(port, "POST", "/api/plots", {"design": baseline})
    return time.time() - t0, s1 == 200 and s2 == 200


def slowloris(port, seconds, interval, out):
    """A connection that sends a header line every `interval` s and never ends its head: records
    (seconds until the server closed it, what the server sent)."""
    t0 = time.time()
    got = b""
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=seconds) as sock:
            sock.sendall(b"GET /api/session HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n" % port)
            sock.settimeout(interval)
            while time.time() - t0 < seconds:
                try:
                    chunk = sock.recv(4096)
                    if not chunk:
                        break
                    got += chunk
                except socket.timeout:
                    sock.sendall(b"X-Slow: 1\r\n")
    except OSError:
        pass
    out.append((time.time() - t0, got))


def attack_checks(proc, port, design_path, baseline, targets):
    import threading
    import zlib
    latencies = []

    def page_answers(after):
        dt, ok = page_latency(port, baseline)
        latencies.append((dt, after))
        check(f"the page is answered after {after}", ok and proc.poll() is None, (ok, proc.poll()))

    # Slowloris (4): eight connections each sending a header line every 3 s, all through the
    # other attacks; each is cut at the request deadline (10 s) with a 408.
    slow = []
    slow_threads = [threading.Thread(target=slowloris, args=(port, 20, 3.0, slow)) for _ in range(8)]
    # ... and one that sends only line ends (blank lines may precede a request): cut at the same deadline.
    blank = []
    def blank_lines():
        t0 = time.time()
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=20) as sock:
                sock.settimeout(1.0)
                while time.time() - t0 < 20:
                    try:
                        if not sock.recv(4096):
                            break
                    except socket.timeout:
                        sock.sendall(b"\r\n")
        except OSError:
            pass
        blank.append(time.time() - t0)
    slow_threads.append(threading.Thread(target=blank_lines))
    for t in slow_threads:
        t.start()
    time.sleep(0.3)
    page_answers("eight slowloris connections opened")

    # 1. A refused request's body is never run as a request: a POST from another origin whose
    # body is a POST /api/save gets one 403, and the connection is closed after it.
    with open(design_path, "rb") as f:
        before = f.read()
    evil = json.loads(json.dumps(baseline))
    evil["hardpoints"]["upper_outer"][1] = 99.0
    inner = json.dumps(evil).encode()
    smuggled = (b"POST /api/save HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nContent-Type: application/json\r\n"
                b"Content-Length: %d\r\n\r\n" % (port, len(inner))) + inner
    for header in [b"Origin: http://attacker.example", b"Host: attacker.example:%d" % port]:
        host = b"" if header.startswith(b"Host") else b"Host: 127.0.0.1:%d\r\n" % port
        outer = (b"POST /api/analyze HTTP/1.1\r\n" + host + header + b"\r\nContent-Type: text/plain\r\n"
                 b"Content-Length: %d\r\n\r\n" % len(smuggled))
        got, closed = raw_exchange(port, [outer, smuggled])
        head = got.split(b"\r\n\r\n")[0]
        check(f"smuggling behind {header.decode()}: one 403, then closed", replies_in(got) == [403] and closed, (replies_in(got), closed))
        check(f"smuggling behind {header.decode()}: Connection: close and no Keep-Alive",
              b"\r\nConnection: close" in head and b"keep-alive" not in head.lower(), head)
        with open(design_path, "rb") as f:
            check(f"smuggling behind {header.decode()}: the design file is untouched", f.read() == before, "overwritten")
        # The same smuggled request without a Content-Length on the outer one: refused before its body.
        got, closed = raw_exchange(port, [b"POST /api/analyze HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n" % port + header + b"\r\n\r\n", smuggled])
        check(f"no length behind {header.decode()}: one refusal, then closed", len(replies_in(got)) == 1 and closed, (replies_in(got), closed))
        with open(design_path, "rb") as f:
            check(f"no length behind {header.decode()}: the design file is untouched", f.read() == before, "overwritten")
    # Three pipelined requests get three answers, at once.
    get = b"GET /api/session HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n" % port
    t0 = time.time()
    with socket.create_connection(("127.0.0.1", port), timeout=5) as sock:
        sock.sendall(get * 2 + get.replace(b"\r\n\r\n", b"\r\nConnection: close\r\n\r\n"))
        got = b""
        while True:
            chunk = sock.recv(65536)
            if not chunk:
                break
            got += chunk
    check("three pipelined requests: three answers", replies_in(got) == [200, 200, 200], replies_in(got))
    check("three pipelined requests: within a second", time.time() - t0 < 1.0, time.time() - t0)
    page_answers("smuggling and pipelining")

    # 2. Nesting: 100,000 levels in a member that a handler used to re-serialise, on every
    # endpoint and inside reference and targets: a 400 naming the depth, the server alive.
    deep = "[" * 100000 + "]" * 100000
    design_text = json.dumps(baseline)
    targets_text = json.dumps(targets)
    bodies = [("/api/plots", '{"design": {"name": %s}}' % deep), ("/api/sensitivity", '{"design": {"name": %s}}' % deep),
              ("/api/scan", '{"design": {"name": %s}}' % deep), ("/api/optimize", '{"design": {"name": %s}}' % deep),
              ("/api/plots", '{"design": %s, "reference": {"name": %s}}' % (design_text, deep)),
              ("/api/plots", '{"design": %s, "targets": {"targets": %s}}' % (design_text, deep)),
              ("/api/optimize", '{"design": %s, "targets": {"targets": %s}}' % (design_text, deep)),
              ("/api/analyze", '{"name": %s}' % deep)]
    for path, body in bodies:
        s, h, b = request(port, "POST", path, body.encode())
        e = error_of(s, b)
        check(f"100,000 levels on {path}: 400 naming the depth", s == 400 and e and "nested deeper than 64" in e["error"], (s, b[:200]))
    s, h, b = request(port, "POST", "/api/plots", ('{"design": %s, "targets": %s}' % (design_text, targets_text)).encode())
    check("a real envelope still passes", s == 200, (s, b[:200]))
    page_answers("deep nesting")

    # 3. Bodies are capped while read: chunked (300 MB offered), no length (50 MB offered) and a
    # compressed one (917 kB inflating to 900 MB) are refused from their head, and the server
    # never grows by what it is sent.
    rss_before = peak_rss_mb(proc)
    def stream(head, total, chunked=False):
        sent = 0
        got = b""
        with socket.create_connection(("127.0.0.1", port), timeout=10) as sock:
            try:
                sock.sendall(head)
                block = b"x" * (1 << 20)
                piece = b"%x\r\n" % len(block) + block + b"\r\n" if chunked else block
                while sent < total:
                    sock.sendall(piece)
                    sent += len(block)
            except OSError:
                pass
            try:
                sock.settimeout(5)
                while True:
                    chunk = sock.recv(65536)
                    if not chunk:
                        break
                    got += chunk
            except OSError:
                pass
        return got, sent
    got, sent = stream(b"POST /api/plots HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nTransfer-Encoding: chunked\r\n\r\n" % port, 300 << 20, True)
    check("a chunked body: 411", replies_in(got) == [411], (replies_in(got), sent >> 20))
    got, sent = stream(b"POST /api/plots HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n" % port, 50 << 20)
    check("a body without a length: 411", replies_in(got) == [411], (replies_in(got), sent >> 20))
    z = zlib.compressobj(9, zlib.DEFLATED, 31)  # gzip
    zeros = b"\0" * (1 << 20)
    bomb = b"".join(z.compress(zeros) for _ in range(900)) + z.flush()
    got, _ = raw_exchange(port, b"POST /api/plots HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nContent-Encoding: gzip\r\n"
                                b"Content-Type: application/json\r\nContent-Length: %d\r\n\r\n" % (port, len(bomb)) + bomb)
    check(f"a gzip body ({len(bomb) >> 10} kB, 900 MB inflated): 415", replies_in(got) == [415], replies_in(got))
    rss_after = peak_rss_mb(proc)
    print(f"peak resident memory of the server: {rss_before:.0f} MB before the bodies, {rss_after:.0f} MB after")
    check("the server did not grow by what it was sent", rss_after - rss_before < 64, (rss_before, rss_after))
    page_answers("the oversized bodies")

    # 6. Jobs: a cancelled job's merits are numbers (never null, never a made-up 0).
    s, h, b = request(port, "POST", "/api/optimize", {"design": baseline, "targets": targets, "options": {"max_evaluations": 5000000}})
    job = (as_json(b) or {}).get("job")
    st = as_json(request(port, "GET", f"/api/optimize/{job}")[2]) or {}
    early = st.get("progress", {}).get("best_merit")
    check("a job's best merit before its first report is null or the start's, never 0", early is None or early > 0, early)
    st = as_json(request(port, "DELETE", f"/api/optimize/{job}")[2]) or {}
    merit = st.get("progress", {}).get("best_merit")
    check("a job cancelled at once: best_merit is a number", isinstance(merit, (int, float)) and merit > 0, st.get("progress"))
    stages = (st.get("result") or {}).get("stages", [])
    check("a job cancelled at once: every stage's merits are numbers", stages and all(
        isinstance(x.get("merit_start"), (int, float)) and isinstance(x.get("merit_end"), (int, float)) for x in stages), stages)
    s, h, b = request(port, "POST", "/api/optimize", {"design": baseline, "targets": targets, "options": {"max_evaluations": 5000000}})
    job = (as_json(b) or {}).get("job")
    time.sleep(0.3)
    st = as_json(request(port, "DELETE", f"/api/optimize/{job}")[2]) or {}
    stages = (st.get("result") or {}).get("stages", [])
    check("a job cancelled mid-stage: its stage's merit_end is a number", stages and stages[-1]["evaluations"] > 0
          and isinstance(stages[-1].get("merit_end"), (int, float)), stages[-1:] if stages else st)
    page_answers("the cancelled jobs")

    # 4, continued: the page was answered while the slow connections were open; each of them
    # is cut at the request deadline with a 408.
    for t in slow_threads:
        t.join(timeout=20)
    check("eight slowloris connections: each cut with a 408", len(slow) == 8 and all(replies_in(g) == [408] for _, g in slow),
          [(round(d, 1), replies_in(g)) for d, g in slow])
    check("... at the request deadline (10 s)", all(9 <= d <= 19 for d, _ in slow), [round(d, 1) for d, _ in slow])
    check("a connection sending only line ends is cut at the request deadline too", blank and 9 <= blank[0] <= 19, blank)
    page_answers("the slowloris connections were cut")

    # Slow readers (after the slowloris ones: these would take their place): more connections than the server keeps (64), each with 300 pipelined
    # requests for the page's script and never reading a reply. The page still gets in: a
    # connection that reads nothing is the one to go.
    floods = []
    for _ in range(80):
        try:
            sock = socket.create_connection(("127.0.0.1", port), timeout=5)
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
            sock.setblocking(False)
            try:
                sock.send(b"GET /app.js HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n" % port * 300)
            except BlockingIOError:
                pass
            floods.append(sock)
        except OSError:
            pass
    time.sleep(0.5)
    page_answers("80 connections that never read their replies")
    for sock in floods:
        sock.close()
    # HEAD is GET without the body, and the connection goes on after it.
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    conn.request("HEAD", "/")
    r = conn.getresponse()
    head_body = r.read()
    conn.request("GET", "/api/session")
    r2 = conn.getresponse()
    session = as_json(r2.read())
    conn.close()
    check("HEAD / has the page's length and no body", r.status == 200 and int(r.getheader("Content-Length")) > 1000 and head_body == b"",
          (r.status, r.getheader("Content-Length"), len(head_body)))
    check("... and the connection serves the next request", r2.status == 200 and session and "design" in session, r2.status)

    worst = max(latencies)
    print(f"the page's requests during the attacks: {len(latencies)}, slowest {worst[0] * 1000:.0f} ms (after {worst[1]})")
    check("the page was answered within a second throughout", worst[0] < 1.0, worst)


def signal_checks():
    """5. SIGINT and SIGTERM stop the server with exit 0, with OpenBLAS's threads running
    (where it is installed, Ceres' solver loads it, and it starts them as it loads: the optimizer's
    refine stage loads that module on first use, so an optimize job runs first)."""
    import glob
    baseline = load(os.path.join(EXAMPLES, "fsae_baseline.json"))
    targets = load(TARGETS)
    for sig in [signal.SIGTERM, signal.SIGINT]:
        proc, _, port = start_server()
        s, _, _ = request(port, "GET", "/api/session")
        _, _, b = request(port, "POST", "/api/optimize", {"design": baseline, "targets": targets, "options": {"max_evaluations": 100}})
        job = as_json(b)["job"]
        deadline = time.time() + 30
        while time.time() < deadline:
            st = as_json(request(port, "GET", f"/api/optimize/{job}")[2])
            if st["state"] != "running":
                break
            time.sleep(0.02)
        stages = [x["stage"] for x in ((st.get("result") or {}).get("stages") or [])]
        check("the optimize job before the signal ran its refine stage", st["state"] == "done" and any(x.startswith("refine") for x in stages),
              (st["state"], stages))
        with open(f"/proc/{proc.pid}/maps") as f:
            blas = "openblas" in f.read()
        threads = len(os.listdir(f"/proc/{proc.pid}/task"))
        if glob.glob("/usr/lib/*/libopenblas*.so*") or glob.glob("/usr/lib/*/openblas*/*.so*"):
            check("OpenBLAS is installed, so the server has it loaded", blas, "not in /proc/PID/maps")
        # Sent to a thread other than the main one (the kernel prefers the thread named), as a
        # process-directed signal lands where the main thread cannot take it: an OpenBLAS thread
        # when it is loaded, else a worker.
        tids = sorted(int(t) for t in os.listdir(f"/proc/{proc.pid}/task") if int(t) != proc.pid)
        target = tids[0] if tids else proc.pid
        t0 = time.time()
        os.kill(target, sig)
        try:
            code = proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            code = "still running after 10 s"
        dt = time.time() - t0
        print(f"{signal.Signals(sig).name} to thread {target} of {proc.pid}: exit {code} after {dt * 1000:.0f} ms "
              f"({threads} threads, OpenBLAS loaded: {blas})")
        check(f"{signal.Signals(sig).name} stops the server with exit 0", s == 200 and code == 0, code)
        check(f"{signal.Signals(sig).name} stops it within a second", dt < 1.0, dt)
    # --host '' would listen on whatever the resolver picks and print http://:PORT/.
    r = cli("serve", "--host", "", "--port", "0")
    check("--host '' is refused", r.returncode == 2 and b"--host" in r.stderr and b"\n" not in r.stderr.strip(), (r.returncode, r.stderr))


def stop(proc):
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            return "killed after 10 s"
    return proc.returncode


if __name__ == "__main__":
    try:
        run()
    except Exception as e:  # a failed step is a failed test, never a server left running
        failed += 1
        import traceback
        traceback.print_exc()
    finally:
        for p in servers:
            if p.poll() is None:
                p.kill()
                p.wait()
    print(f"{passed} passed, {failed} failed")
    sys.exit(1 if failed else 0)
