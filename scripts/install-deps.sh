#!/usr/bin/env bash
# Installs everything the PAA Suite builds and runs with, from Debian's packages only.
set -euo pipefail
SUDO=""
if [ "$(id -u)" != "0" ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends \
  build-essential cmake pkg-config git \
  libeigen3-dev libsundials-dev libnlopt-cxx-dev coinor-libipopt-dev \
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfmt-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  gnuplot-nox \
  pybind11-dev python3-dev python3-numpy python3-pytest \
  clang libclang-rt-14-dev clang-format \
  libopenmpi-dev openmpi-bin
