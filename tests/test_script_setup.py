"""scripts/lib/venv.sh, the helper every Python script uses to create or update the
pinned .venv on first use: quiet when the environment matches requirements.txt, a
clear message and exit status 2 when it cannot install, nothing half-built left."""

import hashlib
import os
import subprocess
import sys

from conftest import ROOT

HELPER = ROOT / "scripts" / "lib" / "venv.sh"


def fake_root(tmp_path, stamp_matches=True):
    (tmp_path / "requirements.txt").write_text("numpy\n")
    venv = tmp_path / ".venv" / "bin"
    venv.mkdir(parents=True)
    (venv / "python").symlink_to(sys.executable)
    digest = hashlib.sha256((tmp_path / "requirements.txt").read_bytes()).hexdigest()
    (tmp_path / ".venv" / ".requirements.sha256").write_text(digest if stamp_matches else "old\n")
    return tmp_path


def ensure(root, python=None):
    env = dict(os.environ)
    if python:
        env["PYTHON"] = python
    script = f'root="{root}"; source "{HELPER}"; ensure_venv; echo "$VENV_PYTHON"'
    return subprocess.run(["bash", "-c", script], capture_output=True, text=True, env=env, timeout=60)


def test_a_matching_environment_is_used_quietly(tmp_path):
    root = fake_root(tmp_path)
    run = ensure(root)
    assert run.returncode == 0 and run.stderr == ""
    assert run.stdout.strip() == str(root / ".venv" / "bin" / "python")


def test_a_missing_python_is_reported_and_the_old_environment_kept(tmp_path):
    root = fake_root(tmp_path, stamp_matches=False)
    run = ensure(root, python="/nonexistent/python3")
    assert run.returncode == 2
    assert "is not installed" in run.stderr and len(run.stderr.strip().splitlines()) == 1
    assert (root / ".venv" / "bin" / "python").exists()


def test_a_failed_install_says_so_and_leaves_no_half_environment(tmp_path):
    root = fake_root(tmp_path, stamp_matches=False)
    broken = tmp_path / "broken-python"
    broken.write_text("#!/bin/sh\nmkdir -p \"$3/bin\"\nexit 1\n")  # `python -m venv DIR` fails
    broken.chmod(0o755)
    run = ensure(root, python=str(broken))
    assert run.returncode == 2
    assert "installing the pinned Python environment" in run.stderr
    assert "could not install .venv" in run.stderr
    assert not (root / ".venv").exists()


import pytest  # noqa: E402


SCRIPTS = sorted(p.name for p in (ROOT / "scripts").iterdir()
                 if p.is_file() and p.suffix == "" and os.access(p, os.X_OK))


def test_the_script_list_is_complete():
    assert {"build-fmu", "test", "cosim", "vehicle-cosim", "vehicle-convergence"} <= set(SCRIPTS)


def run_script(script, argument, cwd):
    """The script with one argument, from `cwd` (copy-fmi-headers with this Python)."""
    command = [str(ROOT / "scripts" / script), argument]
    if script == "copy-fmi-headers":
        command = [sys.executable] + command
    return subprocess.run(command, capture_output=True, text=True, timeout=60, cwd=cwd)


@pytest.mark.parametrize("script", SCRIPTS)
def test_every_script_explains_itself_without_working(script, tmp_path):
    run = run_script(script, "--help", tmp_path)
    assert run.returncode == 0, run.stderr
    assert "usage" in run.stdout.lower() or run.stdout.startswith("Mutation testing")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("script", SCRIPTS)
def test_every_script_refuses_an_unknown_option_in_one_line_before_working(script, tmp_path):
    run = run_script(script, "--no-such-option", tmp_path)
    assert run.returncode == 2, run.stderr
    assert len(run.stderr.strip().splitlines()) == 1 and run.stderr.startswith(f"{script}: "), run.stderr
    assert "Compiling" not in run.stderr and run.stdout == ""
    assert list(tmp_path.iterdir()) == []
