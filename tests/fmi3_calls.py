"""ctypes bindings to the FMI 3.0 side of the built library and the FMI 3.0 state
machines, written from the standard's tables (Co-Simulation without event mode, section
4.2; Model Exchange, section 3.2) independently of the Rust code. Reads in the error
state are allowed for diagnosis, as in FMI 2.0; functions this FMU does not offer are
allowed nowhere."""

import ctypes
from ctypes import POINTER, byref, c_char_p, c_double, c_int, c_size_t, c_uint32, c_uint8, c_void_p

from conftest import LIBRARY
from fmi_calls import ERROR, INIT, INSTANTIATED, OK, TERMINATED, ERROR_STATE

STEP_MODE, EVENT_MODE, CONTINUOUS_TIME_MODE = "step mode", "event mode", "continuous-time mode"
CS_LIVE = {INSTANTIATED, INIT, STEP_MODE, TERMINATED, ERROR_STATE}
ME_LIVE = {INSTANTIATED, INIT, EVENT_MODE, CONTINUOUS_TIME_MODE, TERMINATED, ERROR_STATE}
CS_GET = {INIT, STEP_MODE, TERMINATED, ERROR_STATE}
ME_GET = {INIT, EVENT_MODE, CONTINUOUS_TIME_MODE, TERMINATED, ERROR_STATE}

NEVER = ["fmi3EnterConfigurationMode", "fmi3ExitConfigurationMode", "fmi3EvaluateDiscreteStates",
         "fmi3EnterStepMode", "fmi3GetNumberOfVariableDependencies", "fmi3ActivateModelPartition"]

COMMON = ["fmi3SetDebugLogging", "fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3Terminate",
          "fmi3Reset", "fmi3GetFloat64", "fmi3GetInt32", "fmi3GetBoolean", "fmi3GetTime", "fmi3SetFloat64",
          "fmi3SetInt32", "fmi3SetBoolean", "fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState",
          "fmi3SerializedFMUStateSize", "fmi3SerializeFMUState", "fmi3DeserializeFMUState",
          "fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative"]
CS_ONLY = ["fmi3DoStep", "fmi3GetOutputDerivatives"]
ME_ONLY = ["fmi3EnterEventMode", "fmi3UpdateDiscreteStates", "fmi3EnterContinuousTimeMode",
           "fmi3CompletedIntegratorStep", "fmi3SetTime", "fmi3SetContinuousStates",
           "fmi3GetContinuousStateDerivatives", "fmi3GetEventIndicators", "fmi3GetContinuousStates",
           "fmi3GetNominalsOfContinuousStates", "fmi3GetNumberOfContinuousStates", "fmi3GetNumberOfEventIndicators"]
FUNCTIONS = COMMON + CS_ONLY + ME_ONLY + NEVER

# "fmi3GetTime" is fmi3GetFloat64 of the independent variable.
ALLOWED_CS = {name: set() for name in FUNCTIONS}
ALLOWED_CS.update({
    "fmi3SetDebugLogging": CS_LIVE, "fmi3Reset": CS_LIVE,
    "fmi3EnterInitializationMode": {INSTANTIATED}, "fmi3ExitInitializationMode": {INIT},
    "fmi3Terminate": {STEP_MODE},
    **{name: CS_GET for name in ["fmi3GetFloat64", "fmi3GetInt32", "fmi3GetBoolean", "fmi3GetTime",
                                 "fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative"]},
    **{name: {INSTANTIATED, INIT, STEP_MODE} for name in ["fmi3SetFloat64", "fmi3SetInt32", "fmi3SetBoolean"]},
    **{name: CS_LIVE for name in ["fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState",
                                  "fmi3SerializedFMUStateSize", "fmi3SerializeFMUState",
                                  "fmi3DeserializeFMUState"]},
    "fmi3DoStep": {STEP_MODE},
    "fmi3GetOutputDerivatives": {STEP_MODE, TERMINATED, ERROR_STATE},
})

ALLOWED_ME = {name: set() for name in FUNCTIONS}
ALLOWED_ME.update({
    "fmi3SetDebugLogging": ME_LIVE, "fmi3Reset": ME_LIVE,
    "fmi3EnterInitializationMode": {INSTANTIATED}, "fmi3ExitInitializationMode": {INIT},
    "fmi3Terminate": {EVENT_MODE, CONTINUOUS_TIME_MODE},
    **{name: ME_GET for name in ["fmi3GetFloat64", "fmi3GetInt32", "fmi3GetBoolean", "fmi3GetTime",
                                 "fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative",
                                 "fmi3GetEventIndicators", "fmi3GetContinuousStates"]},
    **{name: {INSTANTIATED, INIT, EVENT_MODE, CONTINUOUS_TIME_MODE}
       for name in ["fmi3SetFloat64", "fmi3SetInt32", "fmi3SetBoolean"]},
    **{name: ME_LIVE for name in ["fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState",
                                  "fmi3SerializedFMUStateSize", "fmi3SerializeFMUState",
                                  "fmi3DeserializeFMUState", "fmi3GetNumberOfContinuousStates",
                                  "fmi3GetNumberOfEventIndicators"]},
    "fmi3EnterEventMode": {CONTINUOUS_TIME_MODE},
    "fmi3UpdateDiscreteStates": {EVENT_MODE},
    "fmi3EnterContinuousTimeMode": {EVENT_MODE},
    "fmi3CompletedIntegratorStep": {CONTINUOUS_TIME_MODE},
    "fmi3SetTime": {EVENT_MODE, CONTINUOUS_TIME_MODE},
    "fmi3SetContinuousStates": {CONTINUOUS_TIME_MODE},
    "fmi3GetContinuousStateDerivatives": {EVENT_MODE, CONTINUOUS_TIME_MODE, TERMINATED, ERROR_STATE},
    "fmi3GetNominalsOfContinuousStates": {INSTANTIATED, EVENT_MODE, CONTINUOUS_TIME_MODE, TERMINATED, ERROR_STATE},
})

LOG_MESSAGE = ctypes.CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)


class Library3:
    """The FMI 3.0 exports with their header signatures; counts the errors logged."""

    def __init__(self):
        self.dll = ctypes.CDLL(str(LIBRARY))
        self.errors_logged = 0

        def log(env, status, category, message):
            if status == ERROR:
                self.errors_logged += 1

        self._log = LOG_MESSAGE(log)
        vrs, reals, bools = POINTER(c_uint32), POINTER(c_double), POINTER(c_uint8)
        instance = [c_void_p]
        signatures = {
            "fmi3InstantiateCoSimulation": ([c_char_p, c_char_p, c_char_p, c_uint8, c_uint8, c_uint8, c_uint8,
                                             vrs, c_size_t, c_void_p, LOG_MESSAGE, c_void_p], c_void_p),
            "fmi3InstantiateModelExchange": ([c_char_p, c_char_p, c_char_p, c_uint8, c_uint8, c_void_p,
                                              LOG_MESSAGE], c_void_p),
            "fmi3FreeInstance": (instance, None),
            "fmi3SetDebugLogging": (instance + [c_uint8, c_size_t, POINTER(c_char_p)], c_int),
            "fmi3EnterInitializationMode": (instance + [c_uint8, c_double, c_double, c_uint8, c_double], c_int),
            "fmi3GetFloat64": (instance + [vrs, c_size_t, reals, c_size_t], c_int),
            "fmi3SetFloat64": (instance + [vrs, c_size_t, reals, c_size_t], c_int),
            "fmi3GetInt32": (instance + [vrs, c_size_t, POINTER(ctypes.c_int32), c_size_t], c_int),
            "fmi3SetInt32": (instance + [vrs, c_size_t, POINTER(ctypes.c_int32), c_size_t], c_int),
            "fmi3GetBoolean": (instance + [vrs, c_size_t, bools, c_size_t], c_int),
            "fmi3SetBoolean": (instance + [vrs, c_size_t, bools, c_size_t], c_int),
            "fmi3GetFMUState": (instance + [POINTER(c_void_p)], c_int),
            "fmi3SetFMUState": (instance + [c_void_p], c_int),
            "fmi3FreeFMUState": (instance + [POINTER(c_void_p)], c_int),
            "fmi3SerializedFMUStateSize": (instance + [c_void_p, POINTER(c_size_t)], c_int),
            "fmi3SerializeFMUState": (instance + [c_void_p, c_char_p, c_size_t], c_int),
            "fmi3DeserializeFMUState": (instance + [c_char_p, c_size_t, POINTER(c_void_p)], c_int),
            "fmi3GetDirectionalDerivative": (instance + [vrs, c_size_t, vrs, c_size_t, reals, c_size_t, reals,
                                                         c_size_t], c_int),
            "fmi3GetAdjointDerivative": (instance + [vrs, c_size_t, vrs, c_size_t, reals, c_size_t, reals,
                                                     c_size_t], c_int),
            "fmi3DoStep": (instance + [c_double, c_double, c_uint8, bools, bools, bools, reals], c_int),
            "fmi3GetOutputDerivatives": (instance + [vrs, c_size_t, POINTER(ctypes.c_int32), reals, c_size_t],
                                         c_int),
            "fmi3UpdateDiscreteStates": (instance + [bools, bools, bools, bools, bools, reals], c_int),
            "fmi3CompletedIntegratorStep": (instance + [c_uint8, bools, bools], c_int),
            "fmi3SetTime": (instance + [c_double], c_int),
            "fmi3SetContinuousStates": (instance + [reals, c_size_t], c_int),
            "fmi3GetContinuousStateDerivatives": (instance + [reals, c_size_t], c_int),
            "fmi3GetEventIndicators": (instance + [reals, c_size_t], c_int),
            "fmi3GetContinuousStates": (instance + [reals, c_size_t], c_int),
            "fmi3GetNominalsOfContinuousStates": (instance + [reals, c_size_t], c_int),
            "fmi3GetNumberOfContinuousStates": (instance + [POINTER(c_size_t)], c_int),
            "fmi3GetNumberOfEventIndicators": (instance + [POINTER(c_size_t)], c_int),
            "fmi3GetNumberOfVariableDependencies": (instance + [c_uint32, POINTER(c_size_t)], c_int),
            "fmi3ActivateModelPartition": (instance + [c_uint32, c_double], c_int),
        }
        for name in ["fmi3ExitInitializationMode", "fmi3Terminate", "fmi3Reset", "fmi3EnterEventMode",
                     "fmi3EnterContinuousTimeMode", "fmi3EnterConfigurationMode", "fmi3ExitConfigurationMode",
                     "fmi3EvaluateDiscreteStates", "fmi3EnterStepMode"]:
            signatures[name] = (instance, c_int)
        for name, (args, result) in signatures.items():
            f = getattr(self.dll, name)
            f.argtypes, f.restype = args, result
            setattr(self, name, f)

    def instantiate(self, token, name=b"instance", model_exchange=False):
        if model_exchange:
            return self.fmi3InstantiateModelExchange(name, token.encode(), None, 0, 0, None, self._log)
        return self.fmi3InstantiateCoSimulation(name, token.encode(), None, 0, 0, 0, 0, None, 0, None,
                                                self._log, None)



# The QuarterCar's continuous states: 4 mechanical, 8 of the Wk comfort weighting.
QUARTER_CAR_STATES = 4 + 8


def vrs(*values):
    return (c_uint32 * len(values))(*values)


def reals(*values):
    return (c_double * len(values))(*values)


def bools(n):
    return (c_uint8 * n)()


def call_with_valid_arguments(lib, c, name, snapshot, time_vr, nx=None):
    """Call `name` with arguments valid in a state that allows it (QuarterCar's value
    references, its `nx` states). `snapshot` is a c_void_p slot for FMU-state calls."""
    nx = QUARTER_CAR_STATES if nx is None else nx
    zs, zr = 12, 10
    out = reals(0.0)
    simple = ["fmi3ExitInitializationMode", "fmi3Terminate", "fmi3Reset", "fmi3EnterEventMode",
              "fmi3EnterContinuousTimeMode", "fmi3EnterConfigurationMode", "fmi3ExitConfigurationMode",
              "fmi3EvaluateDiscreteStates", "fmi3EnterStepMode"]
    if name in simple:
        return getattr(lib, name)(c)
    if name == "fmi3SetDebugLogging":
        return lib.fmi3SetDebugLogging(c, 1, 0, None)
    if name == "fmi3EnterInitializationMode":
        return lib.fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0)
    if name == "fmi3GetFloat64":
        return lib.fmi3GetFloat64(c, vrs(zs), 1, out, 1)
    if name == "fmi3GetTime":
        return lib.fmi3GetFloat64(c, vrs(time_vr), 1, out, 1)
    if name == "fmi3SetFloat64":
        return lib.fmi3SetFloat64(c, vrs(zr), 1, reals(0.01), 1)
    if name in ("fmi3GetInt32", "fmi3SetInt32", "fmi3GetBoolean", "fmi3SetBoolean"):
        return getattr(lib, name)(c, None, 0, None, 0)  # QuarterCar has no such variables
    if name == "fmi3GetFMUState":
        return lib.fmi3GetFMUState(c, byref(snapshot))
    if name == "fmi3SetFMUState":
        lib.fmi3GetFMUState(c, byref(snapshot))
        return lib.fmi3SetFMUState(c, snapshot)
    if name == "fmi3FreeFMUState":
        lib.fmi3GetFMUState(c, byref(snapshot))
        return lib.fmi3FreeFMUState(c, byref(snapshot))
    if name in ("fmi3SerializedFMUStateSize", "fmi3SerializeFMUState", "fmi3DeserializeFMUState"):
        lib.fmi3GetFMUState(c, byref(snapshot))
        size = c_size_t(0)
        status = lib.fmi3SerializedFMUStateSize(c, snapshot, byref(size))
        if name == "fmi3SerializedFMUStateSize":
            return status
        buffer = ctypes.create_string_buffer(size.value)
        status = lib.fmi3SerializeFMUState(c, snapshot, buffer, size.value)
        if name == "fmi3SerializeFMUState":
            return status
        return lib.fmi3DeserializeFMUState(c, buffer, size.value, byref(snapshot))
    if name in ("fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative"):
        return getattr(lib, name)(c, vrs(zs), 1, vrs(zr), 1, reals(1.0), 1, out, 1)
    if name == "fmi3DoStep":
        now = reals(0.0)
        lib.fmi3GetFloat64(c, vrs(time_vr), 1, now, 1)  # step from the instance's time
        return lib.fmi3DoStep(c, now[0], 0.01, 1, bools(1), bools(1), bools(1), reals(0.0))
    if name == "fmi3GetOutputDerivatives":
        return lib.fmi3GetOutputDerivatives(c, vrs(zs), 1, (ctypes.c_int32 * 1)(1), out, 1)
    if name == "fmi3UpdateDiscreteStates":
        return lib.fmi3UpdateDiscreteStates(c, bools(1), bools(1), bools(1), bools(1), bools(1), reals(0.0))
    if name == "fmi3CompletedIntegratorStep":
        return lib.fmi3CompletedIntegratorStep(c, 1, bools(1), bools(1))
    if name == "fmi3SetTime":
        return lib.fmi3SetTime(c, 0.0)
    if name == "fmi3SetContinuousStates":
        return lib.fmi3SetContinuousStates(c, reals(*[0.0] * nx), nx)
    if name == "fmi3GetEventIndicators":
        return lib.fmi3GetEventIndicators(c, reals(0.0), 0)
    if name in ("fmi3GetNumberOfContinuousStates", "fmi3GetNumberOfEventIndicators"):
        return getattr(lib, name)(c, byref(c_size_t(99)))
    if name == "fmi3GetNumberOfVariableDependencies":
        return lib.fmi3GetNumberOfVariableDependencies(c, zs, byref(c_size_t(0)))
    if name == "fmi3ActivateModelPartition":
        return lib.fmi3ActivateModelPartition(c, 0, 0.0)
    return getattr(lib, name)(c, reals(*[0.0] * nx), nx)


def expected_with_valid_arguments(name, state, initialized, allowed):
    """The status the standard and the model description promise for a valid call."""
    if state not in allowed[name]:
        return ERROR
    if name in ("fmi3GetOutputDerivatives", "fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative") \
            and not initialized and state != INIT:
        return ERROR  # no model to differentiate before initialization (initialization mode makes one)
    return OK
