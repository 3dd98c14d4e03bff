#!/usr/bin/env python3
"""Prints a paa optimize report.json without the fields that time the run on this machine
(.ci/mpi_check.sh): every "wall_time" (the run, each optimisation, each Ipopt bound) and
"mean_fast_simulation_time" (microseconds inside simulate(), summed over threads and ranks).
They measure the run, not its result; everything else must be equal. The report holds no host
or date (its provenance: program, commit, build type, input, seed). `--drop KEY` also drops a
top-level key (the resume record of a resumed run)."""
import json
import sys

TIMING = {"wall_time", "mean_fast_simulation_time"}


def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if k not in TIMING}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x


with open(sys.argv[1]) as f:
    report = strip(json.load(f))
if len(sys.argv) == 4 and sys.argv[2] == "--drop":
    report.pop(sys.argv[3], None)
print(json.dumps(report, indent=1, sort_keys=True))
