#!/usr/bin/env bash
# results/diagnosis/real/ (issue 11, "What shows it"): the real MBARI bench recording
# (../shared/data/mbari, README there) diagnosed whole, and out of sample: diagnosed on its first
# half (t < 200 s), the second half (t >= 200 s) replayed on the first half's calibrated.toml.
# The halves are cut here: rows by t, the second half's toml with its [initial] pressures from
# its first row (RECORDINGS.md: the state at the recording's first sample). About 5 minutes on
# 2 threads. The traces/ CSVs behind the plots (6 MB) are not kept. Usage: bash scripts/diagnosis-real.sh [MBARI_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
PAA=./build/paa
SRC=${1:-../shared/data/mbari}
STEM=FrictionIDMovesWithBiasCurr
OUT=results/diagnosis/real
# A fixed relative work folder (not mktemp): the reports' provenance names the recordings'
# folder, so a rerun writes the same text.
WORK=build/diagnosis-real-work
rm -rf "$WORK"
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$WORK/whole" "$WORK/first" "$WORK/second"
cp "$SRC/$STEM.csv" "$SRC/$STEM.toml" "$WORK/whole/"
awk -F, 'NR == 1 || $1 < 200' "$SRC/$STEM.csv" > "$WORK/first/${STEM}_first.csv"
cp "$SRC/$STEM.toml" "$WORK/first/${STEM}_first.toml"
awk -F, 'NR == 1 || $1 >= 200' "$SRC/$STEM.csv" > "$WORK/second/${STEM}_second.csv"
read -r PC PD < <(awk -F, 'NR == 2 {print $3, $4}' "$WORK/second/${STEM}_second.csv")
sed -e "/^\[initial\]/,/^\[/ s/^pressure = .*/pressure = $PC  # both chambers; per-chamber below/" \
    -e "/^\[initial\]/,/^\[/ s/^pressure_C = .*/pressure_C = $PC/" \
    -e "/^\[initial\]/,/^\[/ s/^pressure_D = .*/pressure_D = $PD/" \
    "$SRC/$STEM.toml" > "$WORK/second/${STEM}_second.toml"
# Three recordings of 20 000 rows whose measurement chains differ (issue 11 items 1 and 6): the
# recording with its pressure channels read 0, 5 and 10 rows (0, 0.1, 0.2 s) later than z, as
# when loggers of the same stand differ in timing (RECORDINGS.md). Row k of copy s holds t_k, z_k
# and the pressures of row k - s; its toml's initial pressures are its first row's. The
# diagnosis should find one device and a pressure delay per recording 0.1 s apart.
mkdir -p "$WORK/three_chains"
for s in 0 5 10; do
  n="$WORK/three_chains/${STEM}_lag${s}"
  awk -F, -v s="$s" 'BEGIN { OFS = "," } NR == 1 { print; next }
    { t[NR] = $1; z[NR] = $2; pc[NR] = $3; pd[NR] = $4 }
    END { for (i = 2 + s; i <= NR; i++) print t[i], z[i], pc[i - s], pd[i - s] }' \
    "$SRC/$STEM.csv" > "$n.csv"
  read -r PC PD < <(awk -F, 'NR == 2 {print $3, $4}' "$n.csv")
  sed -e "/^\[initial\]/,/^\[/ s/^pressure = .*/pressure = $PC  # both chambers; per-chamber below/" \
      -e "/^\[initial\]/,/^\[/ s/^pressure_C = .*/pressure_C = $PC/" \
      -e "/^\[initial\]/,/^\[/ s/^pressure_D = .*/pressure_D = $PD/" \
      "$SRC/$STEM.toml" > "$n.toml"
done
$PAA diagnose "$WORK/whole" --out "$OUT/whole" --threads 2
$PAA diagnose "$WORK/three_chains" --out "$OUT/three_chains" --threads 2
$PAA diagnose "$WORK/first" --out "$OUT/first_half" --threads 2
$PAA replay "$OUT/first_half/calibrated.toml" "$WORK/second/${STEM}_second.csv" \
  --out "$OUT/second_half_replay"
# The same with the second half's own acquisition (its pressure delay) fitted on it.
$PAA replay "$OUT/first_half/calibrated.toml" "$WORK/second/${STEM}_second.csv" \
  --out "$OUT/second_half_replay_own_delay" --fit-acquisition
$PAA replay "$OUT/whole/calibrated.toml" "$WORK/whole/$STEM.csv" --out "$OUT/whole_replay"
rm -rf "$OUT"/*/traces
python3 scripts/diagnosis_real_table.py "$OUT" > "$OUT/README.md.tmp"
mv "$OUT/README.md.tmp" "$OUT/README.md"
