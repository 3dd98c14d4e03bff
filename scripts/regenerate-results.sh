#!/usr/bin/env bash
# Regenerates everything under results/ with the project's own commands (after a Release
# build in build/ with the benchmarks: cmake -S . -B build -DCMAKE_BUILD_TYPE=Release).
# Each line is also listed in the README, where it says what it writes.
set -euo pipefail
cd "$(dirname "$0")/.."
PAA=./build/paa
$PAA paper --out results/paper
$PAA optimize --out results/optimize
$PAA tradeoffs --out results/tradeoffs
rm -rf results/studies/sweep/parts  # computed by an older build: start afresh
$PAA sweep studies/sweep_default.toml --out results/studies/sweep
$PAA thresholds studies/thresholds_default.toml --out results/studies/thresholds
$PAA sensitivity studies/sensitivity_default.toml --out results/studies/sensitivity
$PAA sweep studies/sweep_default.toml --out results/studies/sweep --throughput-report results/studies/throughput.md
$PAA diagnosis-proof --out results/diagnosis --seed 1
$PAA diagnosis-fdr --out results/diagnosis --sets 20 --seed 1 --threads 2  # several minutes
bash scripts/diagnosis-real.sh  # the real MBARI recording, and three chains of it: about 5 minutes
$PAA force-ref-scan --out results/kernel
./build/kernel_bench --write-report results/bench.md
./build/robustness_report --paa ./build/paa --write results/robustness.md
