#!/usr/bin/env bash
# ./test.sh [ctest arguments]: the same set-up as ./run.sh, then the whole test suite.
# Long studies are behind ctest labels: ./test.sh -L study
set -euo pipefail
cd "$(dirname "$0")"
source .ci/setup.sh
cd build
if [ $# -eq 0 ]; then
  # One test per core, at least two: the two longest start first, one on each (tests/CMakeLists.txt).
  jobs=$(nproc 2>/dev/null || echo 2)
  [ "$jobs" -ge 2 ] || jobs=2
  ctest --output-on-failure -LE "study|stress" -j"$jobs"
else
  ctest --output-on-failure "$@"
fi
