"""Issue 4: the C robustness program (tests/c/robustness.c) against the built library:
the hostile-input catalogue, instantiate/free cycles, threads against a serial run,
10,000 live instances (1,000 with the effects on); the catalogue and 16 cycles again
under valgrind memcheck."""

import os
import re
import shutil
import subprocess

import pytest

import fmpy

import manifest
from conftest import FMU_DIR, HEADERS, LIBRARY, ROOT

SOURCE = ROOT / "tests" / "c" / "robustness.c"


# Each model folder's checks.toml says which of its variables the catalogue breaks
# ([robustness]) and how it switches the effects on ([robustness.effects]).
LAYOUT = manifest.with_checks("robustness")
EFFECTS = [m for m in LAYOUT if manifest.checks(m, "robustness").get("effects")]


def test_every_linear_plant_is_in_the_catalogue():
    """A new plant declares what the catalogue breaks in its folder's checks.toml."""
    missing = sorted(set(manifest.models(linear=True)) - set(LAYOUT))
    assert not missing, f"no [robustness] in the checks.toml of {missing}"


def setup_of(model):
    """ROBUSTNESS_SETUP for the model with its effects on."""
    description = fmpy.read_model_description(str(FMU_DIR / f"{model}.fmu"))
    variables = {v.name: v for v in description.modelVariables}
    return ",".join(f"{'b' if variables[n].type == 'Boolean' else 'r'}:{variables[n].valueReference}={float(v)!r}"
                    for n, v in manifest.checks(model, "robustness")["effects"].items())


@pytest.fixture(scope="module")
def executable(tmp_path_factory):
    if not (HEADERS / "fmi2Functions.h").is_file():
        pytest.fail(f"{HEADERS} has no FMI headers: run scripts/copy-fmi-headers (scripts/test does)")
    exe = tmp_path_factory.mktemp("c") / "robustness"
    subprocess.run(["gcc", "-std=c11", "-D_GNU_SOURCE", "-Wall", "-Wextra", "-Werror", "-pthread", "-g",
                    f"-I{HEADERS}", str(SOURCE), "-o", str(exe), "-ldl", "-lm"], check=True)
    return exe


def layout_of(model):
    """The model's GUID and its ROBUSTNESS_LAYOUT for tests/c/robustness.c."""
    description = fmpy.read_model_description(str(FMU_DIR / f"{model}.fmu"))
    vr = {v.name: v.valueReference for v in description.modelVariables}
    wanted = manifest.checks(model, "robustness")
    ms, kt, bs, zr, second, first, last = (vr[wanted[k]] for k in (
        "mass", "stiffness", "damping", "road", "second_input", "first_output", "last_output"))
    zero_a, zero_b = (vr[n] for n in wanted["refused_at_zero"])
    negative = vr[wanted["refused_at_minus_two"]]
    nx = sum(1 for v in description.modelVariables if v.derivative is not None)
    mass_fixed = next(v for v in description.modelVariables if v.name == wanted["mass"]).variability == "fixed"
    layout = (f"{ms},{kt},{bs},{zr},{second},{first},{last - first + 1},{len(vr)},{zero_a},{zero_b},"
              f"{negative},{nx},{int(mass_fixed)},{int(description.modelExchange is not None)}")
    return description.guid, layout


@pytest.fixture(params=sorted(LAYOUT) + [f"{m}+effects" for m in sorted(EFFECTS)], scope="module")
def robustness(request, executable):
    model, _, effects = request.param.partition("+")
    guid, layout = layout_of(model)
    env = dict(os.environ, ROBUSTNESS_LAYOUT=layout)
    if effects:
        env["ROBUSTNESS_SETUP"] = setup_of(model)

    def run(*mode, valgrind=False):
        command = [str(executable), str(LIBRARY), guid, *map(str, mode)]
        if valgrind:
            command = ["valgrind", "--tool=memcheck", "--leak-check=full",
                       "--errors-for-leak-kinds=definite,indirect", "--error-exitcode=99"] + command
        return subprocess.run(command, capture_output=True, text=True, timeout=1200, env=env)

    return run


def summary(run):
    assert run.returncode == 0, run.stdout + run.stderr
    print(run.stdout.strip())
    return run.stdout


@pytest.mark.slow
def test_hostile_input_catalogue(robustness):
    out = summary(robustness("hostile"))
    cases, passed, failed = map(int, re.search(r"hostile: (\d+) cases, (\d+) passed, (\d+) failed", out).groups())
    assert failed == 0 and passed == cases and cases >= 150


@pytest.mark.slow
def test_instantiate_free_cycles(robustness):
    assert "cycles: 1000 instantiate/free cycles, 0 failed" in summary(robustness("cycles", 1000))


@pytest.mark.slow
def test_threads_match_a_serial_run(robustness):
    assert "threads: 8 threads, 8 bit-identical to the serial run, 0 failed" in summary(robustness("threads", 8))


@pytest.mark.slow
def test_thousands_of_live_instances(robustness, request):
    # With the effects on, each instance builds its own switched modes on the
    # catalogue's road (FullCar: 16 ms an instance): a thousand keep the check that
    # live instances share nothing, the linear plants keep the ten thousand.
    count = 1000 if "+effects" in request.node.callspec.id else 10000
    assert f"instances: {count} live instances, 20 steps each, 0 failed" in summary(robustness("instances", count))


def valgrind_or_skip():
    """The memcheck tests are the only ones that catch a leak: they fail when valgrind
    is missing, unless the user asked to skip them (SUSPENSION_SKIP_VALGRIND=1)."""
    if os.environ.get("SUSPENSION_SKIP_VALGRIND") == "1":
        pytest.skip("VALGRIND NOT RUN: SUSPENSION_SKIP_VALGRIND=1 was set")
    if shutil.which("valgrind") is None:
        pytest.fail("valgrind is not installed (scripts/test installs it from Debian; "
                    "set SUSPENSION_SKIP_VALGRIND=1 to skip the memcheck tests)")


def leak_report(run):
    assert run.returncode == 0, run.stderr[-3000:]
    report = {kind: int(n.replace(",", "")) for kind, n in
              re.findall(r"(definitely|indirectly) lost: ([\d,]+) bytes", run.stderr)}
    errors = int(re.search(r"ERROR SUMMARY: (\d+) errors", run.stderr).group(1))
    print(f"valgrind: {errors} errors, definitely lost {report.get('definitely', 0)} bytes, "
          f"indirectly lost {report.get('indirectly', 0)} bytes")
    return errors, report


# A cycle's variants repeat every four cycles (i % 4 steps, i % 2 frees the state), so
# 16 cycles under memcheck take each variant four times; a leak shows in the first.
@pytest.mark.slow
@pytest.mark.parametrize("mode", [("hostile",), ("cycles", 16)], ids=["hostile", "cycles"])
def test_valgrind_memcheck_is_clean(robustness, mode):
    valgrind_or_skip()
    errors, report = leak_report(robustness(*mode, valgrind=True))
    assert errors == 0
    assert report.get("definitely", 0) == 0 and report.get("indirectly", 0) == 0


@pytest.mark.slow
@pytest.mark.parametrize("model", sorted(EFFECTS))
def test_the_effects_setup_makes_the_catalogue_roads_switch(model):
    """The catalogue's road (robustness.c, road()) lifts the wheels off with the effects
    setup, so the +effects runs above exercise switching plants."""
    import numpy as np
    import drive

    road, contact = (manifest.checks(model, "lift_off")[k] for k in ("road", "contact"))
    grid = np.arange(0, 3001) * 1e-3
    k = np.arange(len(grid))
    out = drive.run_held(str(FMU_DIR / f"{model}.fmu"), manifest.checks(model, "robustness")["effects"], grid,
                         {road: 0.02 * np.sin(0.02 * k)}, [contact])
    flips = np.count_nonzero(np.diff(out[contact]))
    assert flips >= 2, flips  # at least one lift-off and one landing
