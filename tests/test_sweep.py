"""Issue 14, part 4: `suspension sweep` and `scripts/plot-sweep`. Every row against a
single `suspension analyze --road` run of the same design; the grid's order; bad
arguments refused by name before the work, with nothing written; the carpet plot."""

import csv
import json
import subprocess

import numpy as np
import pytest

from conftest import ROOT, SUSPENSION



def sweep(*args, out=None):
    command = [str(SUSPENSION), "sweep", *args] + (["--out", str(out)] if out else [])
    return subprocess.run(command, capture_output=True, text=True)


def rows(text):
    reader = csv.reader(text.splitlines())
    header = next(reader)
    return header, [[float(v) for v in row] for row in reader]


def analyze(model, params, road="C", speed=20):
    args = [str(SUSPENSION), "analyze", "--model", model, "--road", f"iso:{road}", "--speed", str(speed),
            "--json"] + [a for k, v in params.items() for a in ("--param", f"{k}={v!r}")]
    result = subprocess.run(args, capture_output=True, text=True, check=True)
    return json.loads(result.stdout)["rms"]


@pytest.mark.slow
@pytest.mark.parametrize("model,grids,fixed", [
    ("QuarterCar", ["Ks=10000:40000:3", "Bs=500:5000:4"], {"Mu": 40.0}),
    ("HalfCar", ["Bs_r=2000:3600:2", "a=1.1:1.3:2"], {}),
])
def test_every_row_equals_a_single_analyze_run(model, grids, fixed):
    args = ["--model", model, "--road", "iso:C", "--speed", "20"]
    for g in grids:
        args += ["--grid", g]
    for k, v in fixed.items():
        args += ["--param", f"{k}={v}"]
    result = sweep(*args)
    assert result.returncode == 0, result.stderr
    header, table = rows(result.stdout)
    names = [g.split("=")[0] for g in grids]
    assert header[:len(names)] == names
    figures = header[len(names):]
    assert figures[0] in ("rms_acc_s_wk", "rms_acc_seat_wk")
    assert any(f.startswith("rms_tire_force") for f in figures)
    assert any(f.startswith("rms_susp_defl") for f in figures)
    counts = [int(g.rsplit(":", 1)[1]) for g in grids]
    assert len(table) == np.prod(counts)
    # The first grid varies slowest.
    first = [row[0] for row in table]
    assert first == sorted(first)
    for row in table:
        params = dict(fixed, **dict(zip(names, row)))
        single = analyze(model, params)
        for name, value in zip(figures, row[len(names):]):
            assert value == pytest.approx(single[name[len("rms_"):]], rel=1e-9), (params, name)


@pytest.mark.parametrize("args,message", [
    (["--grid", "Kz=1:2:3"], "not a real parameter"),
    (["--grid", "Ks=1:2"], "NAME=LO:HI:COUNT"),
    (["--grid", "Ks=1:2:0"], "COUNT"),
    (["--grid", "Ks=1:2:2.5"], "COUNT"),
    (["--grid", "Ks=1:nan:2"], "not a finite number"),
    (["--grid", "Ks=1e4:2e4:2", "--grid", "Ks=1e4:2e4:2"], "twice"),
    (["--grid", "Ks=1e4:2e4:2", "--param", "Ks=3e4"], "both swept"),
    (["--grid", "Ks=1e4:2e4:4000", "--grid", "Bs=1:2:4000"], "more than"),
    (["--grid", "Ks=-1e4:2e4:3"], "Ks"),
    ([], "--grid"),
    (["--grid", "Ks=1e4:2e4:2", "--json"], "unknown argument"),
])
def test_bad_arguments_are_refused_before_the_work(tmp_path, args, message):
    out = tmp_path / "sweep.csv"
    result = sweep(*args, "--road", "iso:C", "--speed", "20", out=out)
    assert result.returncode != 0
    assert message in result.stderr and len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert not out.exists()


def test_a_sweep_needs_a_road(tmp_path):
    result = sweep("--grid", "Ks=1e4:2e4:2")
    assert result.returncode != 0 and "--road" in result.stderr


@pytest.mark.slow
def test_the_carpet_plot(tmp_path):
    out, png = tmp_path / "sweep.csv", tmp_path / "carpet.png"
    result = sweep("--grid", "Ks=10000:40000:7", "--grid", "Bs=500:5000:9", "--road", "iso:C", "--speed", "20",
                   out=out)
    assert result.returncode == 0, result.stderr
    assert "designs/s" in result.stderr
    plot = subprocess.run([str(ROOT / "scripts" / "plot-sweep"), str(out), str(png)], capture_output=True, text=True)
    assert plot.returncode == 0, plot.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # Not a sweep's CSV: one line on stderr.
    bad = tmp_path / "bad.csv"
    bad.write_text("a,b\n1,2\n3,4\n")
    refused = subprocess.run([str(ROOT / "scripts" / "plot-sweep"), str(bad), str(png)], capture_output=True,
                             text=True)
    assert refused.returncode != 0 and "plot-sweep:" in refused.stderr
    assert len(refused.stderr.strip().splitlines()) == 1
