"""The README's fmpy example runs as written and shows a real response."""

import re
import runpy

from conftest import ROOT


def test_readme_fmpy_example_runs(tmp_path, monkeypatch, capsys):
    readme = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    assert blocks, "README has no Python example"
    script = tmp_path / "example.py"
    script.write_text(blocks[0])
    monkeypatch.chdir(ROOT)
    runpy.run_path(str(script))
    low, high = map(float, capsys.readouterr().out.split()[-2:])
    assert low < -1.0 and high > 1.0  # a 4 cm bump shakes the body by more than 1 m/s2


def test_readme_full_car_example_runs(tmp_path, monkeypatch, capsys):
    readme = (ROOT / "README.md").read_text()
    block = [b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if "FullCar.fmu" in b]
    assert block, "README has no FullCar example"
    script = tmp_path / "full_car.py"
    script.write_text(block[0])
    monkeypatch.chdir(ROOT)
    runpy.run_path(str(script))
    pitch_min, roll_max = map(float, capsys.readouterr().out.split()[-2:])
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
    result = fmpy.simulate_fmu(str(ROOT / "target" / "fmu" / "QuarterCar.fmu"), stop_time=0.5)
    fmpy.util.plot_result(result, names=["zs"])
    assert len(shown) == 1 and "zs" in str(shown[0].to_dict())


def test_readme_ssp_example_runs(tmp_path, monkeypatch, capsys):
    readme = (ROOT / "README.md").read_text()
    block = [b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if "simulate_ssp" in b]
    assert block, "README has no SSP example"
    script = tmp_path / "ssp.py"
    script.write_text(block[0])
    monkeypatch.chdir(ROOT)
    runpy.run_path(str(script))
    roll_max = float(capsys.readouterr().out.split()[-1])
    assert 1e-3 < roll_max < 1e-2  # a one-sided 5 cm bump rolls the body by a few mrad
