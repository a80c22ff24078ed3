#!/usr/bin/env bash
# ./test.sh [ctest arguments]: the same set-up as ./run.sh, then the whole test suite.
# Long studies are behind ctest labels: ./test.sh -L study
set -euo pipefail
cd "$(dirname "$0")"
source .ci/setup.sh
cd build
if [ $# -eq 0 ]; then
  ctest --output-on-failure -LE "study|stress" -j2
else
  ctest --output-on-failure "$@"
fi
