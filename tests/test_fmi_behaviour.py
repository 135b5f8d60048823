"""Section 4 of the QuarterCar issue through fmpy's ctypes bindings: bad input gets the
stated status and a logged message naming the problem; status getters, reset,
logging categories."""

import ctypes
import math

import pytest
import fmpy
import fmpy.validation
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions
from fmpy.fmi2 import fmi2DoStepStatus, fmi2LastSuccessfulTime, fmi2Terminated

import drive

OK, WARNING, DISCARD, ERROR, FATAL = range(5)


def status_of(call, *args):
    """The fmi2Status a call returned; fmpy raises for anything worse than a warning."""
    try:
        call(*args)
    except FMICallException as e:
        return e.status
    return OK


@pytest.fixture
def slave(quarter_car_fmu):
    s = drive.Slave(quarter_car_fmu)
    yield s
    s.close()


def initialized(s, stop=None, **params):
    drive.initialize(s, params, stop)
    return s


def errors(s):
    return [m for st, cat, m in s.messages if st == ERROR and cat == "logStatusError"]


def test_fmpy_validate_reports_no_problems(quarter_car_fmu):
    assert fmpy.validation.validate_fmu(quarter_car_fmu) == []


def test_unknown_value_reference(slave):
    initialized(slave)
    assert status_of(slave.fmu.getReal, [999]) == ERROR
    assert "unknown value reference 999" in errors(slave)[-1]


@pytest.mark.parametrize("function", ["fmi2GetReal", "fmi2SetReal"])
def test_null_array_with_positive_count(slave, function):
    initialized(slave)
    call = getattr(slave.fmu, function)
    assert status_of(call, slave.fmu.component, None, 3, None) == ERROR
    assert "NULL while nvr = 3" in errors(slave)[-1]


def test_zero_count_with_null_arrays_is_fine(slave):
    initialized(slave)
    assert status_of(slave.fmu.fmi2GetReal, slave.fmu.component, None, 0, None) == OK
    assert status_of(slave.fmu.fmi2SetReal, slave.fmu.component, None, 0, None) == OK


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_input_is_refused(slave, value):
    initialized(slave)
    assert status_of(slave.fmu.setReal, slave.refs(["zr"]), [value]) == ERROR
    assert '"zr"' in errors(slave)[-1] and "not finite" in errors(slave)[-1]


def test_refused_set_writes_none_of_its_values(slave):
    """A SetReal whose last reference is refused must not write the earlier ones:
    read them back in the error state (fmi2GetReal is allowed there)."""
    initialized(slave)
    slave.fmu.doStep(0.0, 0.01)
    watched = slave.refs(["zr", "Fa", "zs", "tire_defl"])
    before = slave.fmu.getReal(watched)
    assert status_of(slave.fmu.setReal, slave.refs(["zr", "Fa", "zs"]), [0.1, 50.0, 1.0]) == ERROR
    assert status_of(slave.fmu.doStep, 0.01, 0.01) == ERROR  # now in the error state
    assert slave.fmu.getReal(watched) == before


@pytest.mark.parametrize("name,value,expected", [
    ("zr", 0.03, lambda y: {"tire_defl": y["zu"] - 0.03, "tire_force": -160000.0 * (y["zu"] - 0.03)}),
    ("Fa", 250.0, lambda y: {"acc_s": (y["susp_force"] + 250.0) / 250.0,
                             "acc_u": (y["tire_force"] - y["susp_force"] - 250.0) / 35.0}),
])
def test_outputs_follow_a_set_input_without_a_step(slave, name, value, expected):
    """Direct-feedthrough outputs read right after fmi2SetReal reflect the new input."""
    initialized(slave)
    slave.fmu.setReal(slave.refs(["zr"]), [0.01])
    for k in range(5):
        slave.fmu.doStep(k * 0.01, 0.01)
    names = ["zs", "zu", "susp_force", "tire_force", "tire_defl", "acc_s", "acc_u"]
    old = dict(zip(names, slave.fmu.getReal(slave.refs(names))))
    slave.fmu.setReal(slave.refs([name]), [value])
    now = dict(zip(names, slave.fmu.getReal(slave.refs(names))))
    for output, want in expected(now).items():
        assert now[output] == pytest.approx(want, rel=1e-12, abs=1e-12), output
        assert now[output] != old[output], output


def test_outputs_that_overflow_are_an_error_not_ok(slave):
    """Finite inputs far out of range give infinite forces: refused, never fmi2OK."""
    initialized(slave)
    slave.fmu.setReal(slave.refs(["zr"]), [1e306])
    assert status_of(slave.fmu.getReal, slave.refs(["tire_force"])) == ERROR
    assert "not finite" in errors(slave)[-1]


def test_fixed_parameter_after_initialization(slave):
    initialized(slave)
    assert status_of(slave.fmu.setReal, slave.refs(["Ms"]), [300.0]) == ERROR
    assert '"Ms" is a fixed parameter' in errors(slave)[-1]


def test_outputs_cannot_be_set(slave):
    initialized(slave)
    assert status_of(slave.fmu.setReal, slave.refs(["zs"]), [0.1]) == ERROR
    assert '"zs" (output) cannot be set' in errors(slave)[-1]


def test_wrong_type_setter(slave):
    initialized(slave)
    assert status_of(slave.fmu.setInteger, slave.refs(["Ks"]), [1]) == ERROR
    assert '"Ks"' in errors(slave)[-1] and "is of type Real, not Integer" in errors(slave)[-1]


@pytest.mark.parametrize("name,value", [
    ("Ms", 0.0), ("Ms", -250.0), ("Mu", 0.0), ("Ks", 0.0), ("Ks", -1.0),
    ("Kt", 0.0), ("Bs", -1.0), ("Bt", -0.5),
])
def test_non_physical_parameter_refused_at_exit_initialization(slave, name, value):
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    slave.fmu.setReal(slave.refs([name]), [value])
    assert status_of(slave.fmu.exitInitializationMode) == ERROR
    message = errors(slave)[-1]
    assert message.startswith(f"fmi2ExitInitializationMode: {name}:"), message
    assert "not physical" in message


def test_call_in_wrong_state(slave):
    assert status_of(slave.fmu.doStep, 0.0, 0.01) == ERROR
    assert 'fmi2DoStep may not be called in state "instantiated"' in errors(slave)[-1]
    # An error moves the instance to its error state: further steps are refused.
    assert status_of(slave.fmu.setupExperiment) == ERROR
    assert 'state "error"' in errors(slave)[-1]


@pytest.mark.parametrize("tc,h,expected", [
    (0.0, 0.0, "must be positive and finite"),
    (0.0, -0.1, "must be positive and finite"),
    (0.0, math.nan, "must be positive and finite"),
    (0.0, math.inf, "must be positive and finite"),
    (0.25, 0.01, "does not match the instance's time 0"),
    (1e-6, 0.01, "does not match the instance's time 0"),  # beyond the 1e-9 tolerance
    (0.0, 1.5, "passes the stop time 1"),
])
def test_bad_steps_are_refused(slave, tc, h, expected):
    initialized(slave, stop=1.0)
    assert status_of(slave.fmu.doStep, tc, h) == ERROR
    assert expected in errors(slave)[-1]


def test_step_to_stop_time_within_tolerance_is_accepted(slave):
    initialized(slave, stop=1.0)
    t = 0.0
    for _ in range(10):
        assert status_of(slave.fmu.doStep, t, 0.1) == OK
        t += 0.1
    assert slave.fmu.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(1.0, abs=1e-12)


def test_parameters_beyond_any_suspension_are_refused_at_initialization_by_name(slave):
    """Ks = 1e300 is finite and positive, but no suspension is that stiff, and its
    motion would be too fast for a step's work to stay bounded: refused at
    fmi2ExitInitializationMode naming Ks and why, not reported as OK with a NaN."""
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    slave.fmu.setReal(slave.refs(["Ks", "zs0"]), [1e300, 0.01])
    assert status_of(slave.fmu.exitInitializationMode) == ERROR
    message = errors(slave)[-1]
    assert "Ks = 1e300" in message and "fastest motion" in message, message
    # Getters stay usable in the error state, for diagnosis; steps are refused.
    assert status_of(slave.fmu.getReal, slave.refs(["Ks"])) == OK
    assert status_of(slave.fmu.doStep, 0.0, 0.01) == ERROR


def test_higher_order_input_derivative_is_refused(slave):
    initialized(slave)
    assert status_of(slave.fmu.setRealInputDerivatives, slave.refs(["zr"]), [2], [1.0]) == ERROR
    assert "order 2" in errors(slave)[-1] and '"zr"' in errors(slave)[-1]


def test_input_derivative_of_non_input_is_refused(slave):
    initialized(slave)
    assert status_of(slave.fmu.setRealInputDerivatives, slave.refs(["Ks"]), [1], [1.0]) == ERROR
    assert '"Ks" is not an input' in errors(slave)[-1]


def test_status_getters(slave):
    initialized(slave)
    slave.fmu.doStep(0.0, 0.25)
    slave.fmu.doStep(0.25, 0.25)
    assert slave.fmu.getRealStatus(fmi2LastSuccessfulTime) == 0.5
    assert slave.fmu.getBooleanStatus(fmi2Terminated) is False
    assert status_of(slave.fmu.getStatus, fmi2DoStepStatus) == DISCARD
    assert status_of(slave.fmu.getRealStatus, fmi2Terminated) == DISCARD
    # Discard is not an error: the instance still steps.
    assert status_of(slave.fmu.doStep, 0.5, 0.25) == OK


def test_cancel_step_is_an_error(slave):
    initialized(slave)
    assert status_of(slave.fmu.cancelStep) == ERROR
    assert "synchronous" in errors(slave)[-1]


def test_model_exchange_functions_on_a_co_simulation_instance_say_why(slave):
    initialized(slave)
    enter_event_mode = slave.fmu.dll.fmi2EnterEventMode
    enter_event_mode.argtypes = [ctypes.c_void_p]
    assert enter_event_mode(slave.fmu.component) == ERROR
    assert "fmi2EnterEventMode is a Model Exchange function; this instance is for Co-Simulation" \
        in errors(slave)[-1]


def test_reset_gives_the_same_results_as_a_fresh_instance(slave):
    def run():
        initialized(slave, Bs=1200.0)
        outputs = []
        t = 0.0
        for k in range(50):
            slave.fmu.setReal(slave.refs(["zr"]), [0.02 if k >= 5 else 0.0])
            slave.fmu.doStep(t, 0.01)
            t += 0.01
            outputs.append(slave.fmu.getReal(slave.refs(["zs", "zu", "acc_s"])))
        return outputs

    first = run()
    slave.fmu.terminate()
    slave.fmu.reset()
    # Right after reset the parameters are back at their start values.
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    assert slave.fmu.getReal(slave.refs(["Bs"])) == [1500.0]
    slave.fmu.reset()
    assert run() == first


def test_terminated_instance_refuses_steps(slave):
    initialized(slave)
    slave.fmu.terminate()
    assert status_of(slave.fmu.doStep, 0.0, 0.01) == ERROR
    # The refused step moved the instance to its error state; terminating again is refused.
    assert status_of(slave.fmu.terminate) == ERROR


def test_wrong_guid_and_unknown_interface_are_refused(quarter_car_fmu, tmp_path):
    md = fmpy.read_model_description(quarter_car_fmu)
    fmpy.extract(quarter_car_fmu, str(tmp_path))

    def make(guid):
        return FMU2Slave(guid=guid, unzipDirectory=str(tmp_path), modelIdentifier="QuarterCar", instanceName="x")

    logged = []
    callbacks = drive.logging_callbacks(logged)

    wrong = make("{00000000-0000-0000-0000-000000000000}")
    with pytest.raises(Exception, match="Failed to instantiate"):
        wrong.instantiate(callbacks=callbacks)
    assert "matches no model" in logged[-1][2] and md.guid in logged[-1][2]
    wrong.freeLibrary()

    fmu = make(md.guid)
    instantiate = fmu.dll.fmi2Instantiate
    instantiate.restype = ctypes.c_void_p
    instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                            ctypes.c_void_p, ctypes.c_int, ctypes.c_int]
    assert instantiate(b"other", 2, md.guid.encode(), None, ctypes.addressof(callbacks), 0, 0) is None
    assert "fmuType 2 is neither fmi2ModelExchange nor fmi2CoSimulation" in logged[-1][2]
    free = fmu.dll.fmi2FreeInstance
    free.argtypes = [ctypes.c_void_p]
    model_exchange = instantiate(b"me", 0, md.guid.encode(), None, ctypes.addressof(callbacks), 0, 0)
    assert model_exchange is not None
    free(model_exchange)
    # NULL resource location and NULL callbacks are tolerated.
    component = instantiate(b"cs", 1, md.guid.encode(), None, None, 0, 0)
    assert component is not None
    free(component)
    # A NULL instance name is refused.
    assert instantiate(None, 1, md.guid.encode(), None, ctypes.addressof(callbacks), 0, 0) is None
    assert "instanceName is NULL" in logged[-1][2]
    fmu.freeLibrary()
    drive.forget_callbacks(callbacks)


def test_null_logger_is_tolerated(quarter_car_fmu, tmp_path):
    md = fmpy.read_model_description(quarter_car_fmu)
    d = str(tmp_path)
    fmpy.extract(quarter_car_fmu, d)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="QuarterCar", instanceName="quiet")
    fmu.instantiate(callbacks=fmi2CallbackFunctions())  # every callback NULL
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    assert status_of(fmu.getReal, [999]) == ERROR  # logged to nobody, no crash
    fmu.freeInstance()


def test_debug_logging_honours_categories(quarter_car_fmu):
    s = drive.Slave(quarter_car_fmu)
    try:
        s.fmu.setDebugLogging(True, ["logCalls"])
        initialized(s)
        calls = [m for st, cat, m in s.messages if cat == "logCalls"]
        assert "fmi2EnterInitializationMode" in calls and "fmi2ExitInitializationMode" in calls
        s.fmu.setDebugLogging(False, ["logCalls", "logStatusError"])
        n = len(s.messages)
        assert status_of(s.fmu.getReal, [999]) == ERROR
        assert len(s.messages) == n  # error category switched off: nothing logged
    finally:
        s.close()
    s = drive.Slave(quarter_car_fmu)
    try:
        assert status_of(s.fmu.setDebugLogging, True, ["logNonsense"]) == ERROR
        assert 'unknown log category "logNonsense"' in errors(s)[-1]
    finally:
        s.close()


def test_every_log_uses_a_declared_category(quarter_car_fmu, quarter_car_description):
    declared = {c.name for c in quarter_car_description.logCategories}
    s = drive.Slave(quarter_car_fmu, logging_on=True)
    try:
        initialized(s)
        status_of(s.fmu.getReal, [999])
        assert s.messages
        assert {cat for _, cat, _ in s.messages} <= declared
    finally:
        s.close()
