#!/bin/bash
# README command (b): install, build, and run the whole test suite (C++ core and filter tests,
# real-data tests when ../shared/data exists, pvpython, mpirun pvbatch with 2 and 3 ranks, the
# GUI under Xvfb), after the core's unit tests built and run under -fsanitize=address,undefined.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup-debian.sh"
ASAN_DIR="${BUILD_DIR}-asan"
cmake -S "$SRC_DIR" -B "$ASAN_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMM_ENABLE_SANITIZERS=ON
cmake --build "$ASAN_DIR" -j"$(nproc)" --target TestDualContouringExhaustive TestDualContouringCases TestSimplexMesh \
  TestSimplexTopology TestSimplexDeformation TestDualGuard TestSurfaceSmoothing TestIntersections \
  TestInputChecks TestLabelTable
ctest --test-dir "$ASAN_DIR" --output-on-failure -j2 -R '^Core\.'
ctest --test-dir "$BUILD_DIR" --output-on-failure -j2
