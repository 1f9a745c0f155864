#!/usr/bin/env bash
# Installs slasim's build and test dependencies from Debian packages (run as root).
#
#   bash scripts/install-deps.sh          everything the tests need too (the README's test command, CI)
#   bash scripts/install-deps.sh build    only what configuring and building needs (the README's first
#                                         command): no browser, Node.js, clang or OpenBLAS
set -euo pipefail
case "${1:-all}" in
  all | build) ;;
  *) echo "install-deps.sh: unknown set '$1' (expected 'build', or nothing for everything)" >&2; exit 2 ;;
esac
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# The build: the libraries, and what configuring the tests' targets finds (GoogleTest, Google
# Benchmark, pugixml, python3), so that one build folder serves both commands; and the Python
# module's (pybind11, numpy, the headers of python3) with pytest, which runs its tests.
apt-get install -y -qq --no-install-recommends \
  build-essential cmake \
  libeigen3-dev libceres-dev libnlopt-cxx-dev nlohmann-json3-dev \
  libcli11-dev libfmt-dev libgtest-dev libbenchmark-dev libpugixml-dev python3 \
  python3-dev python3-pybind11 python3-numpy python3-pytest >/dev/null
[ "${1:-all}" = build ] && exit 0
# clang and libclang-rt-14-dev (libFuzzer, the sanitizers' runtimes) are for scripts/fuzz.sh.
# The tests of slasim serve: Chromium and Node.js with npm (the browser test). OpenBLAS, because
# users have it: where it is installed Ceres loads it, and its threads, started before main, are
# where a process-directed SIGTERM lands (the API test stops the server so). A Node.js from
# NodeSource brings its own npm and conflicts with Debian's, so Debian's pair is installed only
# where no npm is found.
apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev chromium libopenblas0 >/dev/null
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi
