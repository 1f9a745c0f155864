#!/usr/bin/env python3
"""Fails on an #include that runs up a layer (docs/architecture.md has the picture).

Usage: check_layers.py [SOURCE_DIR]

The layers, each allowed to include itself and those it names:
  core      include/slasim (but optimize.hpp, studies.hpp), src/core: the kinematics, no I/O
  studies   include/slasim/studies.hpp, src/studies: sensitivities, tolerances, scans
  optimize  include/slasim/optimize.hpp, src/optimize (uses studies for robust targets)
  io        src/io: files in and out (JSON, CSV)
  report    src/report: SVG and HTML
  serve     src/serve: the web page's server
  cli       src/cli: the command line
A header of include/slasim belongs to core unless it is named above. Prints each offending
include as FILE:LINE, then "N passed, N failed".
"""
import os
import re
import sys

ALLOWED = {
    "core": {"core"},
    "studies": {"core", "studies"},
    "optimize": {"core", "studies", "optimize"},  # robust targets are checked by Monte Carlo
    "io": {"core", "optimize", "studies", "io"},
    "api": {"core", "optimize", "studies", "io", "api"},  # the facade
    "report": {"core", "optimize", "studies", "io", "report"},
    "serve": {"core", "optimize", "studies", "io", "api", "report", "serve"},
    "cli": {"core", "optimize", "studies", "io", "api", "report", "serve", "cli"},
}
PUBLIC_NOT_CORE = {"slasim/optimize.hpp": "optimize", "slasim/studies.hpp": "studies", "slasim/api.hpp": "api"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def layer_of_include(target):
    """The layer an include names ("io/design_reader.hpp" -> io), or None for a file beside it."""
    if target in PUBLIC_NOT_CORE:
        return PUBLIC_NOT_CORE[target]
    parts = target.split("/")
    top = parts[0]
    if top == "slasim":
        return parts[1] if len(parts) > 2 and parts[1] in ALLOWED else "core"  # slasim/io/X.hpp -> io
    return top if top in ALLOWED else None


def files_of(root):
    """(path, layer) for every source and header whose layer is known."""
    for dirpath, _, names in os.walk(os.path.join(root, "include", "slasim")):
        for n in names:
            rel = os.path.relpath(os.path.join(dirpath, n), os.path.join(root, "include"))
            yield os.path.join(dirpath, n), PUBLIC_NOT_CORE.get(rel, "core")
    for layer in ALLOWED:
        for dirpath, _, names in os.walk(os.path.join(root, "src", layer)):
            for n in names:
                if n.endswith((".hpp", ".cpp", ".h")):
                    yield os.path.join(dirpath, n), layer


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    passed, failed = 0, 0
    for path, layer in sorted(files_of(root)):
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = layer_of_include(m.group(1))
                if target is None or target in ALLOWED[layer]:
                    passed += 1
                    continue
                failed += 1
                print(f"{os.path.relpath(path, root)}:{number}: {layer} includes {m.group(1)} ({target} is a layer above it)")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
