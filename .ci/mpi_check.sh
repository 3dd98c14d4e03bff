#!/usr/bin/env bash
# MPI check of paa sweep: builds with -DPAA_MPI=ON in build-mpi, runs a small sweep serially
# (one process, one thread) and under mpirun with 2 ranks, and compares the merged sweep.csv
# byte for byte (cmp). Exit status non-zero on any difference or failure.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="$ROOT/build-mpi"
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DPAA_BENCH=OFF -DPAA_MPI=ON >/dev/null
cmake --build "$BUILD" -j2 --target paa
STUDY="$ROOT/studies/sweep_default.toml"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
"$BUILD/paa" sweep "$STUDY" --out "$WORK/serial" --threads 1
mpirun --allow-run-as-root --oversubscribe -np 2 "$BUILD/paa" sweep "$STUDY" --out "$WORK/mpi" \
  --threads 1 | tee "$WORK/mpi.log"
# Two ranks that each fell back to a serial run would also give equal files: check the split.
grep -q "on 2 MPI rank(s)" "$WORK/mpi.log" || { echo "mpi_check: not run on 2 ranks" >&2; exit 1; }
cmp "$WORK/serial/sweep.csv" "$WORK/mpi/sweep.csv"
for part in "$WORK"/serial/parts/chunk_*.csv; do
  cmp "$part" "$WORK/mpi/parts/$(basename "$part")"
done
echo "mpi_check: serial and 2-rank sweep.csv identical ($(wc -l <"$WORK/serial/sweep.csv") lines)"
