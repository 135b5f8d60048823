"""Drive an FMU step by step through fmpy's low-level FMU2Slave API, as a master
does: set inputs (and optionally their derivatives), fmi2DoStep, read outputs."""

import ctypes
import shutil
import tempfile

import numpy as np
import fmpy
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.fmi2 import fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE
from fmpy.logging import addLoggerProxy


# fmpy's logger proxy (which formats the FMU's "%s" with its argument) keeps ONE
# Python logger in a global of its native library: every addLoggerProxy call replaces
# it, for every FMU instantiated with the proxy. A logger that belongs to one instance
# would be called for all of them, and would crash the process once garbage-collected.
# So one logger lives for the whole process and routes each message by the instance's
# componentEnvironment to that instance's list (unknown environments are printed, as
# fmpy's own logger does).
_MESSAGES = {}
_NEXT_ENVIRONMENT = [1]


def _route(env, name, status, category, message):
    entry = (status, category.decode(), message.decode())
    messages = _MESSAGES.get(env)
    if messages is None:
        print(f"[{status}] {entry[2]}")
    else:
        messages.append(entry)


_LOGGER = fmi2CallbackLoggerTYPE(_route)
_ALLOCATE = fmi2CallbackAllocateMemoryTYPE(lambda n, s: None)
_FREE = fmi2CallbackFreeMemoryTYPE(lambda p: None)


def logging_callbacks(messages):
    """FMI 2.0 callbacks whose logged messages, as (status, category, message), are
    appended to `messages`; release them with `forget_callbacks` when done."""
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _LOGGER
    callbacks.allocateMemory = _ALLOCATE
    callbacks.freeMemory = _FREE
    environment = _NEXT_ENVIRONMENT[0]
    _NEXT_ENVIRONMENT[0] += 1
    callbacks.componentEnvironment = environment
    _MESSAGES[environment] = messages
    addLoggerProxy(ctypes.byref(callbacks))
    return callbacks


def forget_callbacks(callbacks):
    _MESSAGES.pop(callbacks.componentEnvironment, None)


class Slave:
    """An extracted FMU instance that records every logged message."""

    def __init__(self, fmu_path, instance_name="instance", logging_on=False):
        self.description = fmpy.read_model_description(fmu_path)
        self.vr = {v.name: v.valueReference for v in self.description.modelVariables}
        self.unzipdir = tempfile.mkdtemp(prefix="fmu-")
        fmpy.extract(fmu_path, self.unzipdir)
        self.messages = []
        self.fmu = FMU2Slave(
            guid=self.description.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.callbacks = logging_callbacks(self.messages)
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)

    def refs(self, names):
        return [self.vr[n] for n in names]

    def close(self):
        try:
            self.fmu.freeInstance()
        finally:
            forget_callbacks(self.callbacks)
            shutil.rmtree(self.unzipdir, ignore_errors=True)


def initialize(slave, params=None, stop=None):
    """Set up at t = 0, set parameters in initialization mode, end initialization."""
    fmu = slave.fmu
    fmu.setupExperiment(startTime=0.0, stopTime=stop)
    fmu.enterInitializationMode()
    set_parameters(slave, params or {})
    fmu.exitInitializationMode()
    return fmu


def set_parameters(slave, params):
    """Set each parameter with the setter of its declared type."""
    for name, value in params.items():
        kind = slave.description.modelVariables[slave.vr[name]].type
        setter = {"Integer": slave.fmu.setInteger, "Boolean": slave.fmu.setBoolean}.get(kind, slave.fmu.setReal)
        setter(slave.refs([name]), [value])


def refusal(fmu_path, params):
    """The error message logged when initialization ends with these parameters (and
    fails: the FMU must refuse them)."""
    slave = Slave(fmu_path)
    try:
        fmu = slave.fmu
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        set_parameters(slave, params)
        try:
            fmu.exitInitializationMode()
        except Exception:
            return [m for status, _, m in slave.messages if status == 3][-1]
        raise AssertionError(f"{fmu_path} accepted {params}")
    finally:
        slave.close()


def run(fmu_path, params, grid, zr, zr_slope=None, fa=None, outputs=("zs", "zu", "vs", "vu", "acc_s")):
    """Step on `grid` with zr (and Fa) set at each point; with `zr_slope` also set
    the input derivative. Returns output arrays sampled at the grid points."""
    slave = Slave(fmu_path)
    try:
        fmu = slave.fmu
        fmu.setupExperiment(startTime=grid[0], stopTime=grid[-1])
        fmu.enterInitializationMode()
        for name, value in params.items():
            fmu.setReal(slave.refs([name]), [value])
        fa = np.zeros(len(grid)) if fa is None else fa
        in_refs = slave.refs(["zr", "Fa"])
        fmu.setReal(in_refs, [zr[0], fa[0]])
        fmu.exitInitializationMode()
        out_refs = slave.refs(outputs)
        result = np.empty((len(grid), len(outputs)))
        result[0] = fmu.getReal(out_refs)
        for k in range(len(grid) - 1):
            fmu.setReal(in_refs, [zr[k], fa[k]])
            if zr_slope is not None:
                fmu.setRealInputDerivatives(slave.refs(["zr"]), [1], [zr_slope[k]])
            fmu.doStep(currentCommunicationPoint=grid[k], communicationStepSize=grid[k + 1] - grid[k])
            result[k + 1] = fmu.getReal(out_refs)
        fmu.terminate()
        return {name: result[:, i] for i, name in enumerate(outputs)}
    finally:
        slave.close()


def run_held(fmu_path, params, grid, inputs, outputs):
    """Step on the grid with each input (name -> array over the grid) held over each
    step, after setting `params` in initialization mode; the outputs at the grid points
    as name -> array."""
    slave = Slave(fmu_path)
    try:
        fmu = slave.fmu
        fmu.setupExperiment(startTime=grid[0], stopTime=grid[-1])
        fmu.enterInitializationMode()
        set_parameters(slave, params)
        names = list(inputs)
        refs = slave.refs(names)
        fmu.setReal(refs, [inputs[n][0] for n in names])
        fmu.exitInitializationMode()
        out_refs = slave.refs(outputs)
        rows = [fmu.getReal(out_refs)]
        for k in range(len(grid) - 1):
            fmu.setReal(refs, [inputs[n][k] for n in names])
            fmu.doStep(currentCommunicationPoint=grid[k], communicationStepSize=grid[k + 1] - grid[k])
            rows.append(fmu.getReal(out_refs))
        rows = np.array(rows)
        return {name: rows[:, i] for i, name in enumerate(outputs)}
    finally:
        slave.close()
