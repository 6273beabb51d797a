#!/usr/bin/env bash
# Writes the MAT-files FlexDyn produces that mat_interop.m (Octave) and mat_interop.py (SciPy,
# hdf5storage) then load; run from the repository root with a built tree:
#   bash tests/validation/peer/make_flexdyn_mat_files.sh [build/app/flexdyn-cli]
#   octave-cli --quiet tests/validation/peer/mat_interop.m
#   /usr/bin/python3 tests/validation/peer/mat_interop.py
# The MatInterop tests (tests/validation/linear/mat_interop_test.cc) read what the peers saw.
set -euo pipefail
cli=${1:-build/app/flexdyn-cli}
peer=tests/validation/peer
"$cli" linearize --ss tests/validation/linear/data/two_mass --out "$peer/flexdyn_two_mass.mat"
"$cli" linearize --ss tests/validation/linear/data/two_mass --out "$peer/flexdyn_two_mass_v73.mat" \
  --mat-version 7.3
"$cli" simulate samples/rigid_tumbler.yaml --t-end 1 --output-step 0.25 --out "$peer/flexdyn_results.mat"
