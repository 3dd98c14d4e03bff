#!/usr/bin/env bash
# optimize-resume-check.sh: `paa optimize` killed with kill -9 and rerun gives the uninterrupted
# run's result (issue 12 item 6), on the default problem (or PROBLEM.toml and extra flags).
#   bash scripts/optimize-resume-check.sh [PAA] [FRACTION] [-- paa optimize arguments...]
# Runs the problem whole into WORK/whole, then again into WORK/resumed, killed (SIGKILL) once its
# evaluation log holds FRACTION (default 0.5) of the whole run's evaluations, then reruns the
# same command there. Compares report.json without its timings (every "wall_time", the mean
# simulation time, the resume record) and the design files byte for byte; prints what the rerun
# took from the log and the simulations it saved. Exit status non-zero on any difference.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
PAA="${1:-$ROOT/build/paa}"
FRACTION="${2:-0.5}"
shift $(($# >= 2 ? 2 : $#))
[ "${1:-}" = "--" ] && shift
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
"$PAA" optimize "$@" --no-plots --out "$WORK/whole" 2>"$WORK/whole.log"
total=$(($(wc -l <"$WORK/whole/evaluations.csv") - 1))
kill_at=$(python3 -c "print(max(1, int($total * $FRACTION)))")
"$PAA" optimize "$@" --no-plots --out "$WORK/resumed" 2>"$WORK/killed.log" &
pid=$!
log="$WORK/resumed/evaluations.partial.csv"
while kill -0 "$pid" 2>/dev/null; do
  if [ -f "$log" ] && [ $(($(wc -l <"$log") - 1)) -ge "$kill_at" ]; then
    kill -9 "$pid"
    break
  fi
  sleep 0.05
done
wait "$pid" 2>/dev/null && { echo "optimize-resume-check: the run ended before the kill" >&2; exit 1; }
logged=$(($(wc -l <"$log") - 1))
"$PAA" optimize "$@" --no-plots --out "$WORK/resumed" 2>"$WORK/resumed.log"
strip='del(.. | objects | .wall_time?) | del(.mean_fast_simulation_time, .resume)'
cmp <(jq -S "$strip" "$WORK/whole/report.json") <(jq -S "$strip" "$WORK/resumed/report.json")
for f in design.toml design_adaptive.toml speeds.csv evaluations.csv; do
  cmp "$WORK/whole/$f" "$WORK/resumed/$f"
done
jq -r --argjson total "$total" --arg logged "$logged" \
  '"optimize-resume-check: killed (SIGKILL) with \($logged) of \($total) evaluations logged; " +
   "the rerun took \(.resume.replayed) from the log and saved \(.resume.simulations_saved) of " +
   "\(.simulations) simulations; report.json (timings aside), design files and evaluations.csv " +
   "identical to the uninterrupted run\u0027s"' "$WORK/resumed/report.json"
grep -h "wrote" "$WORK/whole.log" "$WORK/resumed.log" | sed 's/^/  /'
echo "  evaluations.csv: $(du -h "$WORK/whole/evaluations.csv" | cut -f1)"
