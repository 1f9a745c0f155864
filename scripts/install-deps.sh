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
# slasim serve and its tests: cpp-httplib (found through pkg-config), python3 (the API test),
# Chromium and Node.js with npm (the browser test). A Node.js from NodeSource brings its own npm
# and conflicts with Debian's, so Debian's pair is installed only where no npm is found.
apt-get install -y -qq --no-install-recommends libcpp-httplib-dev pkg-config python3 chromium >/dev/null
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi
