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
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(lambda n, s: None)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(lambda p: None)
        addLoggerProxy(ctypes.byref(self.callbacks))  # formats "%s" with its argument
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)

    def _log(self, env, name, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))

    def refs(self, names):
        return [self.vr[n] for n in names]

    def close(self):
        try:
            self.fmu.freeInstance()
        finally:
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
