#!/usr/bin/env bash
# Installs slasim's build and test dependencies from Debian packages (run as root).
# clang and libclang-rt-14-dev (libFuzzer, the sanitizers' runtimes) are for scripts/fuzz.sh only.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends \
  build-essential cmake \
  libeigen3-dev libceres-dev libnlopt-cxx-dev nlohmann-json3-dev \
  libcli11-dev libfmt-dev libgtest-dev libbenchmark-dev libpugixml-dev \
  clang libclang-rt-14-dev >/dev/null
# The tests of slasim serve: python3 (the API test), Chromium and Node.js with npm (the browser
# test). OpenBLAS, because users have it: where it is installed Ceres loads it, and its threads,
# started before main, are where a process-directed SIGTERM lands (the API test stops the server
# so). A Node.js from NodeSource brings its own npm and conflicts with Debian's, so Debian's pair
# is installed only where no npm is found.
apt-get install -y -qq --no-install-recommends python3 chromium libopenblas0 >/dev/null
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi
