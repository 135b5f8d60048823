"""Issue 4: every exported function in every instance state against the FMI 2.0 call
table, and 100,000 random calls with random arguments across many instances against a
small reference model of the state machine (tests/fmi_calls.py)."""

import ctypes
import math
import random
from ctypes import byref, c_double, c_int, c_size_t, c_void_p

import pytest

from fmi_calls import (ALLOWED, ALLOWED_ME, CONTINUOUS_TIME_MODE, DISCARD, ERROR, ERROR_STATE, EVENT_MODE, INIT,
                       INSTANTIATED, LIVE, OK, STEP_COMPLETE, TERMINATED, Library, call_with_valid_arguments,
                       expected_with_valid_arguments, int_array, real_array, vr_array)

ZR, FA, MS, ZS, UNKNOWN = 10, 11, 0, 12, 4242


@pytest.fixture(scope="module")
def lib():
    return Library()


def drive_to(lib, c, state):
    """Bring a fresh instance to `state`; returns whether its model is initialized."""
    if state == "error before initialization":
        assert lib.fmi2DoStep(c, 0.0, 0.01, 1) == ERROR
        return False
    if state == "after reset":
        drive_to(lib, c, STEP_COMPLETE)
        assert lib.fmi2Reset(c) == OK
        return False
    if state == INSTANTIATED:
        return False
    assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
    assert lib.fmi2EnterInitializationMode(c) == OK
    if state == INIT:
        return False
    assert lib.fmi2ExitInitializationMode(c) == OK
    if state == TERMINATED:
        assert lib.fmi2Terminate(c) == OK
    if state == ERROR_STATE:
        assert lib.fmi2DoStep(c, 99.0, 0.01, 1) == ERROR  # wrong communication point
    return True


TABLE_STATES = {
    INSTANTIATED: INSTANTIATED, INIT: INIT, STEP_COMPLETE: STEP_COMPLETE, TERMINATED: TERMINATED,
    ERROR_STATE: ERROR_STATE, "error before initialization": ERROR_STATE, "after reset": INSTANTIATED,
}


def test_every_function_in_every_state(lib, quarter_car_description):
    guid = quarter_car_description.guid
    checked = 0
    mismatches = []
    for label, state in TABLE_STATES.items():
        for name in ALLOWED:
            c = lib.instantiate(guid)
            assert c
            initialized = drive_to(lib, c, label)
            errors_before = lib.errors_logged
            snapshot = c_void_p()
            status = call_with_valid_arguments(lib, c, name, snapshot)
            want = expected_with_valid_arguments(name, state, initialized)
            if status != want:
                mismatches.append((name, label, status, want))
            if status == ERROR and lib.errors_logged == errors_before:
                mismatches.append((name, label, "no message logged", ""))
            lib.fmi2FreeInstance(c)
            checked += 1
    print(f"call table: {checked} (function, state) pairs checked, {len(mismatches)} mismatches")
    assert not mismatches, mismatches
    assert checked == len(ALLOWED) * len(TABLE_STATES)


def drive_to_model_exchange(lib, c, state):
    """Bring a fresh Model Exchange instance to `state`; whether its model is initialized."""
    if state == INSTANTIATED:
        return False
    assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
    assert lib.fmi2EnterInitializationMode(c) == OK
    if state == INIT:
        return False
    assert lib.fmi2ExitInitializationMode(c) == OK
    if state == CONTINUOUS_TIME_MODE:
        assert lib.fmi2EnterContinuousTimeMode(c) == OK
    if state == TERMINATED:
        assert lib.fmi2Terminate(c) == OK
    if state == ERROR_STATE:
        assert lib.fmi2DoStep(c, 0.0, 0.01, 1) == ERROR  # a Co-Simulation function
    return True


def test_every_function_in_every_model_exchange_state(lib, quarter_car_description):
    guid = quarter_car_description.guid
    states = [INSTANTIATED, INIT, EVENT_MODE, CONTINUOUS_TIME_MODE, TERMINATED, ERROR_STATE]
    mismatches = []
    for state in states:
        for name in ALLOWED_ME:
            c = lib.instantiate(guid, model_exchange=True)
            assert c
            initialized = drive_to_model_exchange(lib, c, state)
            errors_before = lib.errors_logged
            status = call_with_valid_arguments(lib, c, name, c_void_p())
            want = expected_with_valid_arguments(name, state, initialized, ALLOWED_ME)
            if status != want:
                mismatches.append((name, state, status, want))
            if status == ERROR and lib.errors_logged == errors_before:
                mismatches.append((name, state, "no message logged", ""))
            lib.fmi2FreeInstance(c)
    print(f"Model Exchange call table: {len(states) * len(ALLOWED_ME)} pairs checked, {len(mismatches)} mismatches")
    assert not mismatches, mismatches
    assert set(ALLOWED_ME) == set(ALLOWED)


class Reference:
    """What the FMU should answer, per instance."""

    def __init__(self):
        self.state = INSTANTIATED
        self.time = 0.0
        self.stop = None
        self.params_valid = True
        self.prepared = False
        self.snapshots = []  # (pointer, saved fields)

    def fields(self):
        return (self.state, self.time, self.stop, self.params_valid, self.prepared)

    def restore(self, fields):
        self.state, self.time, self.stop, self.params_valid, self.prepared = fields

    def fail(self):
        self.state = ERROR_STATE
        return ERROR

    def guard(self, name):
        return self.state in ALLOWED[name] or name in ("fmi2CancelStep", "fmi2EnterEventMode")


def random_call(rng, lib, c, ref, garbage):
    """One random call; returns (description, status, expected)."""
    op = rng.randrange(22)
    allowed = lambda name: ref.state in ALLOWED[name]
    if op == 0:
        stop = rng.choice([None, 0.05, 1.0])
        status = lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, int(stop is not None), stop or 0.0)
        if allowed("fmi2SetupExperiment"):
            ref.stop, ref.time = stop, 0.0
            return "setup", status, OK
        return "setup", status, ref.fail()
    if op == 1:
        status = lib.fmi2EnterInitializationMode(c)
        if allowed("fmi2EnterInitializationMode"):
            ref.state = INIT
            return "enter init", status, OK
        return "enter init", status, ref.fail()
    if op == 2:
        status = lib.fmi2ExitInitializationMode(c)
        if allowed("fmi2ExitInitializationMode") and ref.params_valid:
            ref.state, ref.prepared = STEP_COMPLETE, True
            return "exit init", status, OK
        return "exit init", status, ref.fail()
    if op == 3:
        status = lib.fmi2Terminate(c)
        if allowed("fmi2Terminate"):
            ref.state = TERMINATED
            return "terminate", status, OK
        return "terminate", status, ref.fail()
    if op == 4 and rng.random() < 0.3:
        status = lib.fmi2Reset(c)
        ref.state, ref.time, ref.stop, ref.params_valid, ref.prepared = INSTANTIATED, 0.0, None, True, False
        return "reset", status, OK
    if op in (5, 6):
        kind = rng.choice(["input", "nan input", "valid parameter", "bad parameter", "output", "unknown"])
        vr, value = {"input": (ZR, 0.01), "nan input": (ZR, math.nan), "valid parameter": (MS, 300.0),
                     "bad parameter": (MS, -1.0), "output": (ZS, 0.1), "unknown": (UNKNOWN, 1.0)}[kind]
        status = lib.fmi2SetReal(c, vr_array(vr), 1, real_array(value))
        before_init = ref.state in (INSTANTIATED, INIT)
        ok = allowed("fmi2SetReal") and (kind == "input" or (kind.endswith("parameter") and before_init))
        if ok:
            if kind.endswith("parameter"):
                ref.params_valid = kind == "valid parameter"
            return f"set {kind}", status, OK
        return f"set {kind}", status, ref.fail()
    if op == 7:
        kind = rng.choice(["output", "parameter", "unknown"])
        vr = {"output": ZS, "parameter": MS, "unknown": UNKNOWN}[kind]
        out = real_array(0.0)
        status = lib.fmi2GetReal(c, vr_array(vr), 1, out)
        if not allowed("fmi2GetReal") or kind == "unknown":
            return f"get {kind}", status, ref.fail()
        if kind == "output" and ref.state == INIT:
            if not ref.params_valid:
                return f"get {kind}", status, ref.fail()
            ref.prepared = True
        return f"get {kind}", status, OK
    if op in (8, 9, 10):
        kind = rng.choice(["right", "right", "right", "wrong time", "negative"])
        tc = ref.time + (1.0 if kind == "wrong time" else 0.0)
        h = -0.01 if kind == "negative" else 0.01
        status = lib.fmi2DoStep(c, tc, h, 1)
        if not allowed("fmi2DoStep") or kind != "right":
            return f"step {kind}", status, ref.fail()
        end = ref.time + h
        if ref.stop is not None and end - ref.stop > 1e-9 * max(1.0, abs(ref.stop)):
            return "step past stop", status, ref.fail()
        ref.time = end
        return "step", status, OK
    if op == 11:
        order = rng.choice([1, 1, 2])
        status = lib.fmi2SetRealInputDerivatives(c, vr_array(ZR), 1, int_array(order), real_array(0.2))
        if allowed("fmi2SetRealInputDerivatives") and order == 1:
            return "input derivative", status, OK
        return f"input derivative order {order}", status, ref.fail()
    if op == 12:
        status = lib.fmi2GetRealOutputDerivatives(c, vr_array(ZS), 1, int_array(1), real_array(0.0))
        if allowed("fmi2GetRealOutputDerivatives") and ref.prepared:
            return "output derivative", status, OK
        return "output derivative", status, ref.fail()
    if op == 13:
        slot = c_void_p()
        status = lib.fmi2GetFMUstate(c, byref(slot))
        ref.snapshots.append((slot, ref.fields()))
        return "get FMU state", status, OK
    if op == 14 and ref.snapshots:
        slot, fields = rng.choice(ref.snapshots)
        status = lib.fmi2SetFMUstate(c, slot)
        _, _, _, params_valid, prepared = fields
        if prepared and not params_valid:
            return "set FMU state (bad parameters)", status, ERROR  # refused, nothing changes
        ref.restore(fields)
        return "set FMU state", status, OK
    if op == 15 and ref.snapshots:
        i = rng.randrange(len(ref.snapshots))
        slot, _ = ref.snapshots.pop(i)
        status = lib.fmi2FreeFMUstate(c, byref(slot))
        return "free FMU state", status, OK
    if op == 16 and ref.snapshots:
        slot, fields = rng.choice(ref.snapshots)
        size = c_size_t()
        s1 = lib.fmi2SerializedFMUstateSize(c, slot, byref(size))
        buffer = ctypes.create_string_buffer(size.value)
        s2 = lib.fmi2SerializeFMUstate(c, slot, buffer, size.value)
        copy = c_void_p()
        s3 = lib.fmi2DeSerializeFMUstate(c, buffer, size.value, byref(copy))
        ref.snapshots.append((copy, fields))
        return "serialize round trip", max(s1, s2, s3), OK
    if op == 17:
        blob = bytes(rng.randrange(256) for _ in range(rng.randrange(0, 200))) if rng.random() < 0.5 else garbage
        slot = c_void_p()
        status = lib.fmi2DeSerializeFMUstate(c, blob, len(blob), byref(slot))
        return "deserialize garbage", status, ERROR  # refused; the instance is unchanged
    if op == 18:
        kind = rng.choice(["last time", "terminated", "do step status"])
        if kind == "last time":
            out = real_array(-1.0)
            status = lib.fmi2GetRealStatus(c, 2, out)
            if allowed("fmi2GetRealStatus"):
                return "last successful time", status if out[0] == ref.time else -1, OK
        elif kind == "terminated":
            status = lib.fmi2GetBooleanStatus(c, 3, int_array(7))
            if allowed("fmi2GetBooleanStatus"):
                return "terminated status", status, OK
        else:
            status = lib.fmi2GetStatus(c, 0, int_array(0))
            if allowed("fmi2GetStatus"):
                return "do-step status", status, DISCARD
        return kind, status, ref.fail()
    if op == 19:
        name = rng.choice(["fmi2CancelStep", "fmi2EnterEventMode", "fmi2EnterContinuousTimeMode"])
        return name, getattr(lib, name)(c), ref.fail()
    if op == 20:
        valid = rng.random() < 0.8
        category = (ctypes.c_char_p * 1)(b"logCalls" if valid else b"logNothing")
        status = lib.fmi2SetDebugLogging(c, rng.randrange(2), 1, category)
        return "debug logging", status, OK if valid else ref.fail()
    out = real_array(0.0)
    status = lib.fmi2GetReal(c, vr_array(MS), 1, out)
    if allowed("fmi2GetReal"):
        return "get parameter", status, OK
    return "get parameter", status, ref.fail()


def test_random_calls_match_the_reference_model(lib, quarter_car_description):
    guid = quarter_car_description.guid
    rng = random.Random(20261213)
    # A valid serialized state of this model, damaged at random places for op 17.
    c = lib.instantiate(guid)
    slot, size = c_void_p(), c_size_t()
    lib.fmi2GetFMUstate(c, byref(slot))
    lib.fmi2SerializedFMUstateSize(c, slot, byref(size))
    buffer = ctypes.create_string_buffer(size.value)
    lib.fmi2SerializeFMUstate(c, slot, buffer, size.value)
    valid_blob = bytearray(buffer.raw)
    lib.fmi2FreeInstance(c)

    instances = []
    calls = mismatches = created = 0
    first_mismatches = []
    while calls < 100_000:
        if len(instances) < 16 or rng.random() < 0.002:
            if len(instances) >= 16:
                c, _ = instances.pop(rng.randrange(len(instances)))
                lib.fmi2FreeInstance(c)
            c = lib.instantiate(guid, f"random-{created}".encode())
            assert c
            instances.append((c, Reference()))
            created += 1
        c, ref = rng.choice(instances)
        garbage = bytearray(valid_blob)
        garbage[rng.randrange(len(garbage))] ^= 1 << rng.randrange(8)
        before = (ref.state, lib.errors_logged)
        what, status, want = random_call(rng, lib, c, ref, bytes(garbage))
        calls += 1
        if status != want or (status == ERROR and lib.errors_logged == before[1]):
            mismatches += 1
            if len(first_mismatches) < 10:
                first_mismatches.append((calls, what, before[0], status, want))
    for c, _ in instances:
        lib.fmi2FreeInstance(c)
    print(f"random calls: {calls} calls across {created} instances, {mismatches} mismatches")
    assert mismatches == 0, first_mismatches
