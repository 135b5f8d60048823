"""Issue 15, part 3: scripts/control-cosim, the closed loop of a road, a plant and a
Controller per corner. The fmpy master and libcosim give the same run; every law is
homogeneous in the road's amplitude (the on/off conditions are signs, the clipped
skyhook a ratio), so on the same random phases class C is class B doubled, bit for bit
through the whole closed loop; arguments are checked before the work."""

import csv
import subprocess

import numpy as np
import pytest

from conftest import ROOT

SCRIPT = ROOT / "scripts" / "control-cosim"


def run(tmp_path, name, *args):
    out = tmp_path / f"{name}.csv"
    done = subprocess.run([str(SCRIPT), *args, "--out", str(out)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(v) for v in r] for r in rows[1:]])


@pytest.mark.slow
@pytest.mark.parametrize("model,law", [("QuarterCar", "add"), ("FullCar", "skyhook"), ("QuarterCar", "lqr")])
def test_fmpy_and_libcosim_give_the_same_closed_loop(tmp_path, model, law):
    common = ["--law", law, "--model", model, "--stop", "2", "--road-class", "D"]
    header, ours = run(tmp_path, "fmpy", *common)
    header_lc, theirs = run(tmp_path, "libcosim", *common, "--importer", "libcosim")
    assert header == header_lc and ours.shape == theirs.shape
    for j, name in enumerate(header):
        peak = max(np.max(np.abs(ours[:, j])), 1e-300)
        assert np.max(np.abs(ours[:, j] - theirs[:, j])) <= 1e-9 * peak, name
    # The loop is closed: a semi-active law moves the damper, an active one the force.
    column = header.index("Fa" if law == "lqr" else ("Bs_applied" if model == "QuarterCar" else "Bs_applied_fl"))
    assert np.count_nonzero(np.diff(ours[1:, column])) > 10


@pytest.mark.slow
@pytest.mark.parametrize("law", ["skyhook", "skyhook-continuous", "hybrid", "lqr"])
def test_every_law_scales_with_the_road(tmp_path, law):
    header, b = run(tmp_path, "b", "--law", law, "--stop", "3", "--road-class", "B")
    _, c = run(tmp_path, "c", "--law", law, "--stop", "3", "--road-class", "C")
    scaled = [j for j, n in enumerate(header) if not n.startswith(("time", "Bs_applied"))]
    assert np.array_equal(c[:, scaled], 2 * b[:, scaled])
    j = header.index("Bs_applied")
    assert np.array_equal(c[:, j], b[:, j])


@pytest.mark.parametrize("args,message", [
    (["--table", "--law", "skyhook"], "give either --law LAW (one run) or --table"),
    ([], "give either --law LAW (one run) or --table"),
    (["--law", "skyhook", "--plots", "x"], "--plots needs --table"),
    (["--law", "skyhook", "--speed", "-3"], "--speed -3 must be a positive finite number"),
    (["--law", "skyhook", "--sample-time", "0"], "--sample-time 0 must be a positive finite number"),
    (["--law", "skyhook", "--stop", "1", "--step", "0.3"], "is not a whole number of steps"),
])
def test_bad_arguments_are_refused_before_the_work(tmp_path, args, message):
    out = tmp_path / "never.csv"
    done = subprocess.run([str(SCRIPT), *args, "--out", str(out)], capture_output=True, text=True)
    assert done.returncode == 2 and message in done.stderr, done.stderr
    assert done.stderr.count("\n") == 1 and not out.exists()
