#!/usr/bin/env python3
"""results/diagnosis/real/README.md from the reports scripts/diagnosis-real.sh wrote there.

Every figure is read from report.json / summary.json of that run; MBARI's own model's RMSE is
the anchor its README gives (../shared/data/mbari/README.md, "The anchor")."""
import json
import re
import sys
from pathlib import Path

MBARI_MODEL_KPA = {"p_C": 12.47, "p_D": 19.21}  # ../shared/data/mbari/README.md


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def kpa(v):
    return f"{v / 1e3:.2f}"


SPEED_TARGET_S = 60.0  # issue 11 item 6: three 20 000-row recordings on 2 cores


def natural(names):
    """Names sorted with their digits as numbers (lag5 before lag10)."""
    return sorted(names, key=lambda n: [int(p) if p.isdigit() else p
                                        for p in re.split(r"(\d+)", n)])


def three_chains_section(j):
    """The set of three recordings whose pressure channels lag by 0, 0.1 and 0.2 s more."""
    lines = [
        "## Three recordings, three measurement chains (issue 11 items 1 and 6)",
        "",
        "`three_chains/`: the recording three times, its pressure channels read 0, 5 and 10 rows "
        "(0, 0.1, 0.2 s) later than z (`scripts/diagnosis-real.sh` makes them), as loggers of one "
        "stand may differ in timing: one device, a pressure delay per recording. "
        f"{len(j['recordings'])} recordings, N = {j['statistics']['samples']} samples.",
        "",
        f"**Verdict.** {j['verdict']}",
        "",
        "| effect | parameter | " + " | ".join(natural(j["acquisition"])) +
        " | validated (held-out gain) |",
        "|---|---|" + "---|" * len(j["acquisition"]) + "---|",
    ]
    recs = natural(j["acquisition"])  # the recordings' names
    for e in j["effects"]:
        shared = {k: v for k, v in e["parameters"].items() if ":" not in k}
        per = {}
        for k, v in e["parameters"].items():
            if ":" in k:
                name, rec = k.split(":", 1)
                per.setdefault(name, {})[rec] = v
        gain = e.get("heldout_gain")
        yes_no = {True: "yes", False: "no", None: "no held-out check"}[e["validated"]]
        val = f"{yes_no} ({gain:.4g})" if gain is not None else yes_no
        for name, v in sorted(shared.items()):
            lines.append(f"| {e['id']} | {name} (shared) | " +
                         " | ".join(f"{v:.4g}" for _ in recs) + f" | {val} |")
        for name, vals in sorted(per.items()):
            lines.append(f"| {e['id']} | {name} (per recording) | " +
                         " | ".join(f"{vals[r]:.4g}" if r in vals else "-" for r in recs) +
                         f" | {val} |")
    secs = j["statistics"]["seconds"]
    split = ", ".join(f"{k} {v:.1f} s" for k, v in j["time_split"].items())
    lines += [
        "",
        f"RMSE of the final model: p_C {kpa(j['final']['rmse']['p_C'])} kPa, "
        f"p_D {kpa(j['final']['rmse']['p_D'])} kPa.",
        "",
        f"Time: {secs:.0f} s wall on 2 threads ({j['statistics']['simulations']} simulations); "
        f"the target is {SPEED_TARGET_S:.0f} s: "
        + ("met" if secs <= SPEED_TARGET_S else "**not met**") + f". Split: {split}.",
        "",
    ]
    return lines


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
        "`bash scripts/diagnosis-real.sh` (about 5 minutes on 2 threads).",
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
    ]
    lines += three_chains_section(load(out / "three_chains" / "report.json"))
    lines += [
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
