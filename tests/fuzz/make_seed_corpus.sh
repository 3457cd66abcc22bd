#!/bin/sh
# Rebuilds the fuzzers' seed corpus (tests/fuzz/corpus/) from the project's own files: case files
# of every kind, ISO-MME test folders packed as tests/fuzz/fuzz_entry_points.hpp describes (each
# channel cut to its first 16 samples, its "Number of samples" set to match), and the heads of the
# verification CSVs. Run from the project root; the corpus is committed.
set -eu
out=tests/fuzz/corpus
rm -rf "$out"
mkdir -p "$out/case_loader" "$out/iso_mme_reader" "$out/measured_csv_reader" "$out/deck_import"

for case in cases/models/part572_50th.json cases/verification/compound_pendulum.json \
            cases/verification/free_chain_energy.json cases/dummy/part572_free_fall.json \
            cases/head_neck_pendulum/head_0deg_test8.json cases/torso_pendulum/*run16*.json \
            cases/airbag_static/*config1*031*.json cases/belted_sled/run2049_harness.json \
            cases/belted_sled/run2049_standard_belt.json cases/airbag_sled/run_preinflated_bag.json \
            cases/hidden_effects/torso_rubber_spine_friction_and_mode.json; do
  [ -f "$case" ] && cp "$case" "$out/case_loader/$(basename "$(dirname "$case")")_$(basename "$case")"
done

samples=16
for folder in measured/synthetic/head_neck_pendulum_mode/data measured/synthetic/airbag_config1_031psi_stretch/data \
              measured/synthetic/belted_sled_chest_compliance/data; do
  name=$(basename "$(dirname "$folder")")
  {
    for file in "$folder"/*.mme; do
      echo "=== $(basename "$file")"; cat "$file"
    done
    for file in "$folder"/Channel/*; do
      echo "=== Channel/$(basename "$file")"
      case "$file" in
        *.chn) cat "$file" ;;
        *) awk -v n="$samples" '
             /^Number of samples *:/ { sub(/:.*/, ":" n); print; next }
             /^[A-Za-z][^:]*:/ && !values { print; next }
             { values = 1; if (++kept <= n) print }' "$file" ;;
      esac
    done
  } > "$out/iso_mme_reader/$name.txt"
done

for file in measured/verification/*/exact.csv; do
  head -n 40 "$file" > "$out/measured_csv_reader/$(basename "$(dirname "$file")").csv"
done

# The report's two printed decks, and Appendix B cut after its cards (no time-zero printout).
cp cases/decks/appendix_b_torso_rubber_spine_run25.txt cases/decks/appendix_c_torso_pin_spine.txt "$out/deck_import/"
sed '/^MAIN3D FUNCTIONS/,$d' cases/decks/appendix_b_torso_rubber_spine_run25.txt > "$out/deck_import/appendix_b_cards_only.txt"
