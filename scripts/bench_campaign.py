"""The figures of scripts/bench-campaign (see its --help)."""

import argparse
import os
import shutil
import tempfile
import time

import numpy as np
import pandas as pd
import script_cli
from script_cli import Parser

ROAD = "iso:D:1"
NONLINEAR = {"tire_lift_off": 1.0, "end_stops": 1.0}


def designs(count):
    rng = np.random.default_rng(29)
    frame = pd.DataFrame({"Ms": rng.uniform(200, 400, count), "Ks": rng.uniform(12e3, 30e3, count),
                          "Bs": rng.uniform(500, 4000, count)})
    return frame.assign(**NONLINEAR)


def through_fmpy(frame, duration, road):
    """The same runs as a Python harness drives the FMUs: Road and QuarterCar in fmpy,
    the road's value and derivative passed at every step."""
    import fmpy
    from fmpy.fmi2 import FMU2Slave

    import suspension_fmu as sf

    def slave(model):
        path = str(sf.fmu_path(model))
        md = fmpy.read_model_description(path)
        folder = fmpy.extract(path)
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=md.coSimulation.modelIdentifier,
                        instanceName=model)
        fmu.instantiate()
        return fmu, {v.name: (v.valueReference, v.type) for v in md.modelVariables}, folder

    def set_value(fmu, refs, name, value):
        reference, kind = refs[name]
        if kind == "Boolean":
            fmu.setBoolean([reference], [bool(value)])
        elif kind == "Integer":
            fmu.setInteger([reference], [int(value)])
        else:
            fmu.setReal([reference], [float(value)])

    road_fmu, road_vr, road_dir = slave("Road")
    car, vr, car_dir = slave("QuarterCar")
    steps = int(round(duration / 1e-3))
    figures = []
    for _, design in frame.iterrows():
        for fmu in (road_fmu, car):
            fmu.reset()
        for name, value in road.items():
            set_value(road_fmu, road_vr, name, value)
        for name, value in design.items():
            set_value(car, vr, name, value)
        for fmu in (road_fmu, car):
            fmu.setupExperiment(startTime=0.0, stopTime=duration)
            fmu.enterInitializationMode()
        road_fmu.exitInitializationMode()
        zr_ref, zr_dot_ref, road_zr_ref = vr["zr"][0], road_vr["zr_dot"][0], road_vr["zr"][0]
        car.setReal([zr_ref], road_fmu.getReal([road_zr_ref]))
        car.exitInitializationMode()
        times = [k * 1e-3 for k in range(steps + 1)]
        for k in range(steps):
            zr, zr_dot = road_fmu.getReal([road_zr_ref, zr_dot_ref])
            car.setReal([zr_ref], [zr])
            car.setRealInputDerivatives([zr_ref], [1], [zr_dot])
            road_fmu.doStep(times[k], times[k + 1] - times[k])
            car.doStep(times[k], times[k + 1] - times[k])
        zr, zr_dot = road_fmu.getReal([road_zr_ref, zr_dot_ref])
        car.setReal([zr_ref], [zr])
        car.setRealInputDerivatives([zr_ref], [1], [zr_dot])
        figures.append(car.getReal([vr["rms_tire_force"][0]])[0])
    for fmu, folder in ((road_fmu, road_dir), (car, car_dir)):
        fmu.terminate()
        fmu.freeInstance()
        shutil.rmtree(folder, ignore_errors=True)
    return figures


def main():
    parser = Parser(prog="bench-campaign", description="Designs per second of a campaign.")
    parser.add_argument("--designs", type=int, default=200)
    parser.add_argument("--duration", type=float, default=1.0)
    parser.add_argument("--check-arguments", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.designs < 10:
        script_cli.fail("bench-campaign", "--designs must be at least 10")
    if not 0.01 <= args.duration <= 60:
        script_cli.fail("bench-campaign", "--duration must be between 0.01 and 60 s")
    if args.check_arguments:
        return

    import suspension_fmu as sf
    from distributed import Client, LocalCluster
    from suspension_fmu.campaign import serial

    frame = designs(args.designs)
    print(f"{args.designs} designs of QuarterCar with lift-off and stops on {ROAD}, {args.duration} s at 1 ms "
          f"({int(args.duration / 1e-3)} steps each), on {os.cpu_count()} cores")
    started = time.perf_counter()
    reference = serial(frame, ROAD, args.duration)
    serial_seconds = time.perf_counter() - started
    serial_rate = args.designs / serial_seconds
    print(f"  serial native (one process)          {serial_rate:9.1f} designs/s   ({serial_seconds:.2f} s)")

    sample = frame.iloc[: max(5, args.designs // 20)]
    started = time.perf_counter()
    fmpy_figures = through_fmpy(sample, args.duration, sf.iso_road("D", seed=1))
    fmpy_rate = len(sample) / (time.perf_counter() - started)
    same = np.array_equal(np.array(fmpy_figures), reference.rms_tire_force.to_numpy()[: len(sample)])
    print(f"  fmpy + FMU in a Python loop          {fmpy_rate:9.1f} designs/s   ({len(sample)} designs; "
          f"rms_tire_force {'bit-identical' if same else 'DIFFERENT'} to the native runs)")

    scratch = tempfile.mkdtemp(prefix="bench-campaign-")
    try:
        import dask

        with dask.config.set({"temporary-directory": scratch}):
            cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                   dashboard_address=None, local_directory=scratch)
            client = Client(cluster)
            try:
                sf.campaign(frame.iloc[:4], ROAD, args.duration, f"{scratch}/warm", client=client)  # workers import
                started = time.perf_counter()
                summary = sf.campaign(frame, ROAD, args.duration, f"{scratch}/chosen", client=client)
                dask_seconds = time.perf_counter() - started
                size, tasks = summary.attrs["designs_per_task"], summary.attrs["tasks"]
                started = time.perf_counter()
                sf.campaign(frame, ROAD, args.duration, f"{scratch}/single", client=client, designs_per_task=1)
                single_seconds = time.perf_counter() - started
            finally:
                client.close()
                cluster.close()
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    dask_rate = args.designs / dask_seconds
    same = summary.rms_tire_force.to_numpy().tobytes() == reference.rms_tire_force.to_numpy().tobytes()
    print(f"  LocalCluster, 2 workers              {dask_rate:9.1f} designs/s   ({dask_seconds:.2f} s, {tasks} tasks "
          f"of {size}; {'bit-identical' if same else 'DIFFERENT'} to serial)")
    overhead = (single_seconds - dask_seconds) * 2 / max(args.designs - tasks, 1)
    print(f"  one design per task                  {args.designs / single_seconds:9.1f} designs/s   "
          f"({single_seconds:.2f} s): overhead {overhead * 1e3:.2f} ms per task on 2 workers")
    print("ratios:")
    print(f"  native serial / fmpy loop            {serial_rate / fmpy_rate:9.1f}x")
    print(f"  LocalCluster (2) / native serial     {dask_rate / serial_rate:9.2f}x   (2 cores: at most 2)")


if __name__ == "__main__":
    main()
