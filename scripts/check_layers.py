#!/usr/bin/env python3
"""Fails on an #include that runs up a layer (docs/architecture.md has the picture).

Usage: check_layers.py [SOURCE_DIR]
       check_layers.py --self-test   (runs the check on a small tree with bad includes in it)

The layers, each allowed to include itself and those it names in ALLOWED, and where their
public headers are included from (each layer's include root, which only a target linking the
layer has on its include path):
  core      include/slasim/*.hpp (but the three below), src/core: the kinematics, no I/O
  studies   include/slasim/studies.hpp, vehicle_sensitivity.hpp, src/studies: sensitivities, tolerances, scans
  optimize  include/slasim/optimize.hpp, vehicle_optimize.hpp, src/optimize (uses studies for robust targets)
  io        src/io; public headers src/io/include/slasim/io/*.hpp ("slasim/io/X.hpp")
  api       src/api: the facade; its header src/api/include/slasim/api.hpp ("slasim/api.hpp")
  report    src/report; public headers src/report/include/slasim/report/*.hpp
  serve     src/serve; public headers src/serve/include/slasim/serve/*.hpp
  cli       src/cli: the command line, no public headers
  python    python/src: the Python module, no public headers (beside serve and cli, without report)
A private header sits beside the sources of its layer and is included by its bare name
("api_error.hpp"). Any other quoted include, or <slasim/...>, must name a public header that
exists under a layer's include root. Prints each offending include as FILE:LINE, then
"N passed, N failed".
"""
import os
import re
import sys
import tempfile

ALLOWED = {
    "core": {"core"},
    "studies": {"core", "studies"},
    "optimize": {"core", "studies", "optimize"},  # robust targets are checked by Monte Carlo
    "io": {"core", "studies", "optimize", "io"},
    "api": {"core", "studies", "optimize", "io", "api"},  # the facade: io and the core
    "report": {"core", "studies", "optimize", "io", "report"},
    "serve": {"core", "studies", "optimize", "io", "api", "report", "serve"},
    "cli": {"core", "studies", "optimize", "io", "api", "report", "serve", "cli"},
    "python": {"core", "studies", "optimize", "io", "api", "python"},
}
# Where a layer's sources are, when not in src/LAYER.
SOURCES = {"python": "python/src"}
# Public headers directly in slasim/ that are not the core's, and where each lives.
PUBLIC_NOT_CORE = {
    "slasim/optimize.hpp": ("optimize", "include"),
    "slasim/studies.hpp": ("studies", "include"),
    "slasim/vehicle_sensitivity.hpp": ("studies", "include"),
    "slasim/vehicle_optimize.hpp": ("optimize", "include"),
    "slasim/api.hpp": ("api", "src/api/include"),
}
# Layers whose public headers are slasim/LAYER/*.hpp under src/LAYER/include.
OWN_ROOT = {"io", "report", "serve"}
INCLUDE = re.compile(r'^\s*#\s*include\s*(?:"([^"]+)"|<(slasim/[^>]+)>)')


def public_header(root, target):
    """(layer, path) of a public header named as included ("slasim/io/x.hpp"), or None."""
    parts = target.split("/")
    if parts[0] != "slasim" or len(parts) < 2:
        return None
    if target in PUBLIC_NOT_CORE:
        layer, where = PUBLIC_NOT_CORE[target]
        return layer, os.path.join(root, where, target)
    if len(parts) > 2 and parts[1] in OWN_ROOT:
        return parts[1], os.path.join(root, "src", parts[1], "include", target)
    return "core", os.path.join(root, "include", target)


def files_of(root):
    """(path, layer) for every source and header whose layer is known."""
    for dirpath, _, names in os.walk(os.path.join(root, "include", "slasim")):
        for n in names:
            rel = os.path.relpath(os.path.join(dirpath, n), os.path.join(root, "include")).replace(os.sep, "/")
            yield os.path.join(dirpath, n), PUBLIC_NOT_CORE.get(rel, ("core",))[0]
    for layer in ALLOWED:
        for dirpath, _, names in os.walk(os.path.join(root, SOURCES.get(layer, os.path.join("src", layer)))):
            for n in names:
                if n.endswith((".hpp", ".cpp", ".h")):
                    yield os.path.join(dirpath, n), layer


def problem(root, path, layer, target):
    """Why including `target` from `path` (of `layer`) is wrong, or None when it is fine."""
    header = public_header(root, target)
    if header is None:  # a private header: by its bare name, beside the file
        if "/" in target or "\\" in target:
            return f"includes {target}: neither a file beside it nor a public header (slasim/...)"
        if not os.path.isfile(os.path.join(os.path.dirname(path), target)):
            return f"includes {target}, which is not beside it"
        return None
    of, where = header
    if not os.path.isfile(where):
        return f"includes {target}, which no layer's include root holds"
    if of not in ALLOWED[layer]:
        return f"{layer} includes {target} ({of} is not a layer below {layer})"
    return None


def check(root, out=sys.stdout):
    passed, failed = 0, 0
    for path, layer in sorted(files_of(root)):
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                why = problem(root, path, layer, m.group(1) or m.group(2))
                if why is None:
                    passed += 1
                    continue
                failed += 1
                print(f"{os.path.relpath(path, root)}:{number}: {why}", file=out)
    print(f"{passed} passed, {failed} failed", file=out)
    return failed


def self_test():
    """The check on a small tree: every bad include in it is found, and no good one."""
    tree = {
        "include/slasim/design.hpp": "",
        "include/slasim/analysis.hpp": '#include "slasim/design.hpp"\n',
        "include/slasim/bad_core.hpp": '#include "slasim/io/reader.hpp"\n',  # up: core -> io
        "include/slasim/studies.hpp": '#include "slasim/analysis.hpp"\n',
        "src/io/include/slasim/io/reader.hpp": '#include "slasim/studies.hpp"\n',
        "src/io/reader.cpp": '#include "slasim/io/reader.hpp"\n#include "private.hpp"\n'
                             '#include "slasim/serve/server.hpp"\n'  # up: io -> serve
                             '#include "../serve/private.hpp"\n',  # a private header of another layer
        "src/io/private.hpp": "",
        "src/api/include/slasim/api.hpp": '#include "slasim/io/reader.hpp"\n',
        "src/api/api.cpp": '#include "slasim/api.hpp"\n#include "slasim/report/plot.hpp"\n',  # up: api -> report
        "src/report/include/slasim/report/plot.hpp": "#include <slasim/api.hpp>\n",  # sideways: report -> api
        "src/serve/include/slasim/serve/server.hpp": '#include "slasim/api.hpp"\n#include "slasim/report/plot.hpp"\n',
        "src/serve/private.hpp": "",
        "src/serve/server.cpp": '#include "slasim/serve/server.hpp"\n#include "private.hpp"\n#include "reader.hpp"\n',  # not beside
        "src/cli/main.cpp": '#include "slasim/serve/server.hpp"\n#include "io/reader.hpp"\n'  # the old spelling
                            '#include "slasim/io/missing.hpp"\n',  # no such public header
        "python/src/module.cpp": '#include "slasim/api.hpp"\n#include "slasim/report/plot.hpp"\n',  # up: python -> report
    }
    expected = {
        "include/slasim/bad_core.hpp:1", "src/io/reader.cpp:3", "src/io/reader.cpp:4", "src/api/api.cpp:2",
        "src/report/include/slasim/report/plot.hpp:1", "src/serve/server.cpp:3", "src/cli/main.cpp:2", "src/cli/main.cpp:3",
        "python/src/module.cpp:2",
    }
    with tempfile.TemporaryDirectory() as root:
        for rel, text in tree.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w", encoding="utf-8") as f:
                f.write(text)

        class Lines:
            def __init__(self):
                self.text = ""

            def write(self, s):
                self.text += s

        out = Lines()
        failed = check(root, out)
    found = {":".join(line.split(":")[:2]) for line in out.text.splitlines() if not line.endswith("failed")}
    print(out.text, end="")
    if found != expected or failed != len(expected):
        print(f"self-test FAILED: missed {sorted(expected - found)}, wrongly flagged {sorted(found - expected)}")
        return 1
    print(f"self-test: all {len(expected)} bad includes found, no good one flagged")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    return 1 if check(root) else 0


if __name__ == "__main__":
    sys.exit(main())
