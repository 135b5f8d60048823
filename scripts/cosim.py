"""Road.fmu driving QuarterCar.fmu: a small fmpy master and the same pair under
libcosim (libcosimpy) with a connection between the two FMUs. Writes a CSV."""

import argparse
import csv
import pathlib
import shutil
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU_DIR = ROOT / "target" / "fmu"
CAR_OUTPUTS = ["zs", "zu", "vs", "vu", "acc_s", "susp_defl", "tire_defl", "tire_force"]


def parse_params(pairs, option):
    params = {}
    for pair in pairs or []:
        name, sep, value = pair.partition("=")
        if not sep:
            sys.exit(f"cosim: {option} {pair}: expected NAME=VALUE")
        try:
            if name == "start_in_equilibrium":
                params[name] = {"1": 1, "true": 1, "0": 0, "false": 0}[value.lower()]
                continue
            params[name] = int(value) if name in ("profile", "iso_class", "iso_seed") else float(value)
        except KeyError:
            sys.exit(f"cosim: {option} {name}: \"{value}\" is not true, false, 1 or 0")
        except ValueError:
            sys.exit(f"cosim: {option} {name}: \"{value}\" is not a number")
    return params


class Slave:
    def __init__(self, path, name):
        import fmpy
        from fmpy.fmi2 import FMU2Slave

        self.description = fmpy.read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.description.modelVariables}
        self.types = {v.name: v.type for v in self.description.modelVariables}
        self.dir = tempfile.mkdtemp(prefix="cosim-")
        fmpy.extract(str(path), self.dir)
        self.fmu = FMU2Slave(guid=self.description.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.description.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()

    def start(self, params, stop):
        unknown = sorted(set(params) - set(self.vr))
        if unknown:
            raise SystemExit(f"cosim: unknown parameter(s) {', '.join(unknown)} for {self.description.modelName}")
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        self.fmu.enterInitializationMode()
        for name, value in params.items():
            if self.types[name] == "Integer":
                self.fmu.setInteger([self.vr[name]], [int(value)])
            elif self.types[name] == "Boolean":
                self.fmu.setBoolean([self.vr[name]], [bool(value)])
            else:
                self.fmu.setReal([self.vr[name]], [float(value)])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def run_fmpy(road_params, car_params, stop, step, derivatives=False):
    """Step both FMUs; the car sees the road's zr at the start of each step (and its
    zr_dot as input derivative with `derivatives`)."""
    road, car = Slave(FMU_DIR / "Road.fmu", "road"), Slave(FMU_DIR / "QuarterCar.fmu", "car")
    try:
        road.start(road_params, stop)
        car.start(car_params, stop)
        road.fmu.exitInitializationMode()
        zr, zr_dot = road.fmu.getReal([road.vr["zr"], road.vr["zr_dot"]])
        car.fmu.setReal([car.vr["zr"]], [zr])
        car.fmu.exitInitializationMode()
        n = int(round(stop / step))
        rows = []
        for k in range(n):
            t = k * step
            zr, zr_dot = road.fmu.getReal([road.vr["zr"], road.vr["zr_dot"]])
            car.fmu.setReal([car.vr["zr"]], [zr])
            if derivatives:
                car.fmu.setRealInputDerivatives([car.vr["zr"]], [1], [zr_dot])
            road.fmu.doStep(t, step)
            car.fmu.doStep(t, step)
            rows.append([(k + 1) * step, zr] + car.fmu.getReal([car.vr[v] for v in CAR_OUTPUTS]))
        return np.array(rows)
    finally:
        road.close()
        car.close()


def run_libcosim(road_params, car_params, stop, step):
    """The same pair under libcosim: road.zr connected to car.zr."""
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
    for index, params in ((road, road_params), (car, car_params)):
        for name, value in params.items():
            if name not in refs[index]:
                raise SystemExit(f"cosim: unknown parameter {name}")
            reference, _ = refs[index][name]
            if name in ("profile", "iso_class", "iso_seed"):
                assert execution.integer_initial_value(index, reference, int(value))
            elif name == "start_in_equilibrium":
                assert execution.boolean_initial_value(index, reference, bool(value))
            else:
                assert execution.real_initial_value(index, reference, float(value))
    if execution.connect_real_variables(road, refs[road]["zr"][0], car, refs[car]["zr"][0]) < 0:
        raise SystemExit("cosim: libcosim refused the connection road.zr -> car.zr")
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    n = int(round(stop / step))
    out_refs = [refs[car][v][0] for v in CAR_OUTPUTS]
    rows = []
    for k in range(n):
        zr = observer.last_real_values(road, [refs[road]["zr"][0]])[0] if k else None
        if not execution.step():
            raise SystemExit(f"cosim: libcosim step {k} failed")
        rows.append([(k + 1) * step, zr if zr is not None else float("nan")]
                    + observer.last_real_values(car, out_refs))
    return np.array(rows)


def main():
    parser = argparse.ArgumentParser(prog="cosim", description=__doc__)
    parser.add_argument("--road-param", action="append", metavar="NAME=VALUE", help="a Road parameter")
    parser.add_argument("--car-param", action="append", metavar="NAME=VALUE", help="a QuarterCar parameter")
    parser.add_argument("--stop", type=float, default=4.0)
    parser.add_argument("--step", type=float, default=1e-3)
    parser.add_argument("--importer", choices=["fmpy", "libcosim"], default="fmpy")
    parser.add_argument("--derivatives", action="store_true",
                        help="fmpy only: pass zr_dot as QuarterCar's input derivative (first-order hold)")
    parser.add_argument("--out", default="cosim.csv")
    args = parser.parse_args()
    if not (args.stop > 0 and args.step > 0):
        sys.exit("cosim: --stop and --step must be positive")
    for name in ("Road.fmu", "QuarterCar.fmu"):
        if not (FMU_DIR / name).is_file():
            sys.exit(f"cosim: {FMU_DIR / name} is missing: run scripts/build-fmu")
    road_params = parse_params(args.road_param, "--road-param")
    car_params = parse_params(args.car_param, "--car-param")
    if road_params.get("profile") == 5:
        # The ISO road does not start at zero: start the car at rest on it, unless asked
        # otherwise (--car-param start_in_equilibrium=false).
        car_params.setdefault("start_in_equilibrium", 1)
    if args.importer == "fmpy":
        rows = run_fmpy(road_params, car_params, args.stop, args.step, args.derivatives)
    else:
        if args.derivatives:
            sys.exit("cosim: --derivatives needs --importer fmpy (libcosim passes values only)")
        rows = run_libcosim(road_params, car_params, args.stop, args.step)
    with open(args.out, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["time", "zr"] + CAR_OUTPUTS)
        writer.writerows(rows.tolist())
    print(f"wrote {args.out} ({len(rows)} steps with {args.importer})")


if __name__ == "__main__":
    main()
