"""The Python examples of the README and docs/ run as written: the README's prints what
its comment says, and prints no warning; the others show a real response."""

import re
import runpy

import documents
import pytest
from conftest import FMU_DIR, QUARTER_CAR_FMU, ROOT, SSP_DIR


def example(needle):
    found = [code for _, code in documents.blocks("python") if needle in code]
    assert found, f"no Python example with {needle!r} in the README or docs/"
    return found[0]


def run(code, tmp_path, monkeypatch, capsys):
    """Run an example from the repository's root, as its page says, on the build the
    tests load (target/fmu, or the quick build's); what it printed."""
    script = tmp_path / "example.py"
    script.write_text(code.replace("target/fmu/", f"{FMU_DIR}/").replace("target/ssp/", f"{SSP_DIR}/"))
    monkeypatch.chdir(ROOT)
    runpy.run_path(str(script))
    return capsys.readouterr()


def test_readme_fmpy_example_prints_what_it_says_and_nothing_else(tmp_path, monkeypatch, capsys):
    readme = (ROOT / "README.md").read_text()
    code = re.findall(r"```python\n(.*?)```", readme, re.S)[0]
    promised = re.findall(r"^# prints: (.*)$", code, re.M)
    assert promised, "the README's example does not say what it prints"
    printed = run(code, tmp_path, monkeypatch, capsys)
    assert printed.out.strip().splitlines() == promised, printed.out
    assert "Warning" not in printed.out + printed.err
    low, high = map(float, re.findall(r"-?\d+\.\d+", promised[0]))
    assert low < -1.0 and high > 1.0  # a 4 cm bump shakes the body by more than 1 m/s2


def test_readme_full_car_example_runs(tmp_path, monkeypatch, capsys):
    printed = run(example("FullCar.fmu"), tmp_path, monkeypatch, capsys)
    pitch_min, roll_max = map(float, printed.out.split()[-2:])
    assert pitch_min < -1e-3  # nose up while the front is on the step and the rear is not
    assert roll_max < 1e-12   # equal left and right roads: no roll


def test_fmpy_plot_result_works_in_the_pinned_environment(monkeypatch):
    """fmpy's own plotting (fmpy.util.plot_result, `fmpy simulate --show-plot`) needs
    plotly, which the pinned environment carries; rendered here as JSON, not a window."""
    import fmpy
    import fmpy.util
    import plotly.graph_objects

    shown = []
    monkeypatch.setattr(plotly.graph_objects.Figure, "show", lambda figure, *a, **k: shown.append(figure))
    result = fmpy.simulate_fmu(str(QUARTER_CAR_FMU), stop_time=0.5)
    fmpy.util.plot_result(result, names=["zs"])
    assert len(shown) == 1 and "zs" in str(shown[0].to_dict())


def test_readme_ssp_example_runs(tmp_path, monkeypatch, capsys):
    printed = run(example("simulate_ssp"), tmp_path, monkeypatch, capsys)
    roll_max = float(printed.out.split()[-1])
    assert 1e-3 < roll_max < 1e-2  # a one-sided 5 cm bump rolls the body by a few mrad


@pytest.mark.slow
@pytest.mark.parametrize("needle", ["sf.sweep(", "groupby(\"design_id\")"])
def test_the_python_package_examples_run(needle, tmp_path, monkeypatch, capsys):
    """The README's ten lines and docs/python.md's campaign, in a folder of their own
    (they write campaign.parquet where they run)."""
    monkeypatch.chdir(tmp_path)
    runpy.run_path(str(_saved(example(needle), tmp_path)))
    printed = capsys.readouterr().out
    assert (tmp_path / "campaign.parquet").is_dir()
    assert "rms_acc_s_wk" in printed or "design_id" in printed, printed


def _saved(code, folder):
    script = folder / "example.py"
    script.write_text(code)
    return script
