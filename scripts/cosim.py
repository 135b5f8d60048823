"""Road.fmu driving QuarterCar.fmu: a small fmpy master, or the same pair under
libcosim (libcosimpy) with a connection road.zr -> car.zr. Writes a CSV with one row
per output interval from t = 0, each value at the time in its row.

Every argument is checked before the run: parameter names and types against the
FMUs' model descriptions, their values by initializing both FMUs once (the FMUs'
own checks, reported in one line), the step against the stop time and the output
interval, the output file's folder."""

import argparse
import csv
import ctypes
import math
import os
import pathlib
import shutil
import sys
import tempfile

import numpy as np
import script_cli
from script_cli import UsageError

ROOT = pathlib.Path(__file__).resolve().parent.parent
# What scripts/build-fmu built: the FMUs, the SSP systems and the `suspension` command;
# SUSPENSION_FMU_DIR, SUSPENSION_SSP_DIR and SUSPENSION_BIN point at another build (the
# tests' fast loop does).
FMU_DIR = pathlib.Path(os.environ.get("SUSPENSION_FMU_DIR", ROOT / "target" / "fmu"))
SSP_DIR = pathlib.Path(os.environ.get("SUSPENSION_SSP_DIR", ROOT / "target" / "ssp"))
SUSPENSION = pathlib.Path(os.environ.get("SUSPENSION_BIN", ROOT / "target" / "release" / "suspension"))
CAR_OUTPUTS = ["zs", "zu", "vs", "vu", "acc_s", "susp_defl", "tire_defl", "tire_force"]
DEFAULT_OUT = ROOT / "target" / "cosim" / "cosim.csv"


def fail(message):
    script_cli.fail("cosim", message)


def parameters_of(model):
    """{name: type} of a model's parameters, from its committed model description."""
    import fmpy

    description = fmpy.read_model_description(str(ROOT / "modelDescription" / f"{model}.xml"))
    return {v.name: v.type for v in description.modelVariables if v.causality == "parameter"}


def parse_value(label, kind, text):
    """The value of a parameter of FMI type `kind` written as `text`; `label` names it
    in the error."""
    if kind == "Boolean":
        value = {"1": True, "true": True, "0": False, "false": False}.get(text.lower())
        if value is None:
            raise UsageError(f"{label}: \"{text}\" is not true, false, 1 or 0")
        return value
    if kind == "Integer":
        try:
            return int(text)
        except ValueError:
            raise UsageError(f"{label}: \"{text}\" is not an integer") from None
    try:
        value = float(text)
    except ValueError:
        raise UsageError(f"{label}: \"{text}\" is not a number") from None
    if not math.isfinite(value):
        raise UsageError(f"{label}: {text} is not finite")
    return value


def parse_params(pairs, option, model):
    """NAME=VALUE pairs, checked against the model's parameters and their types."""
    known = parameters_of(model)
    params = {}
    for pair in pairs or []:
        name, sep, text = pair.partition("=")
        if not sep:
            raise UsageError(f"{option} {pair}: expected NAME=VALUE")
        if name not in known:
            raise UsageError(f"{option} {name}: {model} has no parameter \"{name}\" "
                             f"(see --help for the names)")
        if name in params:
            raise UsageError(f"{option} {name} is given twice")
        params[name] = parse_value(f"{option} {name}", known[name], text)
    return params


# Error messages of every instance: fmpy's logger proxy passes all instances'
# messages to the logger registered last, so they are collected in one place.
ERRORS = []


class Slave:
    """An fmpy instance whose FMU error messages are recorded; it always cleans up."""

    def __init__(self, path, name):
        import fmpy
        from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
        from fmpy.fmi2 import fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE
        from fmpy.logging import addLoggerProxy

        self.description = fmpy.read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.description.modelVariables}
        self.types = {v.name: v.type for v in self.description.modelVariables}
        self.dir = tempfile.mkdtemp(prefix="cosim-")
        self.fmu = None
        try:
            fmpy.extract(str(path), self.dir)
            self.fmu = FMU2Slave(guid=self.description.guid, unzipDirectory=self.dir,
                                 modelIdentifier=self.description.coSimulation.modelIdentifier,
                                 instanceName=name)
            self.callbacks = fmi2CallbackFunctions()
            self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
            self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(lambda n, s: None)
            self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(lambda p: None)
            addLoggerProxy(ctypes.byref(self.callbacks))
            self.fmu.instantiate(callbacks=self.callbacks)
        except BaseException:
            self.close()
            raise

    @staticmethod
    def _log(env, name, status, category, message):
        if status >= 3:
            ERRORS.append((name.decode(errors="replace"), message.decode(errors="replace")))

    def start(self, params, stop):
        from fmpy.fmi1 import FMICallException

        try:
            self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
            self.fmu.enterInitializationMode()
            for name, value in params.items():
                if self.types[name] == "Integer":
                    self.fmu.setInteger([self.vr[name]], [int(value)])
                elif self.types[name] == "Boolean":
                    self.fmu.setBoolean([self.vr[name]], [bool(value)])
                else:
                    self.fmu.setReal([self.vr[name]], [float(value)])
        except FMICallException:
            raise UsageError(self.refusal()) from None

    def exit_initialization(self):
        from fmpy.fmi1 import FMICallException

        try:
            self.fmu.exitInitializationMode()
        except FMICallException:
            raise UsageError(self.refusal()) from None

    def refusal(self):
        """The FMU's last logged error, for a user who set parameters and called no FMI
        function: the instance (and its model, when named otherwise), then the reason
        without the name of the FMI call that reported it."""
        mine = [m for name, m in ERRORS if name == self.fmu.instanceName]
        reason = mine[-1] if mine else "refused without a message"
        function, _, rest = reason.partition(": ")
        if function.startswith("fmi") and rest:
            reason = rest
        name, model = self.fmu.instanceName, self.description.modelName
        return f"{name}: {reason}" if name == model else f"{name} ({model}): {reason}"

    def close(self):
        try:
            if self.fmu is not None:
                self.fmu.freeInstance()
        except Exception:  # noqa: BLE001 - cleaning up after a failure
            pass
        finally:
            shutil.rmtree(self.dir, ignore_errors=True)


def start_pair(road_params, car_params, stop):
    """Road and car initialized, the car's zr at the road's start value."""
    road = Slave(FMU_DIR / "Road.fmu", "Road")
    try:
        car = Slave(FMU_DIR / "QuarterCar.fmu", "QuarterCar")
    except BaseException:
        road.close()
        raise
    try:
        road.start(road_params, stop)
        car.start(car_params, stop)
        road.exit_initialization()
        zr = road.fmu.getReal([road.vr["zr"]])[0]
        car.fmu.setReal([car.vr["zr"]], [zr])
        car.exit_initialization()
    except BaseException:
        road.close()
        car.close()
        raise
    return road, car


def initial_row(road, car):
    return [0.0, road.fmu.getReal([road.vr["zr"]])[0]] + car.fmu.getReal([car.vr[v] for v in CAR_OUTPUTS])


def check_parameters(road_params, car_params, stop):
    """Initialize both FMUs once with the parameters: their own checks, before any run.
    Returns the t = 0 row."""
    road, car = start_pair(road_params, car_params, stop)
    try:
        return initial_row(road, car)
    finally:
        road.close()
        car.close()


class Progress:
    """A progress line on stderr for long runs, only when stderr is a terminal."""

    def __init__(self, stop):
        self.stop = stop
        self.on = sys.stderr.isatty() and stop >= 10.0
        self.shown = -1

    def update(self, t):
        if self.on and int(100 * t / self.stop) > self.shown:
            self.shown = int(100 * t / self.stop)
            print(f"\rcosim: {t:.1f} s of {self.stop:g} s ({self.shown} %)", end="", file=sys.stderr)

    def done(self):
        if self.on:
            print(file=sys.stderr)


def run_fmpy(road_params, car_params, stop, step, derivatives=False, every=1):
    """Step both FMUs; the car sees the road's zr at the start of each step (and its
    zr_dot as input derivative with `derivatives`). One row each `every` steps from
    t = 0: time, the road's zr at that time, the car's outputs at that time."""
    road, car = start_pair(road_params, car_params, stop)
    progress = Progress(stop)
    try:
        rows = [initial_row(road, car)]
        n = int(round(stop / step))
        for k in range(n):
            t = k * step
            zr, zr_dot = road.fmu.getReal([road.vr["zr"], road.vr["zr_dot"]])
            car.fmu.setReal([car.vr["zr"]], [zr])
            if derivatives:
                car.fmu.setRealInputDerivatives([car.vr["zr"]], [1], [zr_dot])
            road.fmu.doStep(t, step)
            car.fmu.doStep(t, step)
            if (k + 1) % every == 0:
                rows.append([(k + 1) * step, road.fmu.getReal([road.vr["zr"]])[0]]
                            + car.fmu.getReal([car.vr[v] for v in CAR_OUTPUTS]))
                progress.update((k + 1) * step)
        return np.array(rows)
    finally:
        progress.done()
        road.close()
        car.close()


def run_libcosim(road_params, car_params, stop, step, first_row, every=1):
    """The same pair under libcosim: road.zr connected to car.zr. libcosim's observer
    reports values only after a step, so the t = 0 row is the one the parameter check
    read from the same FMUs initialized with the same parameters."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    step_ns = int(round(step * 1e9))
    execution = CosimExecution.from_step_size(step_size=step_ns)
    road = execution.add_local_slave(CosimLocalSlave(fmu_path=str(FMU_DIR / "Road.fmu"), instance_name="road"))
    car = execution.add_local_slave(CosimLocalSlave(fmu_path=str(FMU_DIR / "QuarterCar.fmu"), instance_name="car"))
    refs = {index: {v.name.decode(): (v.reference, v.type) for v in execution.slave_variables(index)}
            for index in (road, car)}
    types = {road: parameters_of("Road"), car: parameters_of("QuarterCar")}
    for index, params in ((road, road_params), (car, car_params)):
        for name, value in params.items():
            libcosim_initial_value(execution, index, refs[index][name][0], types[index][name], value, name)
    if execution.connect_real_variables(road, refs[road]["zr"][0], car, refs[car]["zr"][0]) < 0:
        raise UsageError("libcosim refused the connection road.zr -> car.zr")
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    out_refs = [refs[car][v][0] for v in CAR_OUTPUTS]

    def read():
        zr = observer.last_real_values(road, [refs[road]["zr"][0]])[0]
        return [zr] + observer.last_real_values(car, out_refs)

    return libcosim_rows(execution, stop, step, every, first_row, read)


def libcosim_initial_value(execution, index, reference, kind, value, label):
    """Set a start value of FMI type `kind` in a libcosim execution."""
    if kind == "Integer":
        ok = execution.integer_initial_value(index, reference, int(value))
    elif kind == "Boolean":
        ok = execution.boolean_initial_value(index, reference, bool(value))
    else:
        ok = execution.real_initial_value(index, reference, float(value))
    if not ok:
        raise UsageError(f"libcosim refused the initial value {label} = {value}")


def libcosim_rows(execution, stop, step, every, first_row, read):
    """Step a libcosim execution to `stop`; a row [time] + read() each `every` steps
    after `first_row` (libcosim's observers report only after a step)."""
    rows = [first_row]
    progress = Progress(stop)
    try:
        for k in range(int(round(stop / step))):
            if not execution.step():
                raise UsageError(f"libcosim step {k} failed")
            if (k + 1) % every == 0:
                rows.append([(k + 1) * step] + read())
                progress.update((k + 1) * step)
    finally:
        progress.done()
    return np.array(rows)


def multiple(value, unit):
    """The whole number of `unit` in `value`, or None when it is not one."""
    count = round(value / unit)
    return count if count >= 1 and abs(count * unit - value) <= 1e-9 * value else None


def parser():
    try:
        road_names = ", ".join(parameters_of("Road"))
        car_names = ", ".join(parameters_of("QuarterCar"))
    except Exception:  # noqa: BLE001 - help must work even without the descriptions
        road_names = car_names = "(see modelDescription/)"
    p = script_cli.Parser(
        prog="cosim", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=f"Road parameters: {road_names}\n\nQuarterCar parameters: {car_names}\n\n"
               "With the ISO 8608 road (profile=5) the car starts at rest on the road "
               "(start_in_equilibrium=true) unless --car-param says otherwise.")
    p.add_argument("--road-param", action="append", metavar="NAME=VALUE",
                   help="a Road parameter (repeatable; default: the Road defaults)")
    p.add_argument("--car-param", action="append", metavar="NAME=VALUE",
                   help="a QuarterCar parameter (repeatable; default: the QuarterCar defaults)")
    add_run_arguments(p, 4.0, "pass zr_dot as QuarterCar's input derivative (first-order hold)",
                      DEFAULT_OUT)
    return p


def add_run_arguments(p, stop, derivatives, default_out):
    """The options every run script shares: --stop, --step, --output-interval,
    --importer, --derivatives (described by `derivatives`) and --out."""
    p.add_argument("--stop", type=float, default=stop, help=f"stop time in s (default: {stop:g})")
    p.add_argument("--step", type=float, default=1e-3,
                   help="communication step in s; the stop time must be a whole number of steps "
                        "(default: 0.001)")
    p.add_argument("--output-interval", type=float, default=None, metavar="SECONDS",
                   help="time between CSV rows, a whole number of steps (default: every step)")
    p.add_argument("--importer", choices=["fmpy", "libcosim"], default="fmpy",
                   help="the master (default: fmpy)")
    p.add_argument("--derivatives", action="store_true", help=f"fmpy only: {derivatives}")
    p.add_argument("--out", default=str(default_out),
                   help=f"the CSV to write (default: {default_out.relative_to(ROOT)})")


def check_run(args):
    """The checks every run script shares: the step against the stop time and the
    output interval, --derivatives only with fmpy, the output file's folder (made
    inside target/). Returns the steps per row."""
    if not (math.isfinite(args.stop) and math.isfinite(args.step) and args.stop > 0 and args.step > 0):
        raise UsageError("--stop and --step must be positive finite numbers")
    if multiple(args.stop, args.step) is None:
        raise UsageError(f"--stop {args.stop:g} is not a whole number of steps of {args.step:g} s")
    every = 1
    if args.output_interval is not None:
        every = multiple(args.output_interval, args.step) if args.output_interval > 0 else None
        if every is None:
            raise UsageError(f"--output-interval {args.output_interval:g} is not a whole number of "
                             f"steps of {args.step:g} s")
    if args.derivatives and args.importer != "fmpy":
        raise UsageError("--derivatives needs --importer fmpy (libcosim passes values only)")
    out = pathlib.Path(args.out)
    if out.is_dir():
        raise UsageError(f"--out {out} is a folder, not a file")
    writable_folder(out, "--out")
    return every


def writable_folder(out, option):
    """The folder `out` goes into: created when it lies inside the repository's target/
    (a build folder), else it must exist and be writable."""
    folder = pathlib.Path(out).resolve().parent
    if folder.is_relative_to(ROOT / "target"):
        folder.mkdir(parents=True, exist_ok=True)
    if not folder.is_dir() or not os.access(folder, os.W_OK):
        raise UsageError(f"{option} {out}: the folder {folder} does not exist or is not writable "
                         "(outputs inside target/ get their folders made)")
    return folder


def check_arguments(args):
    """Everything that can be checked without the FMUs' help; returns (steps per row)."""
    for name in ("Road.fmu", "QuarterCar.fmu"):
        if not (FMU_DIR / name).is_file():
            raise UsageError(f"{FMU_DIR / name} is missing: run scripts/build-fmu")
    return check_run(args)


def main():
    args = parser().parse_args()
    try:
        every = check_arguments(args)
        road_params = parse_params(args.road_param, "--road-param", "Road")
        car_params = parse_params(args.car_param, "--car-param", "QuarterCar")
        if road_params.get("profile") == 5:
            car_params.setdefault("start_in_equilibrium", True)
        first_row = check_parameters(road_params, car_params, args.stop)
        if args.importer == "fmpy":
            rows = run_fmpy(road_params, car_params, args.stop, args.step, args.derivatives, every)
        else:
            rows = run_libcosim(road_params, car_params, args.stop, args.step, first_row, every)
    except UsageError as e:
        fail(str(e))
    with open(args.out, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["time", "zr"] + CAR_OUTPUTS)
        writer.writerows(rows.tolist())
    print(f"wrote {args.out} ({len(rows)} rows from t = 0 to {args.stop:g} s with {args.importer})")


if __name__ == "__main__":
    main()
