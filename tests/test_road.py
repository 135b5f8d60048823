"""Issue 6: Road.fmu's profiles against their definitions (written again here in
numpy), the ISO 8608 variance against the PSD integral, bad parameters, and the
Road + QuarterCar pair under fmpy and libcosim against QuarterCar alone."""

import os
import subprocess

import numpy as np
import pytest
import fmpy
import fmpy.validation

import drive
from conftest import FMU_DIR, ROOT, with_tmpdir

ROAD_FMU = str(FMU_DIR / "Road.fmu")
COSIM = ROOT / "scripts" / "cosim"


def road_run(params, stop, step):
    return fmpy.simulate_fmu(ROAD_FMU, stop_time=stop, output_interval=step, start_values=params,
                             output=["zr", "zr_dot"])


def test_road_fmu_validates():
    assert fmpy.validation.validate_fmu(ROAD_FMU) == []


def test_bump_is_a_one_minus_cosine_of_the_given_length():
    params = {"profile": 2, "bump_height": 0.04, "bump_length": 0.8, "speed": 8.0, "bump_start": 0.3}
    r = road_run(params, 1.0, 1e-3)
    x = 8.0 * (r["time"] - 0.3)
    inside = (x >= 0) & (x < 0.8)
    want = np.where(inside, 0.02 * (1 - np.cos(2 * np.pi * x / 0.8)), 0.0)
    want_dot = np.where(inside, 0.02 * 2 * np.pi * 8.0 / 0.8 * np.sin(2 * np.pi * x / 0.8), 0.0)
    assert np.max(np.abs(r["zr"] - want)) < 1e-15 + 1e-13 * 0.04
    assert np.max(np.abs(r["zr_dot"] - want_dot)) < 1e-12
    assert r["zr"].max() == pytest.approx(0.04, rel=1e-4)


def test_square_pulse_timing_width_and_amplitude():
    params = {"profile": 1, "pulse_amplitude": 0.015, "pulse_period": 2.0, "pulse_width": 25.0,
              "pulse_start": 0.5, "pulse_time_constant": 0.0}
    r = road_run(params, 6.0, 1e-3)
    high = r["zr"] > 0
    assert set(np.round(np.unique(r["zr"]), 12)) == {0.0, 0.015}
    rising = r["time"][1:][np.diff(high.astype(int)) == 1]
    falling = r["time"][1:][np.diff(high.astype(int)) == -1]
    assert np.allclose(rising, [0.5, 2.5, 4.5], atol=1.5e-3)
    assert np.allclose(falling - rising[: len(falling)], 0.5, atol=2e-3)  # 25 % of 2 s


@pytest.mark.parametrize("start", [0.0, 0.37])
def test_lagged_pulse_solves_the_actuator_lag(start):
    """Through the parameter path (fmpy start values), with a first rising edge at 0 s
    and later: the exact lag response, edge by edge."""
    tau, amplitude, period, width = 0.06, 0.01, 1.0, 0.75
    params = {"profile": 1, "pulse_amplitude": amplitude, "pulse_period": period,
              "pulse_width": 100 * width, "pulse_start": start, "pulse_time_constant": tau}
    r = road_run(params, 4.0, 1e-3)

    def command_at(t):
        return np.where((t >= start) & (((t - start) % period) < width * period), amplitude, 0.0)

    # tau r' = command - r, integrated exactly between the command's switching times.
    expected = np.empty_like(r["time"])
    value, last = 0.0, 0.0
    edges = sorted({start + k * period for k in range(5)}
                   | {start + k * period + width * period for k in range(5)})
    for i, t in enumerate(r["time"]):
        while last < t:
            nxt = min([e for e in edges if e > last + 1e-12] + [t])
            command = command_at(last + 1e-12)
            value = command + (value - command) * np.exp(-(nxt - last) / tau)
            last = nxt
        expected[i] = value
    assert np.max(np.abs(r["zr"] - expected)) < 1e-12
    assert np.max(expected) > 0.9 * amplitude
    # The derivative is the lag equation's right-hand side.
    phase = (r["time"] - start) % period
    inner = (np.abs(phase - width * period) > 2e-3) & (np.abs(phase) > 2e-3) \
        & (np.abs(phase - period) > 2e-3)
    assert np.allclose(r["zr_dot"][inner], ((command_at(r["time"]) - r["zr"]) / tau)[inner], atol=1e-9)


def test_sweep_frequency_rises_linearly():
    params = {"profile": 4, "sweep_amplitude": 0.01, "sweep_f_start": 1.0, "sweep_f_end": 9.0, "sweep_duration": 4.0}
    r = road_run(params, 5.0, 5e-4)
    t = r["time"]
    phase = np.where(t <= 4.0, 2 * np.pi * (t + t * t), 2 * np.pi * (4.0 + 16.0 + 9.0 * (t - 4.0)))
    assert np.max(np.abs(r["zr"] - 0.01 * np.sin(phase))) < 1e-12
    # Upward zero crossings: their spacing is 1 / f(t), f(t) = 1 + 2 t.
    ups = t[1:][(r["zr"][:-1] < 0) & (r["zr"][1:] >= 0)]
    middle = (ups[:-1] + ups[1:]) / 2
    sweep = middle < 4.0
    assert np.allclose(1 / np.diff(ups)[sweep], 1 + 2 * middle[sweep], rtol=0.02)


def iso_variance(iso_class, seed=3, speed=20.0, stop=300.0, step=0.005):
    r = road_run({"profile": 5, "iso_class": iso_class, "iso_seed": seed, "speed": speed}, stop, step)
    return np.var(r["zr"]), r


@pytest.mark.slow
def test_iso_road_variance_matches_the_psd_integral_and_classes_order():
    lo, hi, n0 = 0.011, 2.83, 0.1
    variances = []
    for iso_class in (2, 3, 4):
        variance, _ = iso_variance(iso_class)
        gd = 16e-6 * 4 ** (iso_class - 1)
        integral = gd * n0 ** 2 * (1 / lo - 1 / hi)
        print(f"ISO 8608 class {'ABCDEFGH'[iso_class - 1]}: variance {variance:.4e} m^2, "
              f"PSD integral {integral:.4e} m^2, ratio {variance / integral:.3f}")
        assert variance == pytest.approx(integral, rel=0.05)
        variances.append(variance)
    assert variances[0] < variances[1] < variances[2]
    assert variances[1] / variances[0] == pytest.approx(4.0, rel=1e-9)


def test_iso_road_is_deterministic_for_a_seed():
    _, a = iso_variance(3, seed=11, stop=2.0)
    _, b = iso_variance(3, seed=11, stop=2.0)
    _, c = iso_variance(3, seed=12, stop=2.0)
    assert np.array_equal(a["zr"], b["zr"]) and not np.array_equal(a["zr"], c["zr"])


@pytest.mark.parametrize("name,value,message", [
    ("pulse_period", -1.0, "pulse_period = -1: the period must be > 0 s"),
    ("pulse_width", 120.0, "pulse_width = 120: the pulse width must be within 0..100 %"),
    ("iso_class", 9, "iso_class = 9 is not an ISO 8608 class"),
    ("profile", 7, "profile = 7 is not one of"),
])
def test_bad_road_parameters_are_refused_by_name(name, value, message):
    params = {"profile": 5, name: value} if name == "iso_class" else {name: value}
    assert message in drive.refusal(ROAD_FMU, params)


def cosim(tmp_path, *args):
    out = tmp_path / f"run{len(list(tmp_path.iterdir()))}.csv"
    run = subprocess.run([str(COSIM), *args, "--out", str(out)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    return np.genfromtxt(out, delimiter=",", names=True)


@pytest.mark.slow
@pytest.mark.parametrize("road", [
    ["--road-param", "profile=2", "--road-param", "bump_height=0.03"],
    ["--road-param", "profile=3", "--road-param", "sine_frequency=2.5"],
])
def test_fmpy_pair_libcosim_pair_and_quarter_car_alone_agree(tmp_path, quarter_car_fmu, road):
    car = ["--car-param", "Ms=320", "--stop", "2", "--step", "0.001"]
    pair = cosim(tmp_path, *road, *car)
    libcosim = cosim(tmp_path, *road, *car, "--importer", "libcosim")
    # QuarterCar alone, driven by the profile sampled here from its definition.
    grid = np.arange(2001) * 1e-3
    if "profile=2" in road:
        x = 10.0 * (grid - 0.5)
        zr = np.where((x >= 0) & (x < 0.5), 0.015 * (1 - np.cos(2 * np.pi * x / 0.5)), 0.0)
    else:
        zr = 0.02 * np.sin(2 * np.pi * 2.5 * grid)
    alone = drive.run(quarter_car_fmu, {"Ms": 320.0}, grid, zr, outputs=("zs", "zu", "vs", "vu", "acc_s"))
    for name in ["zs", "zu", "vs", "vu", "acc_s"]:
        peak = np.max(np.abs(alone[name]))
        assert peak > 0
        assert np.max(np.abs(pair[name] - alone[name])) <= 1e-12 * peak, name
        assert np.max(np.abs(libcosim[name] - alone[name])) <= 1e-12 * peak, name
    # Each row's zr is the road at the row's time, from t = 0, under both masters.
    for run in (pair, libcosim):
        assert run["time"][0] == 0.0 and np.allclose(run["time"], grid, atol=1e-12)
        assert np.max(np.abs(run["zr"] - zr)) <= 1e-12 * np.max(np.abs(zr))


def test_pair_with_input_derivatives(tmp_path):
    road = ["--road-param", "profile=3", "--road-param", "sine_frequency=4", "--stop", "1", "--step", "0.01"]
    held = cosim(tmp_path, *road)
    ramped = cosim(tmp_path, *road, "--derivatives")
    # First-order hold follows the sine between samples: a different, smoother answer.
    difference = np.max(np.abs(held["zs"] - ramped["zs"]))
    assert 1e-6 < difference < 0.5 * np.max(np.abs(held["zs"]))


@pytest.mark.parametrize("args,message", [
    (["--road-param", "bogus=1"], 'Road has no parameter "bogus"'),
    (["--car-param", "Ms=-1"], "cosim: QuarterCar: Ms: Ms = -1 is not physical"),
    (["--car-param", "Ms=-1", "--importer", "libcosim"], "Ms = -1 is not physical"),
    (["--road-param", "profile=9", "--importer", "libcosim"], "profile"),
    (["--road-param", "profile=2.5"], '"2.5" is not an integer'),
    (["--step", "0.3", "--stop", "1"], "--stop 1 is not a whole number of steps of 0.3 s"),
    (["--output-interval", "0.0015"], "--output-interval 0.0015 is not a whole number of steps"),
    (["--out", "/nonexistent/x.csv"], "the folder /nonexistent does not exist"),
    (["--importer", "libcosim", "--derivatives"], "--derivatives needs --importer fmpy"),
    (["--car-param", "Ms=300", "--car-param", "Ms=310"], "--car-param Ms is given twice"),
])
def test_cosim_refuses_bad_arguments_in_one_line(tmp_path, script_tmpdir, args, message):
    args = args if "--out" in args else args + ["--out", str(tmp_path / "x.csv")]
    run = subprocess.run([str(COSIM), *args], capture_output=True, text=True, timeout=60,
                         env=with_tmpdir(script_tmpdir))
    assert run.returncode == 2, run.stderr
    assert message in run.stderr and len(run.stderr.strip().splitlines()) == 1, run.stderr
    assert run.stderr.startswith("cosim: ")
    assert list(tmp_path.iterdir()) == []  # nothing written
    assert list(script_tmpdir.iterdir()) == []  # nothing left in the temporary folder


def test_cosim_output_interval_and_clean_temporary_folder(tmp_path, script_tmpdir):
    out = tmp_path / "every10ms.csv"
    run = subprocess.run([str(COSIM), "--road-param", "profile=3", "--stop", "1", "--output-interval", "0.01",
                          "--out", str(out)], capture_output=True, text=True, env=with_tmpdir(script_tmpdir))
    assert run.returncode == 0, run.stderr
    data = np.genfromtxt(out, delimiter=",", names=True)
    assert len(data) == 101 and np.allclose(data["time"], np.arange(101) * 0.01, atol=1e-12)
    assert np.max(np.abs(data["zr"] - 0.02 * np.sin(2 * np.pi * data["time"]))) < 1e-12
    assert list(script_tmpdir.iterdir()) == []


def test_cosim_makes_the_folder_of_an_output_inside_target():
    """The README's first co-simulation writes into target/cosim/, which a fresh clone
    lacks: a folder inside target/ is made, one elsewhere must exist."""
    import shutil
    import uuid

    folder = ROOT / "target" / f"new-{uuid.uuid4().hex}"
    try:
        run = subprocess.run([str(COSIM), "--stop", "0.1", "--out", str(folder / "cosim" / "bump.csv")],
                             capture_output=True, text=True, timeout=60)
        assert run.returncode == 0, run.stderr
        assert len(np.genfromtxt(folder / "cosim" / "bump.csv", delimiter=",", names=True)) == 101
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def test_cosim_long_run_shows_no_progress_line_when_not_a_terminal(tmp_path):
    run = subprocess.run([str(COSIM), "--stop", "12", "--output-interval", "1", "--out", str(tmp_path / "l.csv")],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0 and run.stderr == ""
    assert len(np.genfromtxt(tmp_path / "l.csv", delimiter=",", names=True)) == 13


def test_cosim_help_lists_options_defaults_and_parameters():
    run = subprocess.run([str(COSIM), "--help"], capture_output=True, text=True)
    assert run.returncode == 0
    for text in ["--road-param", "--car-param", "--stop", "default: 4", "--step", "default: 0.001",
                 "--output-interval", "--importer", "--derivatives", "--out", "target/cosim/cosim.csv",
                 "pulse_amplitude", "iso_class", "Ms, Mu, Ks, Bs, Kt, Bt", "start_in_equilibrium"]:
        assert text in run.stdout, text


@pytest.mark.parametrize("importer", ["fmpy", "libcosim"])
def test_cosim_starts_the_car_at_rest_on_the_iso_road(tmp_path, importer):
    """The ISO road starts away from zero (class D: -22 mm for seed 1); the car starts
    in its static equilibrium on it by default, without a start-up transient."""
    road = ["--road-param", "profile=5", "--road-param", "iso_class=4", "--stop", "0.2"]
    at_rest = cosim(tmp_path, *road, "--importer", importer)
    zr0 = at_rest["zr"][0]  # the road at t = 0
    assert abs(zr0) > 0.01
    # After the first step (the road held at zr0) the car still rests on it.
    assert abs(at_rest["zu"][1] - zr0) < 1e-9 and abs(at_rest["zs"][1] - zr0) < 1e-9
    assert abs(at_rest["tire_force"][1]) < 1e-6
    dropped = cosim(tmp_path, *road, "--car-param", "start_in_equilibrium=false")
    assert np.max(np.abs(dropped["tire_force"][:50])) > 1000.0  # the transient it avoids


def test_documented_commands_write_under_target_only():
    """The shell commands of the README and docs/ name no output file outside target/,
    and no two write the same file."""
    import collections
    import re

    import documents

    commands = "\n".join(code for _, code in documents.blocks("sh"))
    written = collections.Counter(re.findall(r"--out\s+(\S+)", commands))
    assert not [path for path, count in written.items() if count > 1], written
    for match in re.finditer(r"(?:--out|--bode|>)\s+(\S+)", commands):
        target = match.group(1)
        assert target.startswith(("target/", "-")), f"README writes {target} outside target/"
    for line in commands.splitlines():
        if line.startswith("scripts/plot-bode"):
            assert line.split()[3].startswith("target/"), line
