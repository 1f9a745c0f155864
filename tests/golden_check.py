#!/usr/bin/env python3
"""The analysis of a shipped example, against its golden copy (tests/golden/NAME.analysis.json).

Usage: golden_check.py SLASIM EXAMPLE.json GOLDEN.json [--update]

Runs `slasim analyze EXAMPLE --json` and compares every value of the golden copy with the new
output: the same keys, strings, nulls and array lengths, and every number within 1e-10 of the
golden one relative to its size (absolute below 1). Keys the new output has beyond the golden
copy's are allowed (a metric added later), none may go missing. The golden copies were written
by this script with --update before the assembly redesign; what a user sees must not change.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

TOLERANCE = 1e-10


def compare(golden, new, path, problems, stats):
    if isinstance(golden, bool) or golden is None or isinstance(golden, str):
        if golden != new:
            problems.append(f"{path}: {new!r}, golden {golden!r}")
    elif isinstance(golden, (int, float)):
        if isinstance(new, bool) or not isinstance(new, (int, float)):
            problems.append(f"{path}: {new!r}, golden the number {golden!r}")
            return
        scale = max(1.0, abs(golden))
        diff = abs(new - golden) / scale
        stats["numbers"] += 1
        stats["worst"] = max(stats["worst"], diff)
        if not math.isfinite(new) or diff > TOLERANCE:
            problems.append(f"{path}: {new!r}, golden {golden!r} (relative difference {diff:.2e})")
    elif isinstance(golden, list):
        if not isinstance(new, list) or len(new) != len(golden):
            problems.append(f"{path}: {len(new) if isinstance(new, list) else type(new).__name__} entries, golden {len(golden)}")
            return
        for i, (g, n) in enumerate(zip(golden, new)):
            compare(g, n, f"{path}[{i}]", problems, stats)
    elif isinstance(golden, dict):
        if not isinstance(new, dict):
            problems.append(f"{path}: {type(new).__name__}, golden an object")
            return
        for k, g in golden.items():
            if k not in new:
                problems.append(f"{path}.{k}: missing")
            else:
                compare(g, new[k], f"{path}.{k}" if path else k, problems, stats)


def main():
    slasim, example, golden_path = sys.argv[1:4]
    update = "--update" in sys.argv[4:]
    with tempfile.TemporaryDirectory() as work:
        out = os.path.join(work, "analysis.json")
        r = subprocess.run([slasim, "analyze", example, "--json", out], capture_output=True, timeout=60)
        if r.returncode != 0:
            print(f"FAIL analyze {example}: exit {r.returncode}: {r.stderr.decode().strip()}")
            return 1
        with open(out) as f:
            new = json.load(f)
    if update:
        with open(golden_path, "w") as f:
            json.dump(new, f, indent=1)
            f.write("\n")
        print(f"wrote {golden_path}")
        return 0
    with open(golden_path) as f:
        golden = json.load(f)
    problems, stats = [], {"numbers": 0, "worst": 0.0}
    compare(golden, new, "", problems, stats)
    print(f"{os.path.basename(example)}: {stats['numbers']} numbers compared, largest relative difference {stats['worst']:.1e}")
    for p in problems[:20]:
        print(f"FAIL {p}")
    if len(problems) > 20:
        print(f"... and {len(problems) - 20} more")
    print(f"{stats['numbers'] - len(problems)} passed, {len(problems)} failed")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
