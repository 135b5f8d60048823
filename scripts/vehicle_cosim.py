"""Run an SSP system of FMUs (default: target/ssp/Vehicle.ssp, the FullCar cut at its
suspension mounts) under a small fmpy master or under libcosim, into a CSV with one
row per output interval from t = 0 and a column COMPONENT.OUTPUT for every output.

The fmpy master (`run_fmpy`, short enough to copy) reads the components, parameter
bindings and connections from the SSD. At each communication point it passes every
connected output to its input until nothing changes (the Corners' F_mount depends
directly on the mount motion, so two passes settle it), with --derivatives also every
output's time derivative (fmi2GetRealOutputDerivatives) to the connected input
(fmi2SetRealInputDerivatives), then steps every FMU. libcosim runs the same file with
its fixed-step algorithm (values only).

Every argument is checked before the run: parameter names against the components'
model descriptions, their values by initializing the system once."""

import argparse
import csv
import pathlib
import shutil
import sys
import tempfile
import zipfile

import numpy as np

from cosim import (SSP_DIR, Progress, Slave, UsageError, add_run_arguments, check_run, libcosim_initial_value,
                   libcosim_rows, parameters_of, parse_value)
import script_cli

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_SSP = SSP_DIR / "Vehicle.ssp"
DEFAULT_OUT = ROOT / "target" / "cosim" / "vehicle.csv"
MAX_PASSES = 10


def fail(message):
    script_cli.fail("vehicle-cosim", message)


def guard(slave, function, *args):
    """Call an fmpy function of `slave`; an FMU error becomes a one-line UsageError
    with the FMU's own message."""
    from fmpy.fmi1 import FMICallException

    try:
        return function(*args)
    except FMICallException:
        raise UsageError(slave.refusal()) from None


def read_system(ssp):
    """Components {name: (fmu resource, {parameter: value})} and connections
    [(from component, output, to component, input)] of an SSP archive."""
    from fmpy.ssp.ssd import read_ssd

    try:
        ssd = read_ssd(str(ssp), validate=True)
    except Exception as e:  # noqa: BLE001 - any reason the file is not an SSP
        raise UsageError(f"{ssp} is not a valid SSP archive: {str(e).splitlines()[0]}") from None
    components = {}
    for element in ssd.system.elements:
        values = {}
        for binding in element.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    values[p.name] = int(p.value) if p.type == "Integer" else float(p.value)
        components[element.name] = (element.source, values)
    connections = [(c.startElement, c.startConnector, c.endElement, c.endConnector)
                   for c in ssd.system.connections]
    return components, connections


def fmpy_bindings(ssp):
    """The SSD's own parameter bindings as the one parameter set fmpy's simulate_ssp
    takes (it reads the bindings but applies only the set it is given)."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    components, _ = read_system(ssp)
    return ParameterSet(name="bindings", parameters=[
        Parameter(name=f"{c}.{n}", type="Real", value=str(v))
        for c, (_, values) in components.items() for n, v in values.items()])


class System:
    """The components of an SSP instantiated with fmpy and initialized: bound parameters,
    then `overrides` {component: {name: value}}, then the inputs settled."""

    def __init__(self, ssp, overrides, stop):
        self.components, self.connections = read_system(ssp)
        self.dir = tempfile.mkdtemp(prefix="vehicle-cosim-")
        self.slaves = {}
        try:
            with zipfile.ZipFile(ssp) as archive:
                archive.extractall(self.dir)
            for name, (source, values) in self.components.items():
                self.slaves[name] = Slave(pathlib.Path(self.dir) / source, name)
            for name, slave in self.slaves.items():
                slave.start({**self.components[name][1], **overrides.get(name, {})}, stop)
            self.settle()
            for slave in self.slaves.values():
                slave.exit_initialization()
            self.settle()
        except BaseException:
            self.close()
            raise

    def settle(self, derivatives=False):
        """Pass outputs (and with `derivatives` their first derivatives) to the connected
        inputs until a pass changes nothing."""
        for _ in range(MAX_PASSES):
            changed = False
            for source, output, target, input_ in self.connections:
                a, b = self.slaves[source], self.slaves[target]
                value = guard(a, a.fmu.getReal, [a.vr[output]])
                if guard(b, b.fmu.getReal, [b.vr[input_]]) != value:
                    guard(b, b.fmu.setReal, [b.vr[input_]], value)
                    changed = True
            if not changed:
                break
        else:
            raise UsageError(f"the connections did not settle in {MAX_PASSES} passes (an algebraic loop?)")
        if derivatives:
            slopes = {}
            for _ in range(MAX_PASSES):
                changed = False
                for source, output, target, input_ in self.connections:
                    a, b = self.slaves[source], self.slaves[target]
                    slope = guard(a, a.fmu.getRealOutputDerivatives, [a.vr[output]], [1])[0]
                    if slopes.get((target, input_)) != slope:
                        guard(b, b.fmu.setRealInputDerivatives, [b.vr[input_]], [1], [slope])
                        slopes[(target, input_)] = slope
                        changed = True
                if not changed:
                    break

    def outputs(self):
        """[(component, output name)] of every output, in component order."""
        return [(name, v.name) for name, slave in self.slaves.items()
                for v in slave.description.modelVariables if v.causality == "output"]

    def row(self, t, outputs):
        return [t] + [self.slaves[c].fmu.getReal([self.slaves[c].vr[v]])[0] for c, v in outputs]

    def close(self):
        for slave in self.slaves.values():
            slave.close()
        shutil.rmtree(self.dir, ignore_errors=True)


def run_fmpy(ssp, overrides, stop, step, derivatives=False, every=1):
    """The fmpy master: settle the connections, step every FMU, one row each `every`
    steps. Returns (header, rows)."""
    system = System(ssp, overrides, stop)
    progress = Progress(stop)
    try:
        outputs = system.outputs()
        rows = [system.row(0.0, outputs)]
        for k in range(int(round(stop / step))):
            system.settle(derivatives)
            for slave in system.slaves.values():
                guard(slave, slave.fmu.doStep, k * step, step)
            if (k + 1) % every == 0:
                rows.append(system.row((k + 1) * step, outputs))
                progress.update((k + 1) * step)
        return ["time"] + [f"{c}.{v}" for c, v in outputs], np.array(rows)
    finally:
        progress.done()
        system.close()


def run_libcosim(ssp, overrides, stop, step, first, every=1):
    """The same SSP under libcosim (values only). The t = 0 row is `first`, read from
    the same system initialized by the fmpy master: libcosim observes after steps."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=int(round(step * 1e9)))
    indices = {s.name.decode(): s.index for s in execution.slave_infos()}
    refs = {name: {v.name.decode(): v.reference for v in execution.slave_variables(index)}
            for name, index in indices.items()}
    components, _ = read_system(ssp)
    for component, values in overrides.items():
        kinds = parameters_of(pathlib.Path(components[component][0]).stem)
        for name, value in values.items():
            libcosim_initial_value(execution, indices[component], refs[component][name], kinds[name], value,
                                   f"{component}.{name}")
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    header, first_row = first
    columns = [tuple(h.split(".", 1)) for h in header[1:]]

    def read():
        return [observer.last_real_values(indices[c], [refs[c][v]])[0] for c, v in columns]

    return header, libcosim_rows(execution, stop, step, every, first_row, read)


def parse_overrides(pairs, components):
    """COMPONENT.NAME=VALUE pairs {component: {name: value}}, checked against each
    component's parameters and their types."""
    overrides = {}
    for pair in pairs or []:
        path, sep, text = pair.partition("=")
        component, dot, name = path.partition(".")
        if not sep or not dot:
            raise UsageError(f"--param {pair}: expected COMPONENT.NAME=VALUE")
        if component not in components:
            raise UsageError(f"--param {path}: the system has no component \"{component}\" "
                             f"(it has {', '.join(components)})")
        model = pathlib.Path(components[component][0]).stem
        known = parameters_of(model)
        if name not in known:
            raise UsageError(f"--param {path}: {component} ({model}) has no parameter \"{name}\"")
        values = overrides.setdefault(component, {})
        if name in values:
            raise UsageError(f"--param {path} is given twice")
        values[name] = parse_value(f"--param {path}", known[name], text)
    return overrides


def parser():
    p = script_cli.Parser(prog="vehicle-cosim", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--ssp", default=str(DEFAULT_SSP),
                   help=f"the SSP archive to run (default: {DEFAULT_SSP.relative_to(ROOT)})")
    p.add_argument("--param", action="append", metavar="COMPONENT.NAME=VALUE",
                   help="override a parameter, e.g. Road.profile=5 or Corner_fl.Bs=1800 (repeatable)")
    add_run_arguments(p, 3.0, "pass each output's derivative to the connected input (first-order hold)",
                      DEFAULT_OUT)
    return p


def check_arguments(args):
    """Everything that can be checked before the FMUs run; returns (steps per row)."""
    if not pathlib.Path(args.ssp).is_file():
        hint = ": run scripts/build-fmu" if pathlib.Path(args.ssp) == DEFAULT_SSP else ""
        raise UsageError(f"{args.ssp} is missing{hint}")
    return check_run(args)


def first_row(ssp, overrides, stop):
    """Initialize the system once (the FMUs' own parameter checks); the t = 0 row."""
    system = System(ssp, overrides, stop)
    try:
        outputs = system.outputs()
        return ["time"] + [f"{c}.{v}" for c, v in outputs], system.row(0.0, outputs)
    finally:
        system.close()


def main():
    args = parser().parse_args()
    try:
        every = check_arguments(args)
        components, _ = read_system(args.ssp)
        overrides = parse_overrides(args.param, components)
        first = first_row(args.ssp, overrides, args.stop)
        if args.importer == "fmpy":
            header, rows = run_fmpy(args.ssp, overrides, args.stop, args.step, args.derivatives, every)
        else:
            header, rows = run_libcosim(args.ssp, overrides, args.stop, args.step, first, every)
    except UsageError as e:
        fail(str(e))
    with open(args.out, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows(rows.tolist())
    print(f"wrote {args.out} ({len(rows)} rows from t = 0 to {args.stop:g} s with {args.importer})")


if __name__ == "__main__":
    main()
