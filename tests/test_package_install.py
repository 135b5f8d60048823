"""The package as a user gets it: `pip install` of this repository into a fresh virtual
environment, imported from outside the source tree; its FMUs validated by fmpy; its
`suspension-campaign` command."""

import os
import pathlib
import subprocess
import sys

import pytest

from conftest import BUILD, ROOT

VENV_BIN = ROOT / ".venv" / "bin"


@pytest.fixture(scope="module")
def fresh_venv(tmp_path_factory):
    venv = tmp_path_factory.mktemp("fresh") / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["SUSPENSION_WHEEL_PROFILE"] = BUILD
    # The dependencies at the versions the project pins; the build backend from PyPI.
    install = subprocess.run([str(venv / "bin" / "pip"), "install", "--quiet", "-c", str(ROOT / "requirements.txt"),
                              str(ROOT)], env=env, capture_output=True, text=True)
    assert install.returncode == 0, install.stderr[-3000:]
    return venv, env


def run_in(venv, env, code, cwd):
    return subprocess.run([str(venv / "bin" / "python"), "-c", code], env=env, cwd=cwd,
                          capture_output=True, text=True, check=True).stdout


@pytest.mark.slow
def test_pip_install_into_a_fresh_venv_imports_outside_the_tree_and_its_fmus_validate(fresh_venv, tmp_path):
    venv, env = fresh_venv
    lines = run_in(venv, env, """
import numpy as np, suspension_fmu as sf
print(sf.__file__)
print(sf.fmu_path("QuarterCar"))
print(sf.fmu_path("FullCar", fmi_version=3))
run = sf.simulate("QuarterCar", {"Ms": 300.0}, t=np.arange(0, 1.0, 1e-3), road="iso:C")
print(len(run), run.columns[0])
""", cwd=tmp_path).splitlines()
    site = venv / "lib"
    assert pathlib.Path(lines[0]).is_relative_to(site), lines[0]
    assert not pathlib.Path(lines[0]).is_relative_to(ROOT / "python")  # not the source tree
    assert lines[3] == "1000 time"
    for fmu in lines[1:3]:
        assert pathlib.Path(fmu).is_relative_to(site)
        check = subprocess.run([str(VENV_BIN / "fmpy"), "validate", fmu], capture_output=True, text=True)
        assert check.returncode == 0, check.stdout + check.stderr
        assert "problem" not in check.stdout.lower() or "no problems" in check.stdout.lower(), check.stdout


@pytest.mark.slow
def test_the_campaign_command_runs_and_refuses_bad_input_in_one_line(fresh_venv, tmp_path, script_tmpdir):
    venv, env = fresh_venv
    env = dict(env, TMPDIR=str(script_tmpdir))
    command = str(venv / "bin" / "suspension-campaign")
    designs = tmp_path / "designs.csv"
    designs.write_text("Bs,tire_lift_off\n800,1\n1500,1\n3000,1\n")
    good = subprocess.run([command, str(designs), "--road", "iso:D:1", "--duration", "0.5", "--out",
                           str(tmp_path / "out"), "--designs-per-task", "1"], env=env, capture_output=True, text=True)
    assert good.returncode == 0, good.stderr
    assert "3 runs (0 failed)" in good.stdout
    assert len(list((tmp_path / "out" / "road=0").glob("task-*.parquet"))) == 3
    bad = tmp_path / "bad.csv"
    bad.write_text("Bs,Ms\n800,300\n1500,-2\n")
    for args, words in [
        ([str(bad), "--road", "iso:D", "--duration", "0.5", "--out", str(tmp_path / "o1")], "design 1 (row 1)"),
        ([str(designs), "--road", "iso:Z", "--duration", "0.5", "--out", str(tmp_path / "o2")], "A to H"),
        ([str(tmp_path / "missing.csv"), "--road", "iso:D", "--duration", "1", "--out", str(tmp_path / "o3")],
         "no such file"),
        ([str(designs), "--road", "iso:D", "--out", str(tmp_path / "o4")], "--duration"),
    ]:
        refused = subprocess.run([command, *args], env=env, capture_output=True, text=True)
        assert refused.returncode == 2, refused
        assert len(refused.stderr.strip().splitlines()) == 1 and words in refused.stderr, refused.stderr
        assert not pathlib.Path(args[-1]).exists()
    assert list(script_tmpdir.iterdir()) == []


@pytest.mark.slow
def test_the_campaign_benchmark_prints_its_figures_and_refuses_bad_arguments(script_tmpdir):
    script = ROOT / "scripts" / "bench-campaign"
    env = dict(os.environ, TMPDIR=str(script_tmpdir))
    run = subprocess.run([str(script), "--designs", "10", "--duration", "0.05"], env=env, capture_output=True,
                         text=True, timeout=900)
    assert run.returncode == 0, run.stderr[-2000:]
    assert "bit-identical to the native runs" in run.stdout and "bit-identical to serial" in run.stdout
    assert "overhead" in run.stdout and "designs/s" in run.stdout
    refused = subprocess.run([str(script), "--designs", "3"], env=env, capture_output=True, text=True, timeout=900)
    assert refused.returncode == 2 and refused.stderr.strip().splitlines()[-1].startswith("bench-campaign:")
    assert list(script_tmpdir.iterdir()) == []
