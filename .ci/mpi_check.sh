#!/usr/bin/env bash
# MPI check of paa sweep and paa optimize (core/distributed.h): builds with -DPAA_MPI=ON in
# build-mpi and runs each job serially (one process, one thread) and under mpirun with 2 ranks
# (one thread each):
# - sweep: the merged sweep.csv and every part byte for byte (cmp);
# - optimize (.ci/mpi_optimize_problem.toml: three speeds, mass and seal friction uncertain,
#   short NLopt budgets): the design files, evaluations.csv, speeds.csv and the histories byte
#   for byte, and report.json equal but for the fields that time the run on this machine
#   (stripped by .ci/strip_timing.py: every "wall_time" and "mean_fast_simulation_time"; they
#   measure the run, not its result; the report holds no host or date). report.md is not
#   compared: its tables are report.json's figures and its wall-time columns.
# - optimize resumed on 2 ranks: a serial run killed (kill -9) once its evaluation log holds 200
#   lines, rerun under mpirun on the same folder: every logged evaluation taken, the same files
#   as the whole serial run (report.json: also but for its "resume" record).
# Each 2-rank log must say it ran on 2 ranks (two ranks that each fell back to a serial run
# would also give equal files). Exit status non-zero on any difference or failure.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="$ROOT/build-mpi"
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DPAA_BENCH=OFF -DPAA_MPI=ON >/dev/null
cmake --build "$BUILD" -j2 --target paa
MPIRUN=(mpirun --allow-run-as-root --oversubscribe -np 2)
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT

STUDY="$ROOT/studies/sweep_default.toml"
"$BUILD/paa" sweep "$STUDY" --out "$WORK/serial" --threads 1
"${MPIRUN[@]}" "$BUILD/paa" sweep "$STUDY" --out "$WORK/mpi" --threads 1 | tee "$WORK/mpi.log"
grep -q "on 2 MPI rank(s)" "$WORK/mpi.log" || { echo "mpi_check: sweep not run on 2 ranks" >&2; exit 1; }
cmp "$WORK/serial/sweep.csv" "$WORK/mpi/sweep.csv"
for part in "$WORK"/serial/parts/chunk_*.csv; do
  cmp "$part" "$WORK/mpi/parts/$(basename "$part")"
done
echo "mpi_check: serial and 2-rank sweep.csv identical ($(wc -l <"$WORK/serial/sweep.csv") lines)"

PROBLEM="$ROOT/.ci/mpi_optimize_problem.toml"
OPTS=(--evaluations 60 --adaptive-evaluations 6 --samples 16 --no-plots --no-bound)
start=$(date +%s)
"$BUILD/paa" optimize "$PROBLEM" --out "$WORK/opt_serial" --threads 1 "${OPTS[@]}" \
  2>"$WORK/opt_serial.log"
mid=$(date +%s)
"${MPIRUN[@]}" "$BUILD/paa" optimize "$PROBLEM" --out "$WORK/opt_mpi" --threads 1 "${OPTS[@]}" \
  2>"$WORK/opt_mpi.log"
end=$(date +%s)
grep -q "on 2 MPI rank(s)" "$WORK/opt_mpi.log" ||
  { echo "mpi_check: optimize not run on 2 ranks" >&2; cat "$WORK/opt_mpi.log" >&2; exit 1; }
for f in evaluations.csv speeds.csv history_fixed.csv history_adaptive.csv; do
  cmp "$WORK/opt_serial/$f" "$WORK/opt_mpi/$f"
done
designs=0
for f in "$WORK"/opt_serial/design*.toml; do
  cmp "$f" "$WORK/opt_mpi/$(basename "$f")"
  designs=$((designs + 1))
done
[ "$designs" -gt 0 ] || { echo "mpi_check: optimize wrote no design file" >&2; exit 1; }
python3 "$ROOT/.ci/strip_timing.py" "$WORK/opt_serial/report.json" >"$WORK/serial.json"
python3 "$ROOT/.ci/strip_timing.py" "$WORK/opt_mpi/report.json" >"$WORK/mpi.json"
cmp "$WORK/serial.json" "$WORK/mpi.json"
echo "mpi_check: serial and 2-rank optimize identical (report.json but for its timings," \
  "$designs design file(s), evaluations.csv $(wc -l <"$WORK/opt_serial/evaluations.csv") lines;" \
  "serial $((mid - start)) s, 2 ranks $((end - mid)) s)"

# The resume on 2 ranks of a serial run killed part way.
"$BUILD/paa" optimize "$PROBLEM" --out "$WORK/opt_resume" --threads 1 "${OPTS[@]}" 2>/dev/null &
pid=$!
log="$WORK/opt_resume/evaluations.partial.csv"
while kill -0 "$pid" 2>/dev/null && [ "$(cat "$log" 2>/dev/null | wc -l)" -lt 200 ]; do sleep 0.05; done
kill -9 "$pid" 2>/dev/null || { echo "mpi_check: the run to kill ended first" >&2; exit 1; }
wait "$pid" 2>/dev/null || true
"${MPIRUN[@]}" "$BUILD/paa" optimize "$PROBLEM" --out "$WORK/opt_resume" --threads 1 "${OPTS[@]}" \
  2>"$WORK/opt_resume.log"
grep -q "on 2 MPI rank(s)" "$WORK/opt_resume.log" &&
  grep -q "paa optimize: resumed: " "$WORK/opt_resume.log" ||
  { echo "mpi_check: no resume on 2 ranks" >&2; cat "$WORK/opt_resume.log" >&2; exit 1; }
for f in evaluations.csv speeds.csv history_fixed.csv history_adaptive.csv design.toml \
  design_adaptive.toml; do
  cmp "$WORK/opt_serial/$f" "$WORK/opt_resume/$f"
done
python3 "$ROOT/.ci/strip_timing.py" "$WORK/opt_resume/report.json" --drop resume >"$WORK/resume.json"
python3 "$ROOT/.ci/strip_timing.py" "$WORK/opt_serial/report.json" --drop resume >"$WORK/serial_r.json"
cmp "$WORK/serial_r.json" "$WORK/resume.json"
echo "mpi_check: a serial optimize killed and resumed on 2 ranks gives the whole run's files" \
  "($(grep "paa optimize: resumed" "$WORK/opt_resume.log"))"
