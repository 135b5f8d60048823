"""Issue 12, part 3: the FMI 3.0 call tables. Every FMI 3.0 function in every instance
state, Co-Simulation and Model Exchange, against the tables of tests/fmi3_calls.py;
and 50,000 random calls with random arguments across many Co-Simulation and Model
Exchange instances against a small reference model of the state machine."""

import ctypes
import math
import random
from ctypes import byref, c_size_t, c_void_p

import fmpy
import pytest

from conftest import FMU_DIR
from fmi3_calls import (ALLOWED_CS, ALLOWED_ME, CONTINUOUS_TIME_MODE, EVENT_MODE, FUNCTIONS, STEP_MODE, Library3,
                        bools, call_with_valid_arguments, expected_with_valid_arguments, reals, vrs)
from fmi_calls import ERROR, ERROR_STATE, INIT, INSTANTIATED, OK, TERMINATED

ZR, MS, ZS, UNKNOWN = 10, 0, 12, 4242


@pytest.fixture(scope="module")
def lib():
    return Library3()


@pytest.fixture(scope="module")
def token_and_time():
    description = fmpy.read_model_description(str(FMU_DIR / "fmi3" / "QuarterCar.fmu"))
    time_vr = next(v.valueReference for v in description.modelVariables if v.causality == "independent")
    return description.instantiationToken, time_vr


def drive_to(lib, c, state, model_exchange):
    """Bring a fresh instance to `state`; returns whether its model is initialized."""
    if state == "error before initialization":
        assert lib.fmi3ExitInitializationMode(c) == ERROR
        return False
    if state == "after reset":
        drive_to(lib, c, EVENT_MODE if model_exchange else STEP_MODE, model_exchange)
        assert lib.fmi3Reset(c) == OK
        return False
    if state == INSTANTIATED:
        return False
    assert lib.fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0) == OK
    if state == INIT:
        return False
    assert lib.fmi3ExitInitializationMode(c) == OK
    if state == CONTINUOUS_TIME_MODE:
        assert lib.fmi3EnterContinuousTimeMode(c) == OK
    if state == TERMINATED:
        assert lib.fmi3Terminate(c) == OK
    if state == ERROR_STATE:
        assert lib.fmi3GetFloat64(c, vrs(UNKNOWN), 1, reals(0.0), 1) == ERROR
    return True


CS_STATES = {INSTANTIATED: INSTANTIATED, INIT: INIT, STEP_MODE: STEP_MODE, TERMINATED: TERMINATED,
             ERROR_STATE: ERROR_STATE, "error before initialization": ERROR_STATE, "after reset": INSTANTIATED}
ME_STATES = {INSTANTIATED: INSTANTIATED, INIT: INIT, EVENT_MODE: EVENT_MODE,
             CONTINUOUS_TIME_MODE: CONTINUOUS_TIME_MODE, TERMINATED: TERMINATED, ERROR_STATE: ERROR_STATE,
             "after reset": INSTANTIATED}


@pytest.mark.parametrize("interface", ["CoSimulation", "ModelExchange"])
def test_every_fmi3_function_in_every_state(lib, token_and_time, interface):
    token, time_vr = token_and_time
    model_exchange = interface == "ModelExchange"
    states, allowed = (ME_STATES, ALLOWED_ME) if model_exchange else (CS_STATES, ALLOWED_CS)
    mismatches, checked = [], 0
    for label, state in states.items():
        for name in FUNCTIONS:
            c = lib.instantiate(token, model_exchange=model_exchange)
            assert c
            initialized = drive_to(lib, c, label, model_exchange)
            errors_before = lib.errors_logged
            status = call_with_valid_arguments(lib, c, name, c_void_p(), time_vr)
            want = expected_with_valid_arguments(name, state, initialized, allowed)
            if status != want:
                mismatches.append((name, label, status, want))
            if status == ERROR and lib.errors_logged == errors_before:
                mismatches.append((name, label, "no message logged", ""))
            lib.fmi3FreeInstance(c)
            checked += 1
    print(f"FMI 3.0 {interface} call table: {checked} (function, state) pairs, {len(mismatches)} mismatches")
    assert not mismatches, mismatches
    assert checked == len(FUNCTIONS) * len(states) >= 250


class Reference:
    """What an instance should answer."""

    def __init__(self, model_exchange):
        self.model_exchange = model_exchange
        self.state = INSTANTIATED
        self.time = 0.0
        self.stop = None
        self.params_valid = True
        self.prepared = False  # whether the model was initialized (it then checks restored parameters)
        self.snapshots = []  # (pointer, saved fields)

    def fields(self):
        return (self.state, self.time, self.stop, self.params_valid, self.prepared)

    def restore(self, fields):
        self.state, self.time, self.stop, self.params_valid, self.prepared = fields

    def fail(self):
        self.state = ERROR_STATE
        return ERROR

    def allowed(self, name):
        return self.state in (ALLOWED_ME if self.model_exchange else ALLOWED_CS)[name]


def random_call(rng, lib, c, ref, time_vr, garbage):
    """One random call; returns (description, status, expected)."""
    op = rng.randrange(16)
    running = EVENT_MODE if ref.model_exchange else STEP_MODE
    if op == 0:
        stop = rng.choice([None, 0.05, 1.0, math.nan])
        status = lib.fmi3EnterInitializationMode(c, 0, 0.0, 0.0, int(stop is not None), stop or 0.0)
        if ref.allowed("fmi3EnterInitializationMode") and (stop is None or not math.isnan(stop)):
            ref.state, ref.stop, ref.time = INIT, stop, 0.0
            return "enter init", status, OK
        return f"enter init (stop {stop})", status, ref.fail()
    if op == 1:
        status = lib.fmi3ExitInitializationMode(c)
        if ref.allowed("fmi3ExitInitializationMode") and ref.params_valid:
            ref.state, ref.prepared = running, True
            return "exit init", status, OK
        return "exit init", status, ref.fail()
    if op == 2:
        status = lib.fmi3Terminate(c)
        if ref.allowed("fmi3Terminate"):
            ref.state = TERMINATED
            return "terminate", status, OK
        return "terminate", status, ref.fail()
    if op == 3 and rng.random() < 0.3:
        status = lib.fmi3Reset(c)
        ref.state, ref.time, ref.stop, ref.params_valid, ref.prepared = INSTANTIATED, 0.0, None, True, False
        return "reset", status, OK
    if op in (4, 5):
        kind = rng.choice(["input", "nan input", "valid parameter", "bad parameter", "output", "unknown",
                           "time", "n values"])
        vr, value = {"input": (ZR, 0.01), "nan input": (ZR, math.nan), "valid parameter": (MS, 300.0),
                     "bad parameter": (MS, -1.0), "output": (ZS, 0.1), "unknown": (UNKNOWN, 1.0),
                     "time": (time_vr, 1.0), "n values": (ZR, 0.01)}[kind]
        status = lib.fmi3SetFloat64(c, vrs(vr), 1, reals(value, value), 2 if kind == "n values" else 1)
        before_init = ref.state in (INSTANTIATED, INIT)
        ok = ref.allowed("fmi3SetFloat64") and (kind == "input" or (kind.endswith("parameter") and before_init))
        if ok:
            if kind.endswith("parameter"):
                ref.params_valid = kind == "valid parameter"
            return f"set {kind}", status, OK
        return f"set {kind}", status, ref.fail()
    if op == 6:
        kind = rng.choice(["output", "parameter", "time", "unknown"])
        vr = {"output": ZS, "parameter": MS, "time": time_vr, "unknown": UNKNOWN}[kind]
        out = reals(-1.0)
        status = lib.fmi3GetFloat64(c, vrs(vr), 1, out, 1)
        if not ref.allowed("fmi3GetFloat64") or kind == "unknown":
            return f"get {kind}", status, ref.fail()
        if kind == "output" and ref.state == INIT:
            if not ref.params_valid:
                return f"get {kind}", status, ref.fail()
            ref.prepared = True
        if kind == "time" and out[0] != ref.time:
            return "get time", f"{out[0]} != {ref.time}", OK
        return f"get {kind}", status, OK
    if op in (7, 8, 9):
        kind = rng.choice(["right", "right", "right", "wrong time", "negative"])
        tc = ref.time + (1.0 if kind == "wrong time" else 0.0)
        h = -0.01 if kind == "negative" else 0.01
        last = reals(-1.0)
        status = lib.fmi3DoStep(c, tc, h, 1, bools(1), bools(1), bools(1), last)
        if not ref.allowed("fmi3DoStep") or kind != "right":
            return f"step {kind}", status, ref.fail()
        end = ref.time + h
        if ref.stop is not None and end - ref.stop > 1e-9 * max(1.0, abs(ref.stop)):
            return "step past stop", status, ref.fail()
        ref.time = end
        return "step", status if last[0] == end else "wrong lastSuccessfulTime", OK
    if op == 10:
        kind = rng.choice(["event mode", "continuous time", "set time", "update"])
        if kind == "event mode":
            status = lib.fmi3EnterEventMode(c)
            if ref.allowed("fmi3EnterEventMode"):
                ref.state = EVENT_MODE
                return kind, status, OK
        elif kind == "continuous time":
            status = lib.fmi3EnterContinuousTimeMode(c)
            if ref.allowed("fmi3EnterContinuousTimeMode"):
                ref.state = CONTINUOUS_TIME_MODE
                return kind, status, OK
        elif kind == "set time":
            t = ref.time + rng.choice([0.0, 0.01, math.inf])
            status = lib.fmi3SetTime(c, t)
            if ref.allowed("fmi3SetTime") and math.isfinite(t):
                ref.time = t
                return kind, status, OK
        else:
            status = lib.fmi3UpdateDiscreteStates(c, bools(1), bools(1), bools(1), bools(1), bools(1), reals(0.0))
            if ref.allowed("fmi3UpdateDiscreteStates"):
                return kind, status, OK
        return kind, status, ref.fail()
    if op == 11:
        slot = c_void_p()
        status = lib.fmi3GetFMUState(c, byref(slot))
        ref.snapshots.append((slot, ref.fields()))
        return "get FMU state", status, OK
    if op == 12 and ref.snapshots:
        slot, fields = rng.choice(ref.snapshots)
        status = lib.fmi3SetFMUState(c, slot)
        if fields[4] and not fields[3]:
            return "set FMU state (bad parameters)", status, ERROR  # refused, nothing changes
        ref.restore(fields)
        return "set FMU state", status, OK
    if op == 13 and ref.snapshots:
        slot, fields = rng.choice(ref.snapshots)
        size = c_size_t()
        s1 = lib.fmi3SerializedFMUStateSize(c, slot, byref(size))
        buffer = ctypes.create_string_buffer(size.value)
        s2 = lib.fmi3SerializeFMUState(c, slot, buffer, size.value)
        copy = c_void_p()
        s3 = lib.fmi3DeserializeFMUState(c, buffer, size.value, byref(copy))
        ref.snapshots.append((copy, fields))
        return "serialize round trip", max(s1, s2, s3), OK
    if op == 14:
        blob = bytes(rng.randrange(256) for _ in range(rng.randrange(0, 200))) if rng.random() < 0.5 else garbage
        slot = c_void_p()
        status = lib.fmi3DeserializeFMUState(c, blob, len(blob), byref(slot))
        return "deserialize garbage", status, ERROR  # refused; the instance is unchanged
    name = rng.choice(["fmi3EnterConfigurationMode", "fmi3EnterStepMode", "fmi3EvaluateDiscreteStates"])
    return name, getattr(lib, name)(c), ref.fail()


def test_random_fmi3_calls_match_the_reference_model(lib, token_and_time):
    token, time_vr = token_and_time
    rng = random.Random(20261215)
    c = lib.instantiate(token)
    slot, size = c_void_p(), c_size_t()
    lib.fmi3GetFMUState(c, byref(slot))
    lib.fmi3SerializedFMUStateSize(c, slot, byref(size))
    buffer = ctypes.create_string_buffer(size.value)
    lib.fmi3SerializeFMUState(c, slot, buffer, size.value)
    valid_blob = bytearray(buffer.raw)
    lib.fmi3FreeInstance(c)

    instances = []
    calls = mismatches = created = 0
    first_mismatches = []
    while calls < 50_000:
        if len(instances) < 16 or rng.random() < 0.002:
            if len(instances) >= 16:
                c, _ = instances.pop(rng.randrange(len(instances)))
                lib.fmi3FreeInstance(c)
            model_exchange = rng.random() < 0.5
            c = lib.instantiate(token, f"random-{created}".encode(), model_exchange=model_exchange)
            assert c
            instances.append((c, Reference(model_exchange)))
            created += 1
        c, ref = rng.choice(instances)
        garbage = bytearray(valid_blob)
        garbage[rng.randrange(len(garbage))] ^= 1 << rng.randrange(8)
        before = (ref.state, lib.errors_logged)
        what, status, want = random_call(rng, lib, c, ref, time_vr, bytes(garbage))
        calls += 1
        if status != want or (status == ERROR and lib.errors_logged == before[1]):
            mismatches += 1
            if len(first_mismatches) < 10:
                first_mismatches.append((calls, what, ref.model_exchange, before[0], status, want))
    for c, _ in instances:
        lib.fmi3FreeInstance(c)
    print(f"FMI 3.0 random calls: {calls} calls across {created} instances, {mismatches} mismatches")
    assert mismatches == 0, first_mismatches
