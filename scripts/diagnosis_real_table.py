#!/usr/bin/env python3
"""results/diagnosis/real/README.md from the reports scripts/diagnosis-real.sh wrote there.

Every figure is read from report.json / summary.json of that run; MBARI's own model's RMSE is
the anchor its README gives (../shared/data/mbari/README.md, "The anchor")."""
import json
import sys
from pathlib import Path

MBARI_MODEL_KPA = {"p_C": 12.47, "p_D": 19.21}  # ../shared/data/mbari/README.md


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def kpa(v):
    return f"{v / 1e3:.2f}"


def main(out):
    out = Path(out)
    whole = load(out / "whole" / "report.json")
    first = load(out / "first_half" / "report.json")
    replay_whole = load(out / "whole_replay" / "summary.json")
    replay_second = load(out / "second_half_replay" / "summary.json")
    replay_own = load(out / "second_half_replay_own_delay" / "summary.json")
    lines = ["# The MBARI bench recording diagnosed (issue 11)", ""]
    lines += [
        "Real bench data: MBARI's wave-energy buoy gas spring on its test machine "
        "(`../shared/data/mbari/`, 50 Hz, 400 s, no temperature channel). Regenerate: "
        "`bash scripts/diagnosis-real.sh` (about 2 minutes on 2 threads).",
        "",
        f"**Verdict (whole recording).** {whole['verdict']}",
        "",
        "## Named effects (whole recording)",
        "",
        "| effect | parameters | validated |",
        "|---|---|---|",
    ]
    for e in whole["effects"]:
        params = ", ".join(f"{k} = {v:.4g}" for k, v in sorted(e["parameters"].items()))
        val = "no held-out check (one recording)" if e["validated"] is None else str(e["validated"])
        lines.append(f"| {e['id']} | {params} | {val} |")
    lines += ["", "Nominal parameters of the final model: " + ", ".join(
        f"{k} = {v:.4g}" for k, v in sorted(whole["final"]["parameters"].items())) + ".", ""]
    lines += [
        "## Pressure RMSE per chamber [kPa]",
        "",
        "| model | p_C | p_D |",
        "|---|---|---|",
        f"| MBARI's own model (polytropic, fitted exponents; its README) | "
        f"{MBARI_MODEL_KPA['p_C']:.2f} | {MBARI_MODEL_KPA['p_D']:.2f} |",
        f"| nominal baseline (the toml) | {kpa(whole['baseline']['rmse']['p_C'])} | "
        f"{kpa(whole['baseline']['rmse']['p_D'])} |",
        f"| diagnosis, whole recording (final model) | {kpa(whole['final']['rmse']['p_C'])} | "
        f"{kpa(whole['final']['rmse']['p_D'])} |",
        f"| replay of the whole recording on `whole/calibrated.toml` | "
        f"{kpa(replay_whole['rmse']['p_C'])} | {kpa(replay_whole['rmse']['p_D'])} |",
        "",
        "## Out of sample: fitted on the first half, predicting the second",
        "",
        "`first_half/`: the diagnosis of t < 200 s; `second_half_replay/`: t >= 200 s replayed on "
        "`first_half/calibrated.toml` (its initial chamber temperatures fitted on it, as the "
        "recording has no temperature channel; the device and the acquisition, one logger, "
        "from the first half).",
        "",
        "| RMSE [kPa] | p_C | p_D |",
        "|---|---|---|",
        f"| first half, in sample (diagnosis final) | {kpa(first['final']['rmse']['p_C'])} | "
        f"{kpa(first['final']['rmse']['p_D'])} |",
        f"| second half, out of sample (replay) | {kpa(replay_second['rmse']['p_C'])} | "
        f"{kpa(replay_second['rmse']['p_D'])} |",
        f"| second half, out of sample, its own pressure delay fitted on it "
        f"(`--fit-acquisition`: delay_p = {replay_own['fitted'].get('delay_p', float('nan')):.4g} s) | "
        f"{kpa(replay_own['rmse']['p_C'])} | {kpa(replay_own['rmse']['p_D'])} |",
        "",
        "First half's effects: " + (", ".join(
            e["id"] + " (" + ", ".join(f"{k} = {v:.4g}" for k, v in sorted(e["parameters"].items()))
            + ")" for e in first["effects"]) or "none") + ".",
        "",
        f"Time: whole {whole['statistics']['seconds']:.0f} s "
        f"({whole['statistics']['simulations']} simulations), first half "
        f"{first['statistics']['seconds']:.0f} s, on 2 threads.",
        "",
        "Plots: `whole/*.png` and `first_half/*.png` (baseline and final model as lines, the "
        "measured samples above them; residuals with the mismatch windows), "
        "`whole_replay/replay.png` and `second_half_replay/replay.png` (the model as a line, "
        "the measured samples above it); under the pressures of each, the recorded z [mm] and "
        "the valve (a sealed spring: the model's valve stays closed, no command recorded).",
        "",
    ]
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1])
