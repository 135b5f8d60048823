"""Issue 11, parts 4 and 5: target/ssp/Vehicle.ssp (VehicleRoad, four Corners, Body)
and FullCarOnRoad.ssp. The archives hold the built FMUs and a schema-valid SSD whose
bindings are FullCar's values; fmpy's own SSP master and libcosim run the file
unchanged and agree; scripts/vehicle-cosim's master converges to the whole FullCar
(Karb = 0) at order 1 with zero-order hold and order 2 with derivatives."""

import csv
import pathlib
import subprocess
import sys
import zipfile

import numpy as np
import pytest
import fmpy
from fmpy.ssp.ssd import read_ssd
from fmpy.ssp.simulation import simulate_ssp

from conftest import FMU_DIR, ROOT, SSP_DIR, with_tmpdir

sys.path.insert(0, str(ROOT / "scripts"))
from vehicle_cosim import fmpy_bindings, first_row, read_system, run_fmpy, run_libcosim  # noqa: E402
from vehicle_convergence import NO_ROLL_BARS, ROADS, body_motion, error  # noqa: E402

VEHICLE = SSP_DIR / "Vehicle.ssp"
WHOLE = SSP_DIR / "FullCarOnRoad.ssp"
VEHICLE_COSIM = ROOT / "scripts" / "vehicle-cosim"
CORNERS = {"fl": "_f", "fr": "_f", "rl": "_r", "rr": "_r"}


def descriptions():
    return {name: fmpy.read_model_description(str(FMU_DIR / f"{name}.fmu"))
            for name in ("VehicleRoad", "Corner", "Body", "FullCar")}


def test_archives_hold_a_valid_ssd_and_the_built_fmus():
    for ssp, fmus in ((VEHICLE, {"VehicleRoad", "Corner", "Body"}), (WHOLE, {"VehicleRoad", "FullCar"})):
        with zipfile.ZipFile(ssp) as archive:
            assert set(archive.namelist()) == {"SystemStructure.ssd"} | {f"resources/{m}.fmu" for m in fmus}
            for model in fmus:
                assert archive.read(f"resources/{model}.fmu") == (FMU_DIR / f"{model}.fmu").read_bytes()
        read_ssd(str(ssp), validate=True)  # fmpy checks it against the SSP 1.0 schema


def test_connections_run_from_outputs_to_inputs_and_feed_every_mount():
    models = descriptions()
    components, connections = read_system(VEHICLE)
    causality = {name: {v.name: v.causality for v in models[pathlib.Path(source).stem].modelVariables}
                 for name, (source, _) in components.items()}
    for source, output, target, input_ in connections:
        assert causality[source][output] == "output" and causality[target][input_] == "input"
    fed = {(target, input_) for _, _, target, input_ in connections}
    for corner in CORNERS:
        for input_ in ("zr", "z_mount", "v_mount"):
            assert (f"Corner_{corner}", input_) in fed
        assert ("Body", f"F_{corner}") in fed
    assert len(connections) == len(fed) == 16


def test_bindings_are_full_car_values():
    start = {v.name: float(v.start) for v in descriptions()["FullCar"].modelVariables if v.causality == "parameter" and v.type == "Real"}
    components, _ = read_system(VEHICLE)
    for corner, axle in CORNERS.items():
        values = components[f"Corner_{corner}"][1]
        assert values == {p: start[p + axle] for p in ("Mu", "Ks", "Bs", "Kt", "Bt")}
    body = components["Body"][1]
    assert body == {p: start[p] for p in ("Ms", "Ixx", "Iyy", "a", "b", "tw_f", "tw_r", "x_seat", "y_seat")}
    assert components["Road"][1]["wheelbase"] == start["a"] + start["b"]


def reference(road, step=1e-4, stop=1.5, karb=NO_ROLL_BARS):
    header, rows = run_fmpy(WHOLE, {"Road": ROADS[road], "FullCar": karb}, stop, step, derivatives=True,
                            every=round(1e-2 / step))
    return body_motion(header, rows, "FullCar")


def split(road, step, derivatives, stop=1.5):
    header, rows = run_fmpy(VEHICLE, {"Road": ROADS[road]}, stop, step, derivatives=derivatives,
                            every=round(1e-2 / step))
    return body_motion(header, rows, "Body")


@pytest.mark.slow
def test_fmpy_ssp_master_and_libcosim_run_the_file_unchanged_and_agree():
    bindings = fmpy_bindings(VEHICLE)
    fmpy_rows = simulate_ssp(str(VEHICLE), stop_time=1.5, step_size=1e-3, parameter_set=bindings)
    header, libcosim_rows = run_libcosim(VEHICLE, {}, 1.5, 1e-3, first_row(VEHICLE, {}, 1.5))
    # fmpy labels the values after each step with the step's start time.
    for name in ("Body.zs", "Body.pitch", "Body.roll", "Corner_rr.F_mount", "Road.zr_rl"):
        ours, theirs = libcosim_rows[1:, header.index(name)], fmpy_rows[name][:-1]
        peak = np.max(np.abs(ours))
        assert peak > 0 and np.max(np.abs(ours - theirs)) <= 1e-12 * peak, name
    whole = reference("bump")
    jacobi = np.column_stack([libcosim_rows[::10, header.index(f"Body.{v}")] for v in ("zs", "pitch", "roll")])
    print(f"libcosim (Jacobi, zero-order hold) at 1 ms against FullCar: {error(jacobi, whole):.3e}")
    assert error(jacobi, whole) < 0.05


@pytest.mark.slow
def test_libcosim_and_our_master_agree_on_the_whole_car():
    """FullCar has no feedthrough back to the road, so libcosim's Jacobi step and our
    master see the same inputs: the runs must agree."""
    first = first_row(WHOLE, {"Road": ROADS["iso-C"]}, 1.0)
    ours_header, ours = run_fmpy(WHOLE, {"Road": ROADS["iso-C"]}, 1.0, 1e-3)
    header, theirs = run_libcosim(WHOLE, {"Road": ROADS["iso-C"]}, 1.0, 1e-3, first)
    assert header == ours_header
    for name in ("FullCar.zs", "FullCar.roll", "FullCar.tire_force_rr"):
        j = header.index(name)
        peak = np.max(np.abs(ours[:, j]))
        assert peak > 0 and np.max(np.abs(ours[:, j] - theirs[:, j])) <= 1e-12 * peak, name


@pytest.mark.slow
@pytest.mark.parametrize("road", sorted(ROADS))
def test_split_vehicle_converges_to_full_car(road):
    whole = reference(road)
    zoh = [error(split(road, h, False), whole) for h in (2e-3, 1e-3)]
    der = [error(split(road, h, True), whole) for h in (2e-3, 1e-3)]
    zoh_order, der_order = np.log2(zoh[0] / zoh[1]), np.log2(der[0] / der[1])
    print(f"{road}: zero-order hold {zoh} (order {zoh_order:.2f}), derivatives {der} (order {der_order:.2f})")
    assert zoh[1] < 0.05 and 0.85 < zoh_order < 1.15
    assert der[1] < 1e-3 and 1.8 < der_order < 2.3
    # The comparison sees the anti-roll bars the split car does not have.
    assert error(split(road, 1e-3, True), reference(road, karb={})) > 10 * der[1]


@pytest.mark.parametrize("args,message", [
    (["--param", "Road.profile=9"], "vehicle-cosim: Road (VehicleRoad): profile: profile = 9 is not one of"),
    (["--param", "Corner_rl.Ks=-5", "--importer", "libcosim"], "vehicle-cosim: Corner_rl (Corner): Ks: Ks = -5"),
    (["--param", "Corner_fl.Ms=300"], 'Corner_fl (Corner) has no parameter "Ms"'),
    (["--param", "Wheel.Ks=1"], 'the system has no component "Wheel"'),
    (["--param", "Road.speed"], "expected COMPONENT.NAME=VALUE"),
    (["--param", "Road.profile=2.5"], '"2.5" is not an integer'),
    (["--param", "Body.Ms=1300", "--param", "Body.Ms=1400"], "--param Body.Ms is given twice"),
    (["--step", "0.3", "--stop", "1"], "--stop 1 is not a whole number of steps of 0.3 s"),
    (["--output-interval", "0.0015"], "--output-interval 0.0015 is not a whole number of steps"),
    (["--importer", "libcosim", "--derivatives"], "--derivatives needs --importer fmpy"),
    (["--ssp", "README.md"], "README.md is not a valid SSP archive"),
    (["--out", "/nonexistent/x.csv"], "the folder /nonexistent does not exist"),
])
def test_vehicle_cosim_refuses_bad_arguments_in_one_line(tmp_path, script_tmpdir, args, message):
    args = args if "--out" in args else args + ["--out", str(tmp_path / "x.csv")]
    run = subprocess.run([str(VEHICLE_COSIM), *args], capture_output=True, text=True, timeout=120, cwd=ROOT,
                         env=with_tmpdir(script_tmpdir))
    assert run.returncode == 2, run.stderr
    assert run.stderr.startswith("vehicle-cosim: ") and message in run.stderr, run.stderr
    assert len(run.stderr.strip().splitlines()) == 1, run.stderr
    assert list(tmp_path.iterdir()) == []
    assert list(script_tmpdir.iterdir()) == []


@pytest.mark.slow
def test_vehicle_cosim_writes_the_same_columns_with_both_importers(tmp_path, script_tmpdir):
    tables = {}
    for importer in ("fmpy", "libcosim"):
        out = tmp_path / f"{importer}.csv"
        run = subprocess.run([str(VEHICLE_COSIM), "--importer", importer, "--stop", "1", "--output-interval", "0.01",
                              "--param", "Road.profile=5", "--param", "Road.right_track=2", "--out", str(out)],
                             capture_output=True, text=True, timeout=300, env=with_tmpdir(script_tmpdir))
        assert run.returncode == 0, run.stderr
        tables[importer] = np.genfromtxt(out, delimiter=",", names=True)
    fmpy_rows, libcosim_rows = tables["fmpy"], tables["libcosim"]
    assert fmpy_rows.dtype.names == libcosim_rows.dtype.names and len(fmpy_rows) == 101
    assert np.allclose(fmpy_rows["time"], np.arange(101) * 0.01, rtol=0, atol=1e-12)
    # The override reached both: the same independent ISO tracks, left and right differing.
    for track in ("Roadzr_fl", "Roadzr_rr"):
        peak = np.max(np.abs(fmpy_rows[track]))
        assert peak > 0 and np.max(np.abs(fmpy_rows[track] - libcosim_rows[track])) < 1e-12 * peak
    assert not np.array_equal(fmpy_rows["Roadzr_fl"], fmpy_rows["Roadzr_fr"])
    # Different masters (libcosim feeds F_mount one step late), the same car.
    peak = np.max(np.abs(fmpy_rows["Bodyroll"]))
    assert np.max(np.abs(fmpy_rows["Bodyroll"] - libcosim_rows["Bodyroll"])) < 0.1 * peak
    assert list(script_tmpdir.iterdir()) == []


VEHICLE_CONVERGENCE = ROOT / "scripts" / "vehicle-convergence"


@pytest.mark.parametrize("args,message", [
    (["--steps", "1e-2"], "give at least two steps, largest first"),
    (["--steps", "1e-3,1e-2"], "give at least two steps, largest first"),
    (["--steps", "1e-2,3e-3"], "0.003 does not divide the 10 ms output interval"),
    (["--steps", "a,b"], "expected numbers separated by commas"),
    (["--reference-step", "-1"], "--reference-step must be a positive finite number"),
    (["--stop", "0.015"], "--stop 0.015 is not a whole number of 10 ms"),
])
def test_vehicle_convergence_refuses_bad_arguments_in_one_line(tmp_path, args, message):
    run = subprocess.run([str(VEHICLE_CONVERGENCE), *args, "--out", str(tmp_path / "out")],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and run.stderr.startswith("vehicle-convergence: "), run.stderr
    assert message in run.stderr and len(run.stderr.strip().splitlines()) == 1, run.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.slow
def test_vehicle_convergence_writes_its_table_csv_and_plot(tmp_path, script_tmpdir):
    run = subprocess.run([str(VEHICLE_CONVERGENCE), "--steps", "1e-2,5e-3", "--reference-step", "1e-3",
                          "--stop", "1", "--out", str(tmp_path)], capture_output=True, text=True, timeout=300,
                         env=with_tmpdir(script_tmpdir))
    assert run.returncode == 0, run.stderr
    assert "| step [s] | error, zero-order hold | order | error, with derivatives | order |" in run.stdout
    with open(tmp_path / "convergence.csv") as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["road", "coupling", "0.01", "0.005"] and len(rows) == 5
    for road, coupling, coarse, fine in rows[1:]:
        assert 0 < float(fine) < float(coarse), (road, coupling)
    assert (tmp_path / "convergence.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert list(script_tmpdir.iterdir()) == []
