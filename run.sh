#!/usr/bin/env bash
# ./run.sh [scene.yaml] [-option value ...]
# Installs what is missing, builds, runs the scene into out/<scene-name>/ and writes the plots.
set -euo pipefail
cd "$(dirname "$0")"
source .ci/setup.sh

scene=inputs/case2_hard_soft.yaml
if [ $# -gt 0 ] && [[ "$1" != -* ]]; then
  scene="$1"
  shift
fi
if [ ! -f "$scene" ]; then
  echo "run.sh: error: scene file '$scene' does not exist" >&2
  exit 2
fi
name="$(basename "$scene" .yaml)"
outdir="out/$name"
given=()
for ((i = 1; i <= $#; i++)); do
  if [ "${!i}" = "-output_dir" ]; then j=$((i + 1)); outdir="${!j}"; fi
done
# compax refuses an option given twice: -output_dir only when the command line has none.
if ! printf '%s\n' "$@" | grep -qx -- "-output_dir"; then given=(-output_dir "$outdir"); fi
./build/compax -options_file_yaml "$scene" "${given[@]}" "$@"
/usr/bin/python3 python/plot_history.py "$outdir"
/usr/bin/python3 python/plot_fields.py "$outdir"
echo "run.sh: results and plots in $outdir/"
