"""Issue 30: Rig.fmu, paper 2's rig as built, through fmpy with the valve held over
each step, against an independent reference of the same equations
(tests/rig_reference.py: scipy's solve_ivp at rtol 1e-12 with events for the seat, the
stroke's stop and each plate's stick and slip); and in the limit of a rigid seat and no
friction, against the linear quarter car it carries (paper 1's Zs/Zr)."""

import json
import subprocess
import time

import numpy as np
import pytest

import drive
import nonlinear_reference
import rig_reference
from conftest import FMU_DIR, SUSPENSION

FMU = str(FMU_DIR / "Rig.fmu")
OUTPUTS = ["z_body", "z_wheel", "z_plate", "pressure", "pressure_rod", "seated"]


def valve(grid, width, period):
    """Table 1's square wave, open for the first `width` % of each period, sampled at the
    start of each step (edges on the grid)."""
    phase = np.round(grid / 1e-3).astype(int) % round(period / 1e-3)
    return (phase < round(width / 100 * period / 1e-3)).astype(float)


def compare(params, grid, command, tolerance=1e-8):
    ours = drive.run_held(FMU, params, grid, {"valve": command}, OUTPUTS)
    started = time.perf_counter()
    rig = rig_reference.Rig(**params)
    states, switches = nonlinear_reference.simulate(rig, grid, command, y0=rig.rest())
    print(f"reference: {len(switches)} switches in {time.perf_counter() - started:.1f} s")
    for name, column in [("z_body", 0), ("z_wheel", 2), ("z_plate", 4), ("pressure", 6), ("pressure_rod", 7)]:
        peak = np.max(np.abs(states[:, column]))
        error = np.max(np.abs(ours[name] - states[:, column]))
        print(f"{name}: peak {peak:.4g}, worst difference {error / peak:.2e} of it")
        assert peak > 0, name
        assert error <= tolerance * peak, (name, error / peak)
    return ours, switches


def test_table_1_experiment_a_with_friction_equals_the_reference():
    grid = np.arange(0, 2001) * 1e-3
    ours, switches = compare({"Ms": 4.79}, grid, valve(grid, 50, 1.0))
    # The stack left its seat and came back twice, and the bearings stuck and slipped.
    assert np.sum(np.diff(ours["seated"]) != 0) >= 4
    assert len(switches) > 10


def test_a_long_pulse_into_a_short_stroke_without_friction_equals_the_reference():
    """The stroke's stop, and the two flow-control valves set apart (the plate returns
    three times as fast as it rises)."""
    grid = np.arange(0, 1201) * 1e-3
    params = {"stroke": 0.004, "F_plate": 0.0, "F_wheel": 0.0, "F_body": 0.0, "B_down": 1000.0}
    ours, _ = compare(params, grid, valve(grid, 75, 1.0))
    assert np.max(ours["z_plate"]) > 0.004, "the plate reaches its stroke's stop"


def test_the_body_on_a_rigid_seat_is_paper_1s_quarter_car_on_plate_1():
    """Seated and without friction the rig is linear: plate 1 moves the stack below it as
    a road moves the quarter car, so z_body / z_plate is paper 1's Zs/Zr with Ks + K_gas
    for Ks, whatever drives plate 1."""
    params = {"Ms": 4.59, "Ks": 700.0, "K_gas": 150.0, "Bs": 20.0, "Kt": 5000.0, "K_seat": 1e4, "B_up": 30.0}
    run = subprocess.run([str(SUSPENSION), "analyze", "--model", "Rig", "--json",
                          *[a for k, v in params.items() for a in ("--param", f"{k}={v}")]],
                         capture_output=True, text=True, check=True)
    rig = json.loads(run.stdout)
    a, c = (np.array(rig[k], dtype=float) for k in ("A", "C"))
    states, out = rig["states"], {name: i for i, name in enumerate(rig["outputs"])}
    # The stack's states (body, wheel) and the column through which plate 1 drives them.
    stack = [states.index(n) for n in ("zs", "vs", "zu", "vu")]
    plate = states.index("zp")
    assert not np.any(a[np.ix_(stack, [i for i in range(len(states)) if i not in stack + [plate]])])
    s = 2j * np.pi * np.logspace(-1, 2, 60)
    block, drive_column = a[np.ix_(stack, stack)], a[stack, plate]
    ratio = np.array([c[out["z_body"], stack] @ np.linalg.solve(x * np.eye(4) - block, drive_column) for x in s])
    ms, mu, ks, bs, kt = 4.59, 1.48, 700.0 + 150.0, 20.0, 5000.0
    paper = kt * (bs * s + ks) / (ms * mu * s ** 4 + (ms + mu) * bs * s ** 3 + (kt * ms + (ms + mu) * ks) * s ** 2
                                  + kt * bs * s + kt * ks)
    assert np.max(np.abs(ratio - paper) / np.abs(paper)) < 1e-11
    # The modes of the body and the wheel are the quarter car's on a plate that cannot
    # move (a seat ten thousand times stiffer than Kt): the same to the seat's compliance.
    stiff_seat = dict(params, K_seat=1e10)
    stiff = subprocess.run([str(SUSPENSION), "analyze", "--model", "Rig", "--json",
                            *[a for k, v in stiff_seat.items() for a in ("--param", f"{k}={v}")]],
                           capture_output=True, text=True, check=True)
    quarter = subprocess.run([str(SUSPENSION), "analyze", "--model", "QuarterCar", "--json", "--param", "Ms=4.59",
                              "--param", "Mu=1.48", "--param", "Ks=850", "--param", "Bs=20", "--param", "Kt=5000"],
                             capture_output=True, text=True, check=True)
    lowest = lambda run: sorted(m["natural_frequency_hz"] for m in json.loads(run.stdout)["modes"])[:2]
    assert np.allclose(lowest(stiff), lowest(quarter), rtol=1e-6, atol=0), (lowest(stiff), lowest(quarter))


@pytest.mark.parametrize("name, value", [("Ms", -4.29), ("Kt", 0.0), ("bore", 0.0), ("pneumatic_lag", 0.0),
                                         ("F_body", -0.5), ("stroke", 0.0)])
def test_bad_parameters_are_refused_by_name(name, value):
    message = drive.refusal(FMU, {name: value})
    assert name in message, message



def seed2(*args, env=None):
    from conftest import ROOT

    return subprocess.run([str(ROOT / "scripts" / "seed2-experiments"), *args], capture_output=True, text=True,
                          timeout=300, env=env)


def test_seed2_experiments_judge_paper_2_on_the_rig_from_the_runs_they_write(tmp_path):
    run = seed2("--out", str(tmp_path))
    assert run.returncode == 0, run.stderr
    assert len(list(tmp_path.glob("*.csv"))) == 12
    pngs = sorted(tmp_path.glob("*.png"))
    assert len(pngs) == 4 and all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in pngs)
    # Experiment D opens the valve for 25 % of each 2 s.
    d = np.genfromtxt(tmp_path / "experiment_D_Ms_4.79.csv", delimiter=",", names=True)
    assert abs(np.mean(d["valve"][:-1]) - 0.25) < 1e-9
    # Each printed row is its CSV's figures, and each observation is judged on them.
    rows = {tuple(line.split()[:2]): [float(v) for v in line.split()[2:]]
            for line in run.stdout.splitlines() if line[:1] in "ABCD" and len(line.split()) == 9}
    assert len(rows) == 12
    peaks = {}
    for (experiment, ms), figures in rows.items():
        r = np.genfromtxt(tmp_path / f"experiment_{experiment}_Ms_{ms}.csv", delimiter=",", names=True)
        assert abs(figures[0] - 1e3 * r["z_body"].max()) < 1e-3
        assert abs(figures[1] + 1e3 * r["z_body"].min()) < 1e-3
        assert abs(figures[6] - 1e3 * np.sum(np.abs(np.diff(r["linear_zs"])))) < 1e-2
        peaks.setdefault(experiment, []).append(figures[0])
    verdicts = [line for line in run.stdout.splitlines() if "reproduced: " in line]
    assert len(verdicts) == 5
    falls = all(p[0] > p[1] > p[2] for p in peaks.values())
    peak_line = next(line for line in verdicts if "peak magnitude decreases" in line)
    assert peak_line.startswith("reproduced") == falls
    # The rig as built gives what the prescribed road could not: peaks fall with mass.
    assert falls


def test_seed2_experiments_judge_again_for_a_rig_of_the_users(tmp_path):
    """Without friction the body returns to its start: the observation is judged not
    reproduced, and the linear twin moves the same."""
    run = seed2("--param", "F_body=0", "--param", "F_wheel=0", "--param", "F_plate=0", "--out", str(tmp_path))
    assert run.returncode == 0, run.stderr
    line = next(line for line in run.stdout.splitlines() if "the body does not fully return" in line)
    assert line.startswith("NOT reproduced"), line


@pytest.mark.parametrize("args, says", [
    (["--param", "Ms=5"], "--param Ms: Table 1 sets Ms"),
    (["--param", "nothing=1"], "Rig has no parameter"),
    (["--param", "F_body=-1"], "F_body"),
    (["--param", "bore"], "expected NAME=VALUE"),
])
def test_seed2_experiments_refuse_bad_arguments_in_one_line_before_any_run(tmp_path, args, says):
    run = seed2(*args, "--out", str(tmp_path / "out"))
    assert run.returncode == 2
    assert run.stderr.startswith("seed2-experiments: ") and says in run.stderr, run.stderr
    assert len(run.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_seed2_experiments_without_fmus_say_so_in_one_line(tmp_path):
    import os

    env = dict(os.environ, SUSPENSION_FMU_DIR=str(tmp_path / "nothing"))
    run = seed2("--out", str(tmp_path / "out"), env=env)
    assert run.returncode == 2
    assert run.stderr.startswith("seed2-experiments: ") and "is missing: run scripts/build-fmu" in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_a_native_run_with_the_valve_held_is_the_fmu_through_fmpy_bit_for_bit():
    import suspension_fmu as sf

    grid = np.arange(0, 1501) * 1e-3
    command = valve(grid, 25, 1.0)
    ours = drive.run_held(FMU, {"Ms": 4.79}, grid, {"valve": command}, OUTPUTS)
    native = sf.simulate("Rig", {"Ms": 4.79}, t=grid, inputs={"valve": command}, held=["valve"], outputs=OUTPUTS)
    for name in OUTPUTS:
        assert np.array_equal(native[name].to_numpy(), ours[name]), name
    # Linear in between, the valve would open a step early on its way up.
    ramped = sf.simulate("Rig", {"Ms": 4.79}, t=grid, inputs={"valve": command}, outputs=["pressure"])
    assert not np.array_equal(ramped["pressure"].to_numpy(), ours["pressure"])
    with pytest.raises(sf.SuspensionError, match="not among the sampled inputs") as refused:
        sf.simulate("Rig", {}, t=grid, held=["valve"])
    assert refused.value.parameter == "valve"
