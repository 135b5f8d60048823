"""The `suspension` command line and scripts/build-fmu as a new user meets them: every
subcommand has --help, unknown options are named, --version, a repeated option is
refused, --bode - writes the CSV to standard output."""

import subprocess

import pytest

from conftest import ROOT, SUSPENSION



def run(*args):
    return subprocess.run([str(SUSPENSION), *args], capture_output=True, text=True)


@pytest.mark.parametrize("command", ["pack", "analyze", "describe", "variables"])
def test_every_subcommand_has_help(command, tmp_path):
    result = subprocess.run([str(SUSPENSION), command, "--help"], capture_output=True, text=True, cwd=tmp_path)
    assert result.returncode == 0 and result.stderr == ""
    assert result.stdout.startswith(f"usage: suspension {command}")
    assert list(tmp_path.iterdir()) == []  # help does no work


def test_version():
    result = run("--version")
    assert result.returncode == 0 and result.stdout.strip().startswith("suspension 0.")


@pytest.mark.parametrize("args,message", [
    (["analyze", "--frob"], 'unknown argument "--frob"'),
    (["analyze", "extra"], 'unknown argument "extra"'),
    (["analyze", "--param", "Ms=300", "--param", "Ms=310"], "--param Ms is given twice"),
    (["analyze", "--points", "5", "--points", "6", "--bode", "x.csv"], "--points is given 2 times"),
    (["analyze", "--bode", "-", "--json"], "both write to standard output"),
])
def test_bad_options_say_what_is_wrong(args, message, tmp_path):
    result = subprocess.run([str(SUSPENSION), *args], capture_output=True, text=True, cwd=tmp_path)
    assert result.returncode == 2 and result.stdout == ""
    assert message in result.stderr and len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("command", ["analyze", "sweep"])
def test_an_unknown_option_is_answered_with_every_option_the_help_names(command):
    import re

    documented = set(re.findall(r"--[a-z][a-z-]*", run(command, "--help").stdout)) - {"--help"}
    hint = run(command, "--parm").stderr
    assert documented and "--road" in documented, documented
    missing = sorted(option for option in documented if option not in hint)
    assert not missing, (missing, hint)


def test_bode_to_standard_output():
    result = run("analyze", "--model", "HalfCar", "--bode", "-", "--points", "5")
    assert result.returncode == 0
    lines = result.stdout.strip().splitlines()
    assert lines[0].startswith("frequency_hz,") and len(lines) == 6
    assert all(len(line.split(",")) == len(lines[0].split(",")) for line in lines)


def test_build_fmu_help_does_not_build():
    result = subprocess.run([str(ROOT / "scripts" / "build-fmu"), "--help"], capture_output=True, text=True,
                            timeout=10)
    assert result.returncode == 0 and result.stdout.startswith("usage: scripts/build-fmu")
    assert "Compiling" not in result.stderr and "Finished" not in result.stderr
