#!/bin/bash
# Install what a fresh Debian 12 machine lacks (skipped when present), then configure and build
# the plugin. Sourced by run-sample.sh and run-tests.sh; BUILD_DIR defaults to ./build.
set -euo pipefail
SRC_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$SRC_DIR/build}"
packages=(paraview paraview-dev python3-paraview python3-numpy
  libopenmpi-dev openmpi-bin libdouble-conversion-dev liblz4-dev libutfcpp-dev
  cmake g++ make xvfb xauth x11-utils imagemagick
  qtbase5-dev qttools5-dev qtxmlpatterns5-dev-tools libqt5opengl5-dev
  libglew-dev libhdf5-dev libnetcdf-dev libxml2-dev libx11-dev libboost-dev
  libcgal-dev tetgen python3-meshio)
# libcgal-dev (header-only), tetgen and python3-meshio are for the tests only: an exact oracle of
# crossing triangles, the volume mesher users run on the exported surfaces (the comparison for
# Multi-Material Tetrahedral Mesh), and a common reader of the .msh files it writes.
# The Qt and the second-row -dev packages are for the GUI parts (label picker widget, Help):
# ParaView's pqComponents links VTK modules whose third-party CMake packages they provide.
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "Installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
# TetGen's library for Multi-Material Tetrahedral Mesh, from its published source (without it
# the plugin is built without that filter, and says so).
if ! bash "$SRC_DIR/Testing/fetch-tetgen.sh" "$BUILD_DIR/_deps/tetgen"; then
  echo "Could not fetch TetGen's source: Multi-Material Tetrahedral Mesh will not be built." >&2
fi
cmake -S "$SRC_DIR" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DMM_SHARED_DATA_DIR="$SRC_DIR/../shared/data"
cmake --build "$BUILD_DIR" -j"$(nproc)"
PLUGIN="$BUILD_DIR/lib/paraview-5.11/plugins/MultiMaterialMeshing/MultiMaterialMeshing.so"
