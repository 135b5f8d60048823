"""ctypes bindings to the built library and small reference models of the FMI 2.0
state machines, written from the standard's call-sequence tables (Co-Simulation
section 4.2.4, Model Exchange section 3.2.3) independently of the Rust code."""

import ctypes
from ctypes import POINTER, byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

from conftest import LIBRARY

OK, WARNING, DISCARD, ERROR, FATAL = range(5)
INSTANTIATED, INIT, STEP_COMPLETE, STEP_FAILED, TERMINATED, ERROR_STATE = (
    "instantiated", "initialization mode", "step complete", "step failed", "terminated", "error")
LIVE = {INSTANTIATED, INIT, STEP_COMPLETE, STEP_FAILED, TERMINATED, ERROR_STATE}

# FMI 2.0 section 4.2.4: the states in which each function may be called.
ALLOWED = {
    "fmi2SetDebugLogging": LIVE,
    "fmi2SetupExperiment": {INSTANTIATED},
    "fmi2EnterInitializationMode": {INSTANTIATED},
    "fmi2ExitInitializationMode": {INIT},
    "fmi2Terminate": {STEP_COMPLETE, STEP_FAILED},
    "fmi2Reset": LIVE,
    "fmi2GetReal": {INIT, STEP_COMPLETE, STEP_FAILED, TERMINATED, ERROR_STATE},
    "fmi2GetInteger": {INIT, STEP_COMPLETE, STEP_FAILED, TERMINATED, ERROR_STATE},
    "fmi2GetBoolean": {INIT, STEP_COMPLETE, STEP_FAILED, TERMINATED, ERROR_STATE},
    "fmi2GetString": {INIT, STEP_COMPLETE, STEP_FAILED, TERMINATED, ERROR_STATE},
    "fmi2SetReal": {INSTANTIATED, INIT, STEP_COMPLETE},
    "fmi2SetInteger": {INSTANTIATED, INIT, STEP_COMPLETE},
    "fmi2SetBoolean": {INSTANTIATED, INIT, STEP_COMPLETE},
    "fmi2SetString": {INSTANTIATED, INIT, STEP_COMPLETE},
    "fmi2GetFMUstate": LIVE,
    "fmi2SetFMUstate": LIVE,
    "fmi2FreeFMUstate": LIVE,
    "fmi2SerializedFMUstateSize": LIVE,
    "fmi2SerializeFMUstate": LIVE,
    "fmi2DeSerializeFMUstate": LIVE,
    "fmi2GetDirectionalDerivative": {INIT, STEP_COMPLETE, STEP_FAILED, TERMINATED, ERROR_STATE},
    "fmi2SetRealInputDerivatives": {INSTANTIATED, INIT, STEP_COMPLETE},
    "fmi2GetRealOutputDerivatives": {STEP_COMPLETE, STEP_FAILED, TERMINATED, ERROR_STATE},
    "fmi2DoStep": {STEP_COMPLETE},
    "fmi2CancelStep": set(),  # only in stepInProgress, which a synchronous FMU never has
    "fmi2GetStatus": {STEP_COMPLETE, STEP_FAILED, TERMINATED},
    "fmi2GetRealStatus": {STEP_COMPLETE, STEP_FAILED, TERMINATED},
    "fmi2GetIntegerStatus": {STEP_COMPLETE, STEP_FAILED, TERMINATED},
    "fmi2GetBooleanStatus": {STEP_COMPLETE, STEP_FAILED, TERMINATED},
    "fmi2GetStringStatus": {STEP_COMPLETE, STEP_FAILED, TERMINATED},
    # Model Exchange functions are never allowed in a Co-Simulation instance.
    "fmi2EnterEventMode": set(),
    "fmi2NewDiscreteStates": set(),
    "fmi2EnterContinuousTimeMode": set(),
    "fmi2CompletedIntegratorStep": set(),
    "fmi2SetTime": set(),
    "fmi2SetContinuousStates": set(),
    "fmi2GetDerivatives": set(),
    "fmi2GetEventIndicators": set(),
    "fmi2GetContinuousStates": set(),
    "fmi2GetNominalsOfContinuousStates": set(),
}

EVENT_MODE, CONTINUOUS_TIME_MODE = "event mode", "continuous-time mode"
ME_LIVE = {INSTANTIATED, INIT, EVENT_MODE, CONTINUOUS_TIME_MODE, TERMINATED, ERROR_STATE}
ME_GET = {INIT, EVENT_MODE, CONTINUOUS_TIME_MODE, TERMINATED, ERROR_STATE}
ME_SET = {INSTANTIATED, INIT, EVENT_MODE, CONTINUOUS_TIME_MODE}

# FMI 2.0 section 3.2.3: the states in which each function may be called in a Model
# Exchange instance. The Co-Simulation functions are never allowed there.
ALLOWED_ME = {
    "fmi2SetDebugLogging": ME_LIVE,
    "fmi2SetupExperiment": {INSTANTIATED},
    "fmi2EnterInitializationMode": {INSTANTIATED},
    "fmi2ExitInitializationMode": {INIT},
    "fmi2Terminate": {EVENT_MODE, CONTINUOUS_TIME_MODE},
    "fmi2Reset": ME_LIVE,
    "fmi2GetReal": ME_GET, "fmi2GetInteger": ME_GET, "fmi2GetBoolean": ME_GET, "fmi2GetString": ME_GET,
    "fmi2SetReal": ME_SET, "fmi2SetInteger": ME_SET, "fmi2SetBoolean": ME_SET, "fmi2SetString": ME_SET,
    "fmi2GetFMUstate": ME_LIVE, "fmi2SetFMUstate": ME_LIVE, "fmi2FreeFMUstate": ME_LIVE,
    "fmi2SerializedFMUstateSize": ME_LIVE, "fmi2SerializeFMUstate": ME_LIVE, "fmi2DeSerializeFMUstate": ME_LIVE,
    "fmi2GetDirectionalDerivative": ME_GET,
    "fmi2EnterEventMode": {EVENT_MODE, CONTINUOUS_TIME_MODE},
    "fmi2NewDiscreteStates": {EVENT_MODE},
    "fmi2EnterContinuousTimeMode": {EVENT_MODE},
    "fmi2CompletedIntegratorStep": {CONTINUOUS_TIME_MODE},
    "fmi2SetTime": {EVENT_MODE, CONTINUOUS_TIME_MODE},
    "fmi2SetContinuousStates": {CONTINUOUS_TIME_MODE},
    "fmi2GetEventIndicators": ME_GET,
    "fmi2GetContinuousStates": ME_GET,
    "fmi2GetDerivatives": {EVENT_MODE, CONTINUOUS_TIME_MODE, TERMINATED, ERROR_STATE},
    "fmi2GetNominalsOfContinuousStates": {INSTANTIATED, EVENT_MODE, CONTINUOUS_TIME_MODE, TERMINATED, ERROR_STATE},
    "fmi2SetRealInputDerivatives": set(), "fmi2GetRealOutputDerivatives": set(), "fmi2DoStep": set(),
    "fmi2CancelStep": set(), "fmi2GetStatus": set(), "fmi2GetRealStatus": set(),
    "fmi2GetIntegerStatus": set(), "fmi2GetBooleanStatus": set(), "fmi2GetStringStatus": set(),
}

LOGGER = ctypes.CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p)


class Callbacks(ctypes.Structure):
    _fields_ = [("logger", LOGGER), ("allocateMemory", c_void_p), ("freeMemory", c_void_p),
                ("stepFinished", c_void_p), ("componentEnvironment", c_void_p)]


class Library:
    """The exported functions with their header signatures."""

    def __init__(self):
        self.dll = ctypes.CDLL(str(LIBRARY))
        self.errors_logged = 0

        def log(env, name, status, category, message):
            if status == ERROR:
                self.errors_logged += 1

        self._logger = LOGGER(log)
        self.callbacks = Callbacks(self._logger, None, None, None, None)
        vrs, reals, ints = POINTER(c_uint), POINTER(c_double), POINTER(c_int)
        signatures = {
            "fmi2Instantiate": ([c_char_p, c_int, c_char_p, c_char_p, c_void_p, c_int, c_int], c_void_p),
            "fmi2FreeInstance": ([c_void_p], None),
            "fmi2SetDebugLogging": ([c_void_p, c_int, c_size_t, POINTER(c_char_p)], c_int),
            "fmi2SetupExperiment": ([c_void_p, c_int, c_double, c_double, c_int, c_double], c_int),
            "fmi2GetReal": ([c_void_p, vrs, c_size_t, reals], c_int),
            "fmi2GetInteger": ([c_void_p, vrs, c_size_t, ints], c_int),
            "fmi2GetBoolean": ([c_void_p, vrs, c_size_t, ints], c_int),
            "fmi2GetString": ([c_void_p, vrs, c_size_t, POINTER(c_char_p)], c_int),
            "fmi2SetReal": ([c_void_p, vrs, c_size_t, reals], c_int),
            "fmi2SetInteger": ([c_void_p, vrs, c_size_t, ints], c_int),
            "fmi2SetBoolean": ([c_void_p, vrs, c_size_t, ints], c_int),
            "fmi2SetString": ([c_void_p, vrs, c_size_t, POINTER(c_char_p)], c_int),
            "fmi2GetFMUstate": ([c_void_p, POINTER(c_void_p)], c_int),
            "fmi2SetFMUstate": ([c_void_p, c_void_p], c_int),
            "fmi2FreeFMUstate": ([c_void_p, POINTER(c_void_p)], c_int),
            "fmi2SerializedFMUstateSize": ([c_void_p, c_void_p, POINTER(c_size_t)], c_int),
            "fmi2SerializeFMUstate": ([c_void_p, c_void_p, c_char_p, c_size_t], c_int),
            "fmi2DeSerializeFMUstate": ([c_void_p, c_char_p, c_size_t, POINTER(c_void_p)], c_int),
            "fmi2GetDirectionalDerivative": ([c_void_p, vrs, c_size_t, vrs, c_size_t, reals, reals], c_int),
            "fmi2SetRealInputDerivatives": ([c_void_p, vrs, c_size_t, ints, reals], c_int),
            "fmi2GetRealOutputDerivatives": ([c_void_p, vrs, c_size_t, ints, reals], c_int),
            "fmi2DoStep": ([c_void_p, c_double, c_double, c_int], c_int),
            "fmi2GetStatus": ([c_void_p, c_int, ints], c_int),
            "fmi2GetRealStatus": ([c_void_p, c_int, reals], c_int),
            "fmi2GetIntegerStatus": ([c_void_p, c_int, ints], c_int),
            "fmi2GetBooleanStatus": ([c_void_p, c_int, ints], c_int),
            "fmi2GetStringStatus": ([c_void_p, c_int, POINTER(c_char_p)], c_int),
            "fmi2NewDiscreteStates": ([c_void_p, c_void_p], c_int),
            "fmi2CompletedIntegratorStep": ([c_void_p, c_int, ints, ints], c_int),
            "fmi2SetTime": ([c_void_p, c_double], c_int),
            "fmi2SetContinuousStates": ([c_void_p, reals, c_size_t], c_int),
            "fmi2GetDerivatives": ([c_void_p, reals, c_size_t], c_int),
            "fmi2GetEventIndicators": ([c_void_p, reals, c_size_t], c_int),
            "fmi2GetContinuousStates": ([c_void_p, reals, c_size_t], c_int),
            "fmi2GetNominalsOfContinuousStates": ([c_void_p, reals, c_size_t], c_int),
        }
        for name in ["fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
                     "fmi2Reset", "fmi2CancelStep", "fmi2EnterEventMode", "fmi2EnterContinuousTimeMode"]:
            signatures[name] = ([c_void_p], c_int)
        for name, (args, result) in signatures.items():
            f = getattr(self.dll, name)
            f.argtypes, f.restype = args, result
            setattr(self, name, f)

    def instantiate(self, guid, name=b"instance", model_exchange=False):
        fmu_type = 0 if model_exchange else 1
        return self.fmi2Instantiate(name, fmu_type, guid.encode(), None, ctypes.addressof(self.callbacks), 0, 0)



# The QuarterCar's continuous states: 4 mechanical, 8 of the Wk comfort weighting.
QUARTER_CAR_STATES = 4 + 8


def vr_array(*vrs):
    return (c_uint * len(vrs))(*vrs)


def real_array(*values):
    return (c_double * len(values))(*values)


def int_array(*values):
    return (c_int * len(values))(*values)


def call_with_valid_arguments(lib, c, name, snapshot, nx=None):
    """Call `name` with arguments that are valid in a state that allows it (QuarterCar's
    value references and its `nx` continuous states). Returns the status. `snapshot` is
    a c_void_p slot for FMU-state calls."""
    nx = QUARTER_CAR_STATES if nx is None else nx
    zs, zr = 12, 10
    out_r, out_i, out_s = real_array(0.0), int_array(0), (c_char_p * 1)()
    if name == "fmi2SetDebugLogging":
        return lib.fmi2SetDebugLogging(c, 1, 0, None)
    if name == "fmi2SetupExperiment":
        return lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0)
    if name in ("fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
                "fmi2Reset", "fmi2CancelStep", "fmi2EnterEventMode", "fmi2EnterContinuousTimeMode"):
        return getattr(lib, name)(c)
    if name == "fmi2GetReal":
        return lib.fmi2GetReal(c, vr_array(zs), 1, out_r)
    if name in ("fmi2GetInteger", "fmi2GetBoolean"):
        return getattr(lib, name)(c, None, 0, None)  # the model has no such variables
    if name == "fmi2GetString":
        return lib.fmi2GetString(c, None, 0, None)
    if name == "fmi2SetReal":
        return lib.fmi2SetReal(c, vr_array(zr), 1, real_array(0.01))
    if name in ("fmi2SetInteger", "fmi2SetBoolean"):
        return getattr(lib, name)(c, None, 0, None)
    if name == "fmi2SetString":
        return lib.fmi2SetString(c, None, 0, None)
    if name == "fmi2GetFMUstate":
        return lib.fmi2GetFMUstate(c, byref(snapshot))
    if name == "fmi2SetFMUstate":
        lib.fmi2GetFMUstate(c, byref(snapshot))
        return lib.fmi2SetFMUstate(c, snapshot)
    if name == "fmi2FreeFMUstate":
        lib.fmi2GetFMUstate(c, byref(snapshot))
        return lib.fmi2FreeFMUstate(c, byref(snapshot))
    if name in ("fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate"):
        lib.fmi2GetFMUstate(c, byref(snapshot))
        size = c_size_t(0)
        status = lib.fmi2SerializedFMUstateSize(c, snapshot, byref(size))
        if name == "fmi2SerializedFMUstateSize":
            return status
        buffer = ctypes.create_string_buffer(size.value)
        status = lib.fmi2SerializeFMUstate(c, snapshot, buffer, size.value)
        if name == "fmi2SerializeFMUstate":
            return status
        return lib.fmi2DeSerializeFMUstate(c, buffer, size.value, byref(snapshot))
    if name == "fmi2GetDirectionalDerivative":
        return lib.fmi2GetDirectionalDerivative(c, vr_array(zs), 1, vr_array(zr), 1, real_array(1.0), out_r)
    if name == "fmi2SetRealInputDerivatives":
        return lib.fmi2SetRealInputDerivatives(c, vr_array(zr), 1, int_array(1), real_array(0.1))
    if name == "fmi2GetRealOutputDerivatives":
        return lib.fmi2GetRealOutputDerivatives(c, vr_array(zs), 1, int_array(1), out_r)
    if name == "fmi2DoStep":
        status_time = real_array(0.0)
        lib.fmi2GetRealStatus(c, 2, status_time)  # the instance's time, to step from it
        return lib.fmi2DoStep(c, status_time[0], 0.01, 1)
    if name == "fmi2GetStatus":
        return lib.fmi2GetStatus(c, 0, out_i)
    if name == "fmi2GetRealStatus":
        return lib.fmi2GetRealStatus(c, 2, out_r)
    if name == "fmi2GetIntegerStatus":
        return lib.fmi2GetIntegerStatus(c, 1, out_i)
    if name == "fmi2GetBooleanStatus":
        return lib.fmi2GetBooleanStatus(c, 3, out_i)
    if name == "fmi2GetStringStatus":
        return lib.fmi2GetStringStatus(c, 1, out_s)
    if name == "fmi2NewDiscreteStates":
        return lib.fmi2NewDiscreteStates(c, ctypes.addressof(ctypes.create_string_buffer(64)))
    if name == "fmi2CompletedIntegratorStep":
        return lib.fmi2CompletedIntegratorStep(c, 1, int_array(0), int_array(0))
    if name == "fmi2SetTime":
        return lib.fmi2SetTime(c, 0.0)
    if name == "fmi2SetContinuousStates":
        return lib.fmi2SetContinuousStates(c, real_array(*[0.0] * nx), nx)
    if name == "fmi2GetEventIndicators":
        return lib.fmi2GetEventIndicators(c, real_array(0.0), 0)
    return getattr(lib, name)(c, real_array(*[0.0] * nx), nx)


def expected_with_valid_arguments(name, state, initialized, allowed=ALLOWED):
    """The status the standard and the model description promise for a valid call."""
    if state not in allowed[name]:
        return ERROR
    if name in ("fmi2GetStatus", "fmi2GetIntegerStatus", "fmi2GetStringStatus"):
        return DISCARD  # no asynchronous step: these kinds are not provided
    if name in ("fmi2GetRealOutputDerivatives", "fmi2GetDirectionalDerivative") and not initialized \
            and state != INIT:
        return ERROR  # no model to differentiate before initialization (initialization mode makes one)
    return OK
