"""Issue 11, part 3: VehicleRoad.fmu. The rear wheels see the front track delayed by
wheelbase/speed (to 1e-12), the bump against its formula written again here, the left
track against Road.fmu, the right track's three choices, exact output derivatives,
and bad parameters refused by name."""

import numpy as np
import pytest
import fmpy
import fmpy.validation

import drive
from conftest import FMU_DIR

VEHICLE_ROAD = str(FMU_DIR / "VehicleRoad.fmu")
ROAD = str(FMU_DIR / "Road.fmu")
CORNERS = ("fl", "fr", "rl", "rr")
OUTPUTS = [f"zr_{c}" for c in CORNERS] + [f"zr_dot_{c}" for c in CORNERS]
STEP = 1e-3


def run(params, stop=2.0):
    return fmpy.simulate_fmu(VEHICLE_ROAD, stop_time=stop, output_interval=STEP, start_values=params,
                             output=OUTPUTS)


def test_vehicle_road_validates():
    assert fmpy.validation.validate_fmu(VEHICLE_ROAD) == []


@pytest.mark.parametrize("params", [
    {"profile": 2, "speed": 10.0, "wheelbase": 2.5, "bump_start": 0.2},
    {"profile": 5, "iso_class": 4, "iso_seed": 9, "speed": 20.0, "wheelbase": 2.8, "right_track": 2},
    # edges off the output grid: at a jump, t - delay rounded either way is a different side
    {"profile": 1, "speed": 12.5, "wheelbase": 2.5, "pulse_start": 0.1005},
], ids=["bump", "iso-independent", "pulse"])
def test_rear_track_is_the_front_track_wheelbase_over_speed_later(params):
    r = run(params)
    shift = round(params["wheelbase"] / params["speed"] / STEP)
    assert shift * STEP == pytest.approx(params["wheelbase"] / params["speed"], abs=1e-15)
    for front, rear in (("fl", "rl"), ("fr", "rr")):
        for signal in ("zr", "zr_dot"):
            f, b = r[f"{signal}_{front}"], r[f"{signal}_{rear}"]
            scale = np.max(np.abs(f))
            assert scale > 0
            assert np.max(np.abs(b[shift:] - f[:-shift])) < 1e-12 * max(scale, 1.0)
            assert np.any(b[:shift] != f[:shift])  # it is a delay, not a copy


def test_bump_follows_its_formula_on_both_axles():
    height, length, speed, start, wheelbase = 0.04, 0.6, 8.0, 0.3, 2.4
    r = run({"profile": 2, "bump_height": height, "bump_length": length, "speed": speed,
             "bump_start": start, "wheelbase": wheelbase})
    for corner, delay in (("fl", 0.0), ("fr", 0.0), ("rl", wheelbase / speed), ("rr", wheelbase / speed)):
        x = speed * (r["time"] - start - delay)
        inside = (x >= 0) & (x < length)
        want = np.where(inside, 0.5 * height * (1 - np.cos(2 * np.pi * x / length)), 0.0)
        want_dot = np.where(inside, 0.5 * height * 2 * np.pi * speed / length * np.sin(2 * np.pi * x / length), 0.0)
        assert np.max(np.abs(r[f"zr_{corner}"] - want)) < 1e-13
        assert np.max(np.abs(r[f"zr_dot_{corner}"] - want_dot)) < 1e-12


def test_left_track_is_road_fmu_and_right_track_choices():
    iso = {"profile": 5, "iso_class": 3, "iso_seed": 4, "speed": 15.0}
    road_left = fmpy.simulate_fmu(ROAD, stop_time=2.0, output_interval=STEP, start_values=iso, output=["zr"])
    road_right = fmpy.simulate_fmu(ROAD, stop_time=2.0, output_interval=STEP, start_values=dict(iso, iso_seed=5),
                                   output=["zr"])
    same = run(dict(iso, right_track=1))
    independent = run(dict(iso, right_track=2, iso_seed_right=5))
    flat = run(dict(iso, right_track=3))
    for r in (same, independent, flat):
        assert np.array_equal(r["zr_fl"], road_left["zr"])
    assert np.array_equal(same["zr_fr"], same["zr_fl"])
    assert np.array_equal(independent["zr_fr"], road_right["zr"])
    correlation = np.corrcoef(independent["zr_fl"], independent["zr_fr"])[0, 1]
    assert abs(correlation) < 0.5
    assert not np.any(flat["zr_fr"]) and not np.any(flat["zr_rr"]) and not np.any(flat["zr_dot_rr"])


def test_output_derivatives_are_exact():
    params = {"profile": 5, "iso_class": 5, "iso_seed": 2, "speed": 20.0, "wheelbase": 2.6, "right_track": 2}
    slave = drive.Slave(VEHICLE_ROAD)
    try:
        fmu = drive.initialize(slave, params)
        h = 1e-6
        t = 0.0
        for target in (0.5, 0.5 + h, 0.5 + 2 * h):
            fmu.doStep(t, target - t)
            t = target
            if target == 0.5 + h:
                first = fmu.getRealOutputDerivatives(slave.refs(OUTPUTS), [1] * 8)
                middle = fmu.getReal(slave.refs(OUTPUTS))
            if target == 0.5:
                before = fmu.getReal(slave.refs(OUTPUTS))
        after = fmu.getReal(slave.refs(OUTPUTS))
    finally:
        slave.close()
    central = (np.array(after) - np.array(before)) / (2 * h)
    assert np.allclose(first[:4], middle[4:], rtol=0, atol=0)  # d zr / dt is zr_dot
    assert np.allclose(first, central, rtol=1e-6, atol=1e-6)
    assert np.any(np.abs(first[4:]) > 1e-2)


@pytest.mark.parametrize("name,value,message", [
    ("speed", 0.0, "speed = 0: the speed must be > 0 m/s"),
    ("wheelbase", -2.0, "wheelbase = -2: the wheelbase must be >= 0 m"),
    ("right_track", 2, "right_track = 2 (an independent ISO 8608 track) needs profile = 5"),
    ("right_track", 7, "right_track = 7 is not one of"),
    ("profile", 0, "profile = 0 is not one of"),
])
def test_bad_vehicle_road_parameters_are_refused_by_name(name, value, message):
    assert message in drive.refusal(VEHICLE_ROAD, {name: value})
