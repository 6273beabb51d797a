#!/usr/bin/env bash
# From a fresh Debian 12 clone to results: installs the dependencies, builds Release into ./build,
# then opens the GUI on a sample when there is a display and a GUI, or else simulates each sample
# headless and writes report figures:
#   results/<sample>.csv            (flexdyn-cli simulate)
#   results/<sample>-plots/*.png    (flexdyn-plot: momentum and energy, also .svg)
# Usage: bash app/scripts/run-sample.sh [SAMPLE ...]     (names from samples/, without .yaml)
set -euo pipefail

# Samples run when none are named on the command line.
SAMPLES=(rigid_tumbler)

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
build_dir=${FLEXDYN_BUILD_DIR:-build}
if [ "$#" -gt 0 ]; then SAMPLES=("$@"); fi

bash app/scripts/install-deps.sh

cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
# Only the programs this script runs; the tests are built by tests/run-all.sh.
# (flexdyn-plot and the workbench `flexdyn` need Qt/Qwt; built when they exist.)
known_targets=$(ninja -C "$build_dir" -t targets all 2>/dev/null || true)
targets=(flexdyn-cli)
for optional in flexdyn-plot flexdyn; do
  if grep -q "^${optional}:" <<<"$known_targets"; then
    targets+=("$optional")
  fi
done
cmake --build "$build_dir" --parallel "$(nproc)" --target "${targets[@]}"

cli="$build_dir/app/flexdyn-cli"
plot="$build_dir/app/plot/flexdyn-plot"
gui="$build_dir/app/flexdyn"

# Samples that exist; missing ones are skipped (the sample set is still growing).
present=()
for s in "${SAMPLES[@]}"; do
  if [ -f "samples/$s.yaml" ]; then
    present+=("$s")
  else
    echo "run-sample: samples/$s.yaml not found, skipped"
  fi
done
if [ "${#present[@]}" -eq 0 ]; then
  echo "run-sample: no sample to run (looked for: ${SAMPLES[*]})"
  exit 0
fi

if [ -n "${DISPLAY:-}" ] && [ -x "$gui" ]; then
  echo "run-sample: opening samples/${present[0]}.yaml in the FlexDyn GUI"
  exec "$gui" "samples/${present[0]}.yaml"
fi

mkdir -p results
status=0
for s in "${present[@]}"; do
  echo "run-sample: simulating samples/$s.yaml"
  if ! "$cli" simulate "samples/$s.yaml" --out "results/$s.csv"; then
    echo "run-sample: error: simulation of samples/$s.yaml failed" >&2
    status=1
    continue
  fi
  if [ -x "$plot" ]; then
    if ! "$plot" "results/$s.csv" --out-dir "results/$s-plots"; then
      echo "run-sample: error: plotting results/$s.csv failed" >&2
      status=1
    fi
  else
    echo "run-sample: flexdyn-plot not built (Qt 5.15/Qwt missing?): no figures for $s"
  fi
done
if [ "$status" -eq 0 ]; then
  echo "run-sample: done; results are in $root/results"
fi
exit "$status"
