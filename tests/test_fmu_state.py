"""Issue 4: FMU state rollback and serialisation through fmpy's API, damaged blobs,
and output derivatives against finite differences and the closed form."""

import ctypes
import struct
import zlib

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import drive

OUTPUTS = ["zs", "zu", "vs", "vu", "acc_s", "acc_u", "susp_defl", "tire_defl", "susp_force", "tire_force"]
PARAMS = {"Ms": 310.0, "Bs": 1300.0, "Bt": 120.0}
H = 0.002


def start(slave, params=PARAMS):
    return drive.initialize(slave, params)


def road(k):
    return 0.03 * np.sin(0.05 * k) + (0.01 if k >= 40 else 0.0)


def steps(slave, k0, n, slopes=False):
    """n steps from step index k0; returns every output after every step, as floats."""
    fmu = slave.fmu
    rows = []
    for k in range(k0, k0 + n):
        fmu.setReal(slave.refs(["zr", "Fa"]), [road(k), 20.0 * np.cos(0.1 * k)])
        if slopes:
            fmu.setRealInputDerivatives(slave.refs(["zr"]), [1], [0.5 * np.cos(0.05 * k)])
        fmu.doStep(k * H, H)
        rows.append(fmu.getReal(slave.refs(OUTPUTS)))
    return rows


@pytest.fixture
def slave(quarter_car_fmu):
    s = drive.Slave(quarter_car_fmu)
    yield s
    s.close()


@pytest.mark.parametrize("slopes", [False, True], ids=["zoh", "foh"])
def test_rollback_repeats_bit_identically(slave, slopes):
    fmu = start(slave)
    steps(slave, 0, 60, slopes)
    state = fmu.getFMUstate()
    first = steps(slave, 60, 80, slopes)
    fmu.setFMUstate(state)
    again = steps(slave, 60, 80, slopes)
    assert again == first  # bit-identical floats
    # Passing the state back to fmi2GetFMUstate overwrites it in place.
    address = state.value
    fmu.fmi2GetFMUstate(fmu.component, ctypes.byref(state))
    assert state.value == address
    later = steps(slave, 140, 10, slopes)
    fmu.setFMUstate(state)
    assert steps(slave, 140, 10, slopes) == later
    fmu.freeFMUstate(state)
    assert state.value is None


def test_serialized_state_continues_identically_in_another_instance(quarter_car_fmu, slave):
    fmu = start(slave)
    steps(slave, 0, 50, slopes=True)
    blob = fmu.serializeFMUstate(fmu.getFMUstate())
    assert blob[:8] == b"SFMUSTAT"
    reference = steps(slave, 50, 70, slopes=True)
    other = drive.Slave(quarter_car_fmu, instance_name="other")
    try:
        # The other instance starts from different parameters: the state brings its own.
        start(other, {"Ms": 999.0})
        restored = other.fmu.deSerializeFMUstate(blob)
        other.fmu.setFMUstate(restored)
        assert other.fmu.getReal(other.refs(["Ms"])) == [PARAMS["Ms"]]
        assert steps(other, 50, 70, slopes=True) == reference
        other.fmu.freeFMUstate(restored)
    finally:
        other.close()


def test_state_taken_before_initialization_restores_the_mode(slave):
    fmu = slave.fmu
    fmu.setupExperiment(startTime=0.0)
    early = fmu.getFMUstate()
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    steps(slave, 0, 5)
    fmu.setFMUstate(early)
    # Back in "instantiated": stepping is refused until initialization again.
    with pytest.raises(FMICallException):
        fmu.doStep(0.0, H)


def corrupt(blob, offset):
    b = bytearray(blob)
    b[offset] ^= 0x01
    return bytes(b)


def with_checksum(body):
    return body + struct.pack("<I", zlib.crc32(body))


def foreign(blob):
    guid_len = struct.unpack_from("<I", blob, 20)[0]
    guid = blob[24:24 + guid_len]
    other = guid.replace(guid[1:9], b"00000000")
    body = blob[:24] + other + blob[24 + guid_len:-4]
    return with_checksum(body)


def future(blob):
    return with_checksum(blob[:8] + struct.pack("<I", 2) + blob[12:-4])


@pytest.mark.parametrize("damage,reason", [
    (lambda b: b[:-7], "truncated"),
    (lambda b: b[:30], "truncated"),
    (lambda b: b[:10], "truncated"),
    (lambda b: b"", "truncated"),
    (lambda b: corrupt(b, 70), "checksum"),
    (lambda b: corrupt(b, len(b) - 1), "checksum"),
    (lambda b: b"XXXXXXXX" + b[8:], "magic"),
    (foreign, "belongs to the model with GUID"),
    (future, "format version 2"),
    (lambda b: b + b"\0", "truncated or padded"),
])
def test_damaged_blobs_are_refused_and_the_instance_carries_on(slave, damage, reason):
    fmu = start(slave)
    steps(slave, 0, 10)
    blob = fmu.serializeFMUstate(fmu.getFMUstate())
    before = fmu.getReal(slave.refs(OUTPUTS))
    with pytest.raises(FMICallException) as e:
        fmu.deSerializeFMUstate(damage(blob))
    assert e.value.status == 3
    message = [m for st, cat, m in slave.messages if st == 3][-1]
    assert reason in message, message
    # The instance stays as it was and keeps stepping.
    assert fmu.getReal(slave.refs(OUTPUTS)) == before
    assert len(steps(slave, 10, 3)) == 3


def test_foreign_state_pointer_is_refused(quarter_car_fmu, slave):
    fmu = start(slave)
    other = drive.Slave(quarter_car_fmu, instance_name="other")
    try:
        start(other)
        state = other.fmu.getFMUstate()
        with pytest.raises(FMICallException):
            fmu.setFMUstate(state)
        # fmpy's logger proxy forwards to the latest instance's logger: look in both.
        logged = [m for st, _, m in slave.messages + other.messages if st == 3]
        assert any("not made by this instance" in m for m in logged)
        other.fmu.freeFMUstate(state)
    finally:
        other.close()


def test_output_derivatives_match_closed_form_and_finite_differences(slave):
    fmu = start(slave, {"Ms": 310.0, "Bs": 1300.0})  # Bt = 0: zu' = vu exactly
    steps(slave, 0, 30)
    zr_slope = 0.4
    fmu.setReal(slave.refs(["zr", "Fa"]), [0.012, 35.0])
    fmu.setRealInputDerivatives(slave.refs(["zr"]), [1], [zr_slope])
    y = dict(zip(OUTPUTS, fmu.getReal(slave.refs(OUTPUTS))))
    dy = dict(zip(OUTPUTS, fmu.getRealOutputDerivatives(slave.refs(OUTPUTS), [1] * len(OUTPUTS))))
    # Closed form: the kinematic outputs differentiate into other outputs.
    closed = {"zs": y["vs"], "zu": y["vu"], "vs": y["acc_s"], "vu": y["acc_u"],
              "susp_defl": y["vs"] - y["vu"], "tire_defl": y["vu"] - zr_slope}
    for name, value in closed.items():
        assert dy[name] == pytest.approx(value, rel=1e-12, abs=1e-12), name
    # Finite differences of the exact solution: (-3 y0 + 4 y(h) - y(2h)) / 2h.
    state = fmu.getFMUstate()
    t = 30 * H
    h = 1e-5
    samples = []
    for n in (1, 2):
        fmu.setFMUstate(state)
        for i in range(n):
            fmu.doStep(t + i * h, h)
        samples.append(dict(zip(OUTPUTS, fmu.getReal(slave.refs(OUTPUTS)))))
    for name in OUTPUTS:
        estimate = (-3 * y[name] + 4 * samples[0][name] - samples[1][name]) / (2 * h)
        scale = max(abs(dy[name]), 1e-3 * max(abs(v) for v in dy.values()))
        assert abs(estimate - dy[name]) <= 1e-5 * scale, (name, estimate, dy[name])
    fmu.freeFMUstate(state)


@pytest.mark.parametrize("vr_name,order,reason", [("zs", 2, "order 2"), ("Ms", 1, "is not an output")])
def test_output_derivative_refusals(slave, vr_name, order, reason):
    fmu = start(slave)
    with pytest.raises(FMICallException):
        fmu.getRealOutputDerivatives(slave.refs([vr_name]), [order])
    assert reason in [m for st, _, m in slave.messages if st == 3][-1]


# ----- restored states are checked like set values (issue 17) -----

class Blob:
    """Our serialized-state layout (src/runtime/fmu_state.rs), read and written again here
    so that a test can edit one field and reseal the length and the CRC."""

    def __init__(self, data):
        guid_len = struct.unpack_from("<I", data, 20)[0]
        at = 24 + guid_len
        self.head = data[:at]
        self.state, self.time, self.stop_defined, self.stop, self.outputs_current = \
            struct.unpack_from("<BdBdB", data, at)
        at += struct.calcsize("<BdBdB")
        self.lists = []
        for _ in range(3):
            n = struct.unpack_from("<I", data, at)[0]
            self.lists.append(list(struct.unpack_from(f"<{n}d", data, at + 4)))
            at += 4 + 8 * n
        assert at == len(data) - 4

    def bytes(self):
        body = bytearray(self.head)
        body += struct.pack("<BdBdB", self.state, self.time, self.stop_defined, self.stop,
                            self.outputs_current)
        for numbers in self.lists:
            body += struct.pack(f"<I{len(numbers)}d", len(numbers), *numbers)
        struct.pack_into("<Q", body, 12, len(body) + 4)
        return with_checksum(bytes(body))


def test_blob_editor_round_trips(slave):
    fmu = start(slave)
    steps(slave, 0, 5)
    blob = fmu.serializeFMUstate(fmu.getFMUstate())
    assert Blob(blob).bytes() == blob


def edit(field, value, **also):
    def apply(b, slave):
        setattr(b, field, value)
        for other, v in also.items():
            setattr(b, other, v)
    return apply


def edit_value(name, value, which=0):
    def apply(b, slave):
        b.lists[which][slave.vr[name]] = value
    return apply


def edit_model_state(index, value):
    def apply(b, slave):
        b.lists[2][index] = value
    return apply


def drop_last(which):
    def apply(b, slave):
        b.lists[which].pop()
    return apply


@pytest.mark.parametrize("damage,reason", [
    (edit("time", float("nan")), "time"),
    (edit("time", float("inf")), "time"),
    (edit("stop", float("nan"), stop_defined=1), "stopTime"),
    (edit("stop", -1.0, stop_defined=1), "stopTime"),
    (edit("stop_defined", 2), "stop time defined"),
    (edit("outputs_current", 7), "outputs current"),
    (edit("state", 9), "unknown instance state"),
    (edit_value("Ms", float("nan")), '"Ms"'),
    (edit_value("Ms", -250.0), "Ms"),
    (edit_value("Kt", 0.0), "Kt"),
    (edit_value("zr", float("inf")), '"zr"'),
    (edit_value("Ms", 1.0, which=1), '"Ms"'),
    (edit_value("zr", float("nan"), which=1), '"zr"'),
    (edit_model_state(0, 0.5), "initialized flag"),
    (edit_model_state(0, 0.0), "expected 1 before initialization"),
    (edit_model_state(2, float("nan")), "vs"),
    (drop_last(0), "values"),
    (drop_last(1), "input derivatives"),
    (drop_last(2), "the saved running statistics have"),
], ids=lambda x: x if isinstance(x, str) else None)
def test_edited_fields_are_refused_naming_them(slave, damage, reason):
    fmu = start(slave)
    steps(slave, 0, 10)
    blob = Blob(fmu.serializeFMUstate(fmu.getFMUstate()))
    damage(blob, slave)
    before = fmu.getReal(slave.refs(OUTPUTS + ["Ms", "Kt"]))
    with pytest.raises(FMICallException) as e:
        fmu.deSerializeFMUstate(blob.bytes())
    assert e.value.status == 3
    message = [m for st, cat, m in slave.messages if st == 3][-1]
    assert reason in message, message
    assert fmu.getReal(slave.refs(OUTPUTS + ["Ms", "Kt"])) == before
    assert len(steps(slave, 10, 3)) == 3


@pytest.mark.parametrize("saved_stop,restored_stop", [(10.0, 1.0), (1.0, 10.0)])
def test_set_state_restores_the_stop_time(quarter_car_fmu, slave, saved_stop, restored_stop):
    fmu = drive.initialize(slave, PARAMS, stop=saved_stop)
    fmu.doStep(0.0, 0.5)
    state = fmu.getFMUstate()
    fmu.reset()
    drive.initialize(slave, PARAMS, stop=restored_stop)
    fmu.setFMUstate(state)
    # A step to 2 s passes the saved stop time exactly when that is 1 s.
    if saved_stop > 2.0:
        fmu.doStep(0.5, 1.5)
    else:
        with pytest.raises(FMICallException):
            fmu.doStep(0.5, 1.5)
        assert "passes the stop time 1" in [m for st, _, m in slave.messages if st == 3][-1]
    fmu.freeFMUstate(state)
