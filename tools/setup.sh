#!/usr/bin/env bash
# Installs exactly the Debian 12 packages shaker needs to build, test, plot and run the studies
# (snakemake: studies/Snakefile). Safe to rerun.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake git pkg-config \
  libeigen3-dev libsundials-dev petsc-dev libhdf5-dev libgsl-dev libgtest-dev libtomlplusplus-dev \
  python3 python3-numpy python3-h5py python3-matplotlib python3-scipy python3-pytest \
  snakemake \
  > /dev/null
echo "setup: packages installed"
