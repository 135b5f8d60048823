"""Issue 30: the design explorer (target/explorer/, built by scripts/explorer) in a
real browser: Debian's chromium, headless, driven by Playwright, the page opened from
the file system. It loads without console errors; moving a slider changes the plotted
response; the modes and the random-road RMS it shows equal `suspension analyze --json`
for the same parameters; bad input shows the core's message beside its field and
plots nothing from it; the rig's Table 1 runs. The redraw time is measured and printed,
not asserted. Screenshots go to target/explorer-screenshots/."""

import json
import math
import os
import pathlib
import shutil
import statistics
import subprocess

import pytest

from conftest import ROOT, SUSPENSION

PAGE = ROOT / "target" / "explorer" / "index.html"
SHOTS = ROOT / "target" / "explorer-screenshots"
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
# Without the background-networking flags chromium tries Google's hosts at every start,
# which this machine's closed network refuses; a container's small /dev/shm and running
# as root need the first three.
FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def browser():
    if not PAGE.is_file():
        pytest.fail(f"{PAGE} is missing: run scripts/explorer (scripts/test does)")
    if not os.access(CHROMIUM, os.X_OK):
        pytest.fail("chromium is missing: apt-get install chromium (scripts/test does as root)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        yield browser
        browser.close()


@pytest.fixture
def page(browser):
    page = browser.new_page(viewport={"width": 1400, "height": 1100})
    problems = []
    page.on("console", lambda m: problems.append(f"console {m.type}: {m.text}") if m.type in ("error", "warning")
            else None)
    page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
    page.goto(PAGE.as_uri())
    page.wait_for_selector("body[data-ready=true]", timeout=30000)
    page.problems = problems
    yield page
    page.close()


def series(page, plot):
    return json.loads(page.get_attribute(f"#{plot}", "data-series"))


def set_field(page, name, value):
    page.fill(f"#field-{name}", str(value))
    page.dispatch_event(f"#field-{name}", "change")


def analyze(*args):
    run = subprocess.run([str(SUSPENSION), "analyze", *args, "--json"], capture_output=True, text=True, check=True)
    return json.loads(run.stdout)


def test_the_page_loads_without_console_errors_and_shows_every_result(page):
    assert page.problems == []
    for card in ("response-plot", "gain-plot"):
        assert all(len(s) > 10 for s in series(page, card)), card
    assert page.locator("#modes tbody tr").count() == 2
    assert page.locator("#rms tbody tr").count() > 5
    assert page.get_attribute("#carpet", "data-comfort")
    assert "paper 1: 250" in page.inner_text("#parameters")
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SHOTS / "quarter-car.png"), full_page=True)


def test_moving_a_slider_changes_the_plotted_response(page):
    before = series(page, "response-plot")
    page.fill("#slider-Ms", "800")  # the heavier end of Ms's slider
    page.dispatch_event("#slider-Ms", "input")
    after = series(page, "response-plot")
    assert float(page.input_value("#field-Ms")) > 250
    assert after != before
    assert page.problems == []


@pytest.mark.parametrize("model, chosen", [
    ("QuarterCar", {"Ms": 310.0, "Ks": 21000.0, "Bs": 1800.0, "Kt": 150000.0}),
    ("HalfCar", {"Ms": 1350.0, "Iyy": 2100.0, "Ks_f": 33000.0, "Bs_r": 3100.0, "Kt_r": 300000.0}),
])
def test_the_modes_and_rms_shown_equal_suspension_analyze(page, model, chosen):
    page.select_option("#model", model)
    for name, value in chosen.items():
        set_field(page, name, value)
    page.select_option("#class", "D")
    page.fill("#speed", "25")
    page.dispatch_event("#speed", "change")
    args = [a for k, v in chosen.items() for a in ("--param", f"{k}={v}")]
    modes = analyze("--model", model, *args)["modes"]
    road = analyze("--model", model, *args, "--road", "iso:D", "--speed", "25")
    shown = page.eval_on_selector_all("#modes tbody tr", """rows => rows.map(r => ({
        name: r.dataset.mode,
        frequency: Number(r.querySelector('.frequency').dataset.value),
        damping: Number(r.querySelector('.damping').dataset.value)}))""")
    assert [m["name"] for m in shown] == [m["name"] for m in modes]
    for got, want in zip(shown, modes):
        assert abs(got["frequency"] - want["natural_frequency_hz"]) <= 1e-12 * want["natural_frequency_hz"]
        assert abs(got["damping"] - want["damping_ratio"]) <= 1e-12 * want["damping_ratio"]
    rms = dict(page.eval_on_selector_all("#rms tbody tr", "rows => rows.map(r => [r.dataset.key, "
                                         "Number(r.cells[1].dataset.value)])"))
    assert abs(rms.pop("comfort") - road["comfort"]["rms"]) <= 1e-12 * road["comfort"]["rms"]
    assert sorted(rms) == sorted(road["rms"]) and len(rms) > 5
    for name, value in rms.items():
        assert abs(value - road["rms"][name]) <= 1e-12 * abs(road["rms"][name]), name
    assert page.problems == []


@pytest.mark.parametrize("name, value, says", [("Ms", -250, "Ms = -250 is not physical"),
                                               ("Ks", 0, "Ks = 0 is not physical"),
                                               ("Kt", "", "is not a number")])
def test_bad_input_shows_its_message_beside_the_field_and_plots_nothing_from_it(page, name, value, says):
    before = series(page, "response-plot")
    set_field(page, name, value)
    message = page.inner_text(f"#error-{name}")
    assert says in message, message
    assert series(page, "response-plot") == before
    for plot in ("response-plot", "gain-plot"):
        assert all(v is not None and math.isfinite(v) for s in series(page, plot) for v in s), plot
    assert page.problems == []


def test_the_rig_runs_table_1_and_its_peaks_fall_with_mass(page):
    page.select_option("#model", "Rig")
    page.select_option("#experiment", "A")
    peaks = page.eval_on_selector_all("#table1 tbody tr", "rows => rows.map(r => Number(r.cells[1].dataset.value))")
    assert len(peaks) == 3 and peaks[0] > peaks[1] > peaks[2], peaks
    assert "paper 2" in page.inner_text("#parameters")
    assert page.problems == []
    page.screenshot(path=str(SHOTS / "rig.png"), full_page=True)


def test_the_half_car_shows_every_result_and_its_front_carpet(page):
    page.select_option("#model", "HalfCar")
    assert page.locator("#modes tbody tr").count() == 4
    assert "half to twice Ks_f and Bs_f" in page.inner_text("#carpet-note")
    assert all(len(s) > 10 for s in series(page, "response-plot"))
    assert page.inner_text("#error") == "" and page.problems == []


def test_redraw_time_after_an_edit(page):
    """Printed, not asserted: the issue asks for an edit to redraw within 100 ms."""
    figures = {}
    for model, name in (("QuarterCar", "Bs"), ("HalfCar", "Bs_f"), ("Rig", "Bs")):
        page.select_option("#model", model)
        times = []
        for k in range(12):
            page.fill(f"#slider-{name}", str(300 + 40 * k))
            page.dispatch_event(f"#slider-{name}", "input")
            times.append(float(page.get_attribute("#timing", "data-ms")))
        figures[model] = statistics.median(times[2:])
    print("redraw after an edit, median of 10 [ms]: " + ", ".join(f"{m} {t:.1f}" for m, t in figures.items()))
