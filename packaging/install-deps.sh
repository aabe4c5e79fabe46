#!/usr/bin/env bash
# Installs every Debian 12 package auvmag needs to build, test and package itself.
# Safe to run more than once; needs root (or sudo).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  qt6-base-dev qt6-base-dev-tools qt6-charts-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libqt6opengl6-dev libgl-dev libvtk9-dev mpi-default-dev
  libssl-dev libeigen3-dev libceres-dev libgeographiclib-dev libgdal-dev libcgal-dev
  catch2 nlohmann-json3-dev libcli11-dev libfast-float-dev libfftw3-dev libbenchmark-dev
  clang libclang-rt-14-dev clang-format
  xvfb xauth libgl1-mesa-dri
  python3-scipy python3-numpy
  gmt gdal-bin poppler-utils
  dpkg-dev desktop-file-utils appstream
  slurm-wlm munge
)

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi

export DEBIAN_FRONTEND=noninteractive
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
