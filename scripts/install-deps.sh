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
