#!/usr/bin/env python3
"""A small study with the paa Python module: the default absorber hit at five speeds.

Prints a table (stroke used, peak deceleration, absorbed fraction, valve switches per speed)
and, when matplotlib is installed, plots the force-stroke curves and the chamber pressures
into OUT/python_study.png (otherwise says that it skipped the plot).

Run from the repository root after building (README "Python"):
    PYTHONPATH=build/python /usr/bin/python3 examples/python_study.py [--out DIR]
A second or two; CTest runs it (python_example).
"""
import argparse
import os
import sys
import tomllib

import paa

SPEEDS = [2.0, 3.0, 4.0, 5.0, 6.0]  # [m/s] impact speeds of the study


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/python_study", help="folder of the plot")
    args = parser.parse_args()

    base = tomllib.loads(paa.default_config())  # the built-in device and impact, as a dict
    runs = []
    for speed in SPEEDS:
        config = dict(base, test=dict(base["test"], speed=speed))
        runs.append((speed, paa.simulate(config, points=1000)))

    print(f"paa {paa.__version__}: default device, impact mass {base['test']['mass']} kg, "
          f"F_ref {base['controller']['force_ref']} N")
    print(f"{'v0 [m/s]':>9} {'status':>12} {'stroke [mm]':>12} {'peak decel [g]':>15} "
          f"{'absorbed [-]':>13} {'switches':>9}")
    for speed, r in runs:
        s = r["summary"]

        def cell(value, scale, digits):
            return "undefined" if value is None else f"{value * scale:.{digits}f}"

        print(f"{speed:9.2f} {r['status']:>12} {cell(s['stroke_used'], 1e3, 2):>12} "
              f"{cell(s['peak_deceleration'], 1 / 9.80665, 2):>15} "
              f"{cell(s['absorbed_fraction'], 1, 4):>13} {s['valve_switches']:>9}")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: plot skipped")
        return 0
    fig, (ax_f, ax_p) = plt.subplots(1, 2, figsize=(11, 4.2))
    for speed, r in runs:
        t = r["series"]
        ax_f.plot(t["z [m]"] * 1e3, t["F_e [N]"], label=f"{speed:g} m/s")
        ax_p.plot(t["t [s]"] * 1e3, t["p_C [Pa]"] * 1e-6, label=f"p_C, {speed:g} m/s")
    ax_f.set_xlabel("stroke z [mm]")
    ax_f.set_ylabel("absorber force F_e [N]")
    ax_f.set_title("force-stroke curves")
    ax_f.legend(title="impact speed", loc="best", fontsize=8)
    ax_p.set_xlabel("time [ms]")
    ax_p.set_ylabel("chamber C pressure [MPa, absolute]")
    ax_p.set_title("pressure in chamber C")
    ax_p.legend(loc="best", fontsize=8)
    fig.tight_layout()
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "python_study.png")
    partial = path + ".partial.png"  # written whole or not at all: a temporary file renamed
    fig.savefig(partial, dpi=110)
    os.replace(partial, path)
    print(f"plot: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
