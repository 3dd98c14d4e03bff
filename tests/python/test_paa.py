"""The paa Python module (issue 13 section 1): configs in three forms, the same summary as the
command line, physics of the series, errors, progress, threads, the GIL and cancel."""
import json
import subprocess
import threading
import time
import tomllib
import _thread

import numpy as np
import pytest

import paa

# Figures a run cannot repeat: the wall time of the timed run, and the config's name.
# The wall time, and what names the input (its source, and the provenance with its hash).
VOLATILE = {"run_time_s", "config_source", "provenance"}


def stable(summary):
    return {k: v for k, v in summary.items() if k not in VOLATILE}


def without_times(value, keys):
    """`value` with every dict entry named in `keys` (wall times: no run repeats them) dropped."""
    if isinstance(value, dict):
        return {k: without_times(v, keys) for k, v in value.items() if k not in keys}
    if isinstance(value, list):
        return [without_times(v, keys) for v in value]
    return value


def test_dict_string_and_path_configs_give_identical_results(tmp_path):
    text = paa.default_config()
    path = tmp_path / "default.toml"
    path.write_text(text)
    by_path = paa.simulate(path)
    by_str_path = paa.simulate(str(path))
    by_text = paa.simulate(text)
    by_dict = paa.simulate(tomllib.loads(text))
    assert by_path["summary"]["config_source"] == str(path)
    assert by_text["summary"]["config_source"] == "<string>"
    assert by_dict["summary"]["config_source"] == "<dict>"
    for other in (by_str_path, by_text, by_dict):
        assert stable(other["summary"]) == stable(by_path["summary"])
        assert other["series"].keys() == by_path["series"].keys()
        for name, values in by_path["series"].items():
            np.testing.assert_array_equal(other["series"][name], values, err_msg=name)
    # The built-in default (no config) is the same device and impact.
    assert stable(paa.simulate()["summary"]) == stable(by_path["summary"])


def test_summary_equals_the_command_lines_summary_json(tmp_path, paa_cli):
    path = tmp_path / "default.toml"
    path.write_text(paa.default_config())
    out = tmp_path / "cli"
    subprocess.run([str(paa_cli), "simulate", str(path), "--out", str(out), "--no-plots",
                    "--rtol", "1e-9", "--points", "500"], check=True, capture_output=True)
    cli = json.loads((out / "summary.json").read_text())
    mine = paa.simulate(str(path), rtol=1e-9, points=500)
    assert {k: v for k, v in mine["summary"].items() if k != "run_time_s"} == \
        {k: v for k, v in cli.items() if k != "run_time_s"}
    # The series are timeseries.csv's columns, value for value (shortest round-trip numbers).
    lines = (out / "timeseries.csv").read_text().splitlines()
    header = lines[0].split(",")
    assert list(mine["series"].keys()) == header
    cells = np.array([[float(c) for c in line.split(",")] for line in lines[1:]])
    for j, name in enumerate(header):
        np.testing.assert_array_equal(mine["series"][name], cells[:, j], err_msg=name)
    assert mine["series"]["valve [-]"].dtype == np.int64


def test_series_conserve_the_gas_mass_and_keep_it_with_the_valve_closed():
    r = paa.simulate(points=4000)
    assert r["status"] in ("separated", "returned", "at_rest") and r["exit_code"] == 0
    s = r["series"]
    total = s["m_C [kg]"] + s["m_D [kg]"]
    # MODEL.md 2: dm_C/dt = -mdot, dm_D/dt = +mdot, so m_C + m_D stays what it was. Tolerance:
    # the two masses are integrated states whose rates cancel exactly; 1e-9 relative allows the
    # rounding of thousands of steps and nothing physical (one valve opening moves ~1e-2 of it).
    assert np.max(np.abs(total / total[0] - 1.0)) < 1e-9
    # With the valve closed (here and at both neighbouring samples, so that no opening falls
    # between two samples) neither chamber's mass changes: same tolerance, same reason.
    valve = s["valve [-]"]
    closed = (valve[:-2] == 0) & (valve[1:-1] == 0) & (valve[2:] == 0)
    i = np.nonzero(closed)[0] + 1
    assert i.size > 100, "the default impact has long closed phases"
    assert np.max(np.abs(s["m_C [kg]"][i + 1] - s["m_C [kg]"][i]) / s["m_C [kg]"][i]) < 1e-9
    # ... while the valve does move gas when open.
    assert np.ptp(s["m_C [kg]"]) > 1e-3 * s["m_C [kg]"][0]
    assert valve.min() == 0 and valve.max() == 1


def test_energy_figures_of_the_summary_agree_with_the_series():
    r = paa.simulate(points=4000)
    f, s = r["summary"], r["series"]
    # The stroke used is the deepest z the series reaches (sampled: within a sample's travel).
    dz = np.max(np.abs(np.diff(s["z [m]"])))
    assert abs(np.max(s["z [m]"]) - f["stroke_used"]) <= dz
    # The absorbed fraction is the dissipated share of the impact energy 1/2 M v0^2.
    mass = tomllib.loads(paa.default_config())["test"]["mass"]
    v0 = s["zdot [m/s]"][0]
    assert f["absorbed_fraction"] == pytest.approx(f["dissipated_energy"] / (0.5 * mass * v0**2),
                                                   rel=1e-9)


def test_bad_key_raises_input_error_with_the_suites_message(tmp_path, paa_cli):
    config = tomllib.loads(paa.default_config())
    config["device"]["boree"] = 0.03
    with pytest.raises(paa.InputError) as dict_error:
        paa.simulate(config)
    assert isinstance(dict_error.value, ValueError)
    message = str(dict_error.value)
    assert message.startswith("<dict>:") and "[device] boree" in message
    assert "unknown key" in message and "bore" in message
    # The same text in a file: the message the command line prints, word for word.
    path = tmp_path / "bad.toml"
    path.write_text(paa.to_toml(config))
    with pytest.raises(paa.InputError) as file_error:
        paa.simulate(path)
    cli = subprocess.run([str(paa_cli), "simulate", str(path), "--out", str(tmp_path / "o")],
                         capture_output=True, text=True)
    assert cli.returncode == 1
    assert str(file_error.value) in cli.stderr
    assert str(file_error.value).startswith(f"{path}:")
    # A value out of range names the line, the key, the rule and the probable unit.
    text = paa.default_config().replace("pressure = 500000.0", "pressure = 5")
    assert text != paa.default_config()
    with pytest.raises(paa.InputError, match=r"<string>:\d+:\d+: \[initial\] pressure = 5: "
                                             r"must be >= .*bar"):
        paa.simulate(text)
    # A value of no TOML type is refused before the reader, naming the key.
    config = tomllib.loads(paa.default_config())
    config["initial"]["pressure"] = None
    with pytest.raises(paa.InputError, match=r"<dict>: \[initial\] pressure: .*no TOML form"):
        paa.simulate(config)
    # Options are checked as the command line's flags are.
    with pytest.raises(paa.InputError, match="rtol"):
        paa.simulate(rtol=1.0)
    with pytest.raises(paa.InputError, match="integrator"):
        paa.simulate(integrator="euler")
    with pytest.raises(TypeError):
        paa.simulate(rtool=1e-8)
    with pytest.raises(paa.InputError, match=r"missing\.toml: .*does not exist"):
        paa.simulate(str(tmp_path / "missing.toml"))


def test_numerical_failure_is_a_status_not_an_exception():
    r = paa.simulate(max_steps=5)
    assert r["status"] == "work_budget_exceeded"
    assert r["exit_code"] == 2
    assert r["summary"]["message"]
    assert r["series"] == {}


def test_sweep_reports_progress_and_ends_at_the_total(small_sweep):
    reports = []
    r = paa.sweep(small_sweep, threads=1, progress=lambda *a: reports.append(a))
    assert r["run"]["points"] == 8 and r["run"]["computed"] == 8
    assert reports and all(stage == "sweep" for stage, _, _ in reports)
    assert reports[-1][1:] == (8, 8)
    done = [d for _, d, _ in reports]
    assert done == sorted(done)
    table = r["table"]
    assert list(table["point"]) == list(range(8))
    assert table["status"][0] in ("ok", "bottomed_out") or table["status"][0].startswith("limit")
    np.testing.assert_array_equal(table["test.speed [m/s]"], [3.0] * 4 + [5.0] * 4)


def test_sweep_table_equals_the_command_lines_sweep_csv(small_sweep, tmp_path, paa_cli):
    path = tmp_path / "study.toml"
    path.write_text(paa.to_toml(small_sweep))
    out = tmp_path / "cli"
    subprocess.run([str(paa_cli), "sweep", str(path), "--out", str(out), "--threads", "1"],
                   check=True, capture_output=True)
    lines = (out / "sweep.csv").read_text().splitlines()
    header = lines[0].split(",")
    table = paa.sweep(path, threads=2)["table"]
    assert list(table.keys()) == header
    for j, name in enumerate(header):
        cells = [line.split(",")[j] for line in lines[1:]]
        mine = table[name]
        if isinstance(mine, list):
            assert mine == cells, name
        else:
            expected = np.array([float(c) if c else np.nan for c in cells])
            np.testing.assert_array_equal(mine, expected, err_msg=name)


def test_threads_give_identical_results(small_sweep):
    one = paa.sweep(small_sweep, threads=1)
    two = paa.sweep(small_sweep, threads=2)
    assert one["run"]["threads"] == 1 and two["run"]["threads"] == 2
    for name, values in one["table"].items():
        if isinstance(values, list):
            assert two["table"][name] == values
        else:
            np.testing.assert_array_equal(two["table"][name], values, err_msg=name)


def _long_sweep(small_sweep):
    # 2 x 500 = 1000 points in 500 chunks: a few tenths of a second on one thread.
    small_sweep["sweep"]["parameter"][1]["points"] = 500
    return small_sweep


def test_the_gil_is_released_during_a_long_call():
    ticks = []
    running = threading.Event()
    stop = threading.Event()

    def ticker():
        running.set()
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    thread = threading.Thread(target=ticker)
    thread.start()
    running.wait()
    begin = time.monotonic()
    # One simulation with a long series: the call makes two progress reports (start, end).
    r = paa.simulate(points=5000)
    end = time.monotonic()
    stop.set()
    thread.join()
    assert r["series"]["t [s]"].size == 5001
    during = [t for t in ticks if begin < t < end]
    # Held for the whole call, the GIL would let the ticker run at the two progress relays at
    # most; released, it ticks about once a millisecond throughout the call (which takes tens
    # of milliseconds at the least: writing and reading 5000 rows).
    assert len(during) >= 20, (len(during), end - begin)


def test_an_exception_in_the_callback_stops_the_job(small_sweep):
    study = _long_sweep(small_sweep)
    calls = []

    def callback(stage, done, total):
        calls.append(done)
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        paa.sweep(study, threads=1, progress=callback)
    assert len(calls) == 1  # no callback after the one that raised


def test_keyboard_interrupt_cancels_a_long_call(small_sweep):
    study = _long_sweep(small_sweep)
    reports = []

    def callback(stage, done, total):
        reports.append(done)
        if len(reports) == 1:
            _thread.interrupt_main()  # as Ctrl-C: SIGINT's flag, seen by the waiting thread

    with pytest.raises(KeyboardInterrupt):
        paa.sweep(study, threads=1, progress=callback)
    assert reports and max(reports) < 1000
    # The module is usable afterwards.
    assert paa.simulate(points=10)["status"] in ("separated", "returned", "at_rest")


def test_sweep_bad_key_names_the_table(small_sweep):
    small_sweep["sweep"]["chunk_size"] = 0
    with pytest.raises(paa.InputError, match=r"<dict>:\d+:\d+: \[sweep\] chunk_size = 0: must"):
        paa.sweep(small_sweep)


def test_optimize_returns_the_report_json_and_progress(tmp_path, paa_cli):
    problem_text = open(paa_source("studies/optimize_default.toml")).read()
    problem = tomllib.loads(problem_text)
    # The plumbing, not the robustness: one mass and no [uncertainty] (the nominal stages only,
    # named "fixed threshold" and "adaptive threshold"; optim/robust_design.h).
    problem["problem"]["speeds"] = [2.0, 3.0]
    problem["problem"]["mass"] = 3.0
    problem.pop("uncertainty", None)
    path = tmp_path / "problem.toml"
    path.write_text(paa.to_toml(problem))
    stages = {}
    r = paa.optimize(path, evaluations=40, adaptive_evaluations=6, bound=False,
                     compare_global=False, threads=2,
                     progress=lambda s, d, t: stages.__setitem__(s, (d, t)))
    # The command line's report.json for the same problem and flags, but for the wall times.
    out = tmp_path / "cli"
    cli = subprocess.run([str(paa_cli), "optimize", str(path), "--evaluations", "40",
                    "--adaptive-evaluations", "6", "--no-bound", "--no-compare-global",
                    "--no-plots", "--threads", "2", "--out", str(out)],
                   check=False, capture_output=True)
    # Exit code 3 (no feasible design) also writes the report (the exit-code rule).
    assert cli.returncode in (0, 3), cli.stderr
    times = {"wall_time", "mean_fast_simulation_time"}
    assert without_times(r["report"], times) == \
        without_times(json.loads((out / "report.json").read_text()), times)
    assert r["files"]["design.toml"] == (out / "design.toml").read_text()
    assert r["status"] in ("ok", "no_feasible_design")
    report = r["report"]
    assert report["fixed"]["evaluations"] > 0
    assert set(r["tables"]) >= {"speeds", "history_fixed", "history_adaptive"}
    np.testing.assert_array_equal(r["tables"]["speeds"]["speed [m/s]"], [2.0, 3.0])
    assert "optimize fixed threshold" in stages and "optimize adaptive threshold" in stages
    done, total = stages["optimize fixed threshold"]
    assert done == report["fixed"]["evaluations"] and total >= done
    if r["status"] == "ok":
        assert "design.toml" in r["files"]
        # design.toml loads back into simulate.
        assert paa.simulate(r["files"]["design.toml"])["status"]


def test_optimize_infeasible_problem_is_a_status():
    problem = tomllib.loads(open(paa_source("studies/optimize_default.toml")).read())
    # 3 m/s (the default's top speed) within 0.09 m needs at least v^2 / (2 s) = 50 m/s^2: no
    # design meets 40.
    problem["problem"]["deceleration_limit"] = 40.0
    r = paa.optimize(problem, evaluations=10, adaptive_evaluations=2, bound=False,
                     compare_global=False)
    assert r["status"] == "infeasible_problem"
    assert r["reasons"] and r["report"] is None


def test_diagnose_returns_the_report_json(tmp_path, paa_cli):
    recordings = paa_source("results/diagnosis/sets/none/recordings")
    lines = []
    r = paa.diagnose(recordings, candidates=["seal_leakage"], validate=False, threads=2,
                     progress=lambda s, d, t: lines.append(s))
    report = r["report"]
    out = tmp_path / "cli"
    subprocess.run([str(paa_cli), "diagnose", recordings, "--candidates", "seal_leakage",
                    "--no-validation", "--threads", "2", "--out", str(out)],
                   check=True, capture_output=True)
    assert without_times(report, {"seconds", "time_split"}) == \
        without_times(json.loads((out / "report.json").read_text()), {"seconds", "time_split"})
    assert report["format"] == "paa-diagnosis/1"
    assert len(report["recordings"]) == 4
    assert report["effects"] == []  # the set without effects: nothing named
    assert r["markdown"].startswith("# Diagnosis")
    assert lines and any("chi2" in s for s in lines)
    with pytest.raises(ValueError, match="candidate|effect"):
        paa.diagnose(recordings, candidates=["no_such_effect"])


def paa_source(relative):
    from conftest import SOURCE_DIR
    return str(SOURCE_DIR / relative)


def test_keyboard_interrupt_stops_an_optimisation_inside_nlopt():
    # OptimizerSettings::stop: the running NLopt stage ends at its next evaluation.
    problem = tomllib.loads(open(paa_source("studies/optimize_default.toml")).read())
    problem["problem"]["speeds"] = [2.0, 3.0]
    reports = []

    def callback(stage, done, total):
        reports.append((stage, done, total))
        if len(reports) == 1:
            _thread.interrupt_main()

    with pytest.raises(KeyboardInterrupt):
        paa.optimize(problem, evaluations=3000, bound=False, compare_global=False, threads=1,
                     progress=callback)
    stage, done, total = reports[-1]
    # The robust default's first stage (optim/robust_design.h): the nominal fixed threshold.
    assert stage == "optimize nominal, fixed threshold" and done < total


def test_an_exception_in_the_callback_stops_a_diagnosis():
    lines = []

    def callback(stage, done, total):
        lines.append(stage)
        raise ValueError("enough")

    with pytest.raises(ValueError, match="enough"):
        paa.diagnose(paa_source("results/diagnosis/sets/none/recordings"),
                     candidates=["seal_leakage"], validate=False, progress=callback)
    assert len(lines) == 1
