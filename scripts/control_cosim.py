"""Closed-loop co-simulation: an ISO 8608 road (Road.fmu, or VehicleRoad.fmu for the
full car), the plant (QuarterCar.fmu or FullCar.fmu) and one Controller.fmu per
corner, under a small fmpy master or under libcosim, with the same results in both.

One run writes a CSV (one row per output interval from t = 0) and prints the plant's
own running statistics at the end: the Wk-weighted RMS body (seat) acceleration, the
RMS dynamic tire load and the RMS suspension travel:
  scripts/control-cosim --law skyhook --road-class C --speed 20 --stop 60
  scripts/control-cosim --law lqr --model FullCar --importer libcosim --out target/cosim/lqr.csv

--table runs every law on classes B, C and D for both plants and prints the table of
figures against the passive car as Markdown; --plots DIR also draws a time plot and a
comfort-against-road-holding plot there.

The master is Jacobi: at each communication point every connected output is read,
then every input set, then every FMU steps, as libcosim's fixed-step algorithm does.
The semi-active laws (skyhook, skyhook-continuous, groundhook, hybrid, add) drive the
plant's semi_active dampers through Bs_cmd, within Bs_min = c_min and Bs_max = c_max;
the active ones (skyhook-force, lqr) its actuator force Fa, with the passive dampers.
The LQR gains of each corner are `suspension analyze --lqr` for that corner (a car's
corner: its share of the body's mass over its wheel).

Every argument is checked before the run, and the parameters by initializing the
system once."""

import argparse
import csv
import json
import math
import pathlib
import subprocess
import sys

import numpy as np

from cosim import (ERRORS, FMU_DIR, SUSPENSION, Progress, Slave, UsageError, check_run, libcosim_initial_value,
                   libcosim_rows, parameters_of)
import script_cli

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_OUT = ROOT / "target" / "cosim" / "control.csv"
LAWS = {"passive": 0, "skyhook": 1, "skyhook-continuous": 2, "groundhook": 3, "hybrid": 4, "add": 5,
        "skyhook-force": 6, "lqr": 7}
SEMI_ACTIVE = {"skyhook", "skyhook-continuous", "groundhook", "hybrid", "add"}
CORNERS = {"QuarterCar": [""], "FullCar": ["_fl", "_fr", "_rl", "_rr"]}
ROAD = {"QuarterCar": "Road", "FullCar": "VehicleRoad"}
MEASURED = ["vs", "vu", "acc_s", "susp_defl", "tire_defl"]
CLASSES = {"A": 1, "B": 2, "C": 3, "D": 4, "E": 5, "F": 6, "G": 7, "H": 8}
# The semi-active damper's range, the same in plant and controller.
BOUNDS = {"Bs_min": 300.0, "Bs_max": 4000.0}


def fail(message):
    script_cli.fail("control-cosim", message)


def figures_of(model):
    """The plant's statistic outputs the table reports: comfort, then the tire loads
    and the travels of its corners."""
    corners = CORNERS[model]
    comfort = "rms_acc_s_wk" if model == "QuarterCar" else "rms_acc_seat_wk"
    return comfort, [f"rms_tire_force{c}" for c in corners], [f"rms_susp_defl{c}" for c in corners]


def record_of(model):
    """The columns a run writes: the plant's outputs of interest and its statistics."""
    comfort, tires, travels = figures_of(model)
    if model == "QuarterCar":
        signals = ["zr", "zs", "acc_s", "acc_s_wk", "susp_defl", "tire_force", "Bs_applied", "Fa"]
    else:
        signals = ["zr_fl", "zs", "acc_seat", "acc_seat_wk", "susp_defl_fl", "tire_force_fl", "Bs_applied_fl",
                   "Fa_fl"]
    return signals + [comfort] + tires + travels


def defaults(model):
    """A plant's parameter start values, from its committed model description."""
    import fmpy

    description = fmpy.read_model_description(str(ROOT / "modelDescription" / f"{model}.xml"))
    return {v.name: float(v.start) for v in description.modelVariables
            if v.causality == "parameter" and v.type == "Real"}


def corner_of(model, corner):
    """A corner's quarter car (Ms Mu Ks Bs Kt Bt) from the plant's defaults: a car's
    corner carries its axle's share of the body's mass, halved."""
    p = defaults(model)
    if model == "QuarterCar":
        return {k: p[k] for k in ("Ms", "Mu", "Ks", "Bs", "Kt", "Bt")}
    axle = corner[1]
    share = (p["b"] if axle == "f" else p["a"]) / (p["a"] + p["b"]) / 2
    return {"Ms": p["Ms"] * share, **{k: p[f"{k}_{axle}"] for k in ("Mu", "Ks", "Bs", "Kt", "Bt")}}


def corner_gains(model, corner):
    """The LQR gains of a corner, from `suspension analyze --lqr`."""
    args = [str(SUSPENSION), "analyze", "--lqr", "--json"]
    for k, v in corner_of(model, corner).items():
        args += ["--param", f"{k}={v!r}"]
    run = subprocess.run(args, capture_output=True, text=True)
    if run.returncode != 0:
        raise UsageError(f"suspension analyze --lqr failed: {run.stderr.strip()}")
    return json.loads(run.stdout)["gains"]


class System:
    """The components, their parameters and the connections of one closed loop."""

    def __init__(self, model, law, road_class, speed, sample_time, seed):
        self.model = model
        corners = CORNERS[model]
        road = {"profile": 5, "iso_class": CLASSES[road_class], "speed": speed, "iso_seed": seed}
        if model == "FullCar":
            road.update(wheelbase=2.6, right_track=2)
        plant = {"start_in_equilibrium": True, "semi_active": law in SEMI_ACTIVE, **BOUNDS}
        self.components = {"road": (ROAD[model], road), "plant": (model, plant)}
        self.connections = []
        for c in corners:
            name = "controller" + c
            params = {"law": LAWS[law], "sample_time": sample_time, "c_min": BOUNDS["Bs_min"],
                      "c_max": BOUNDS["Bs_max"], "c_passive": corner_of(model, c)["Bs"]}
            if law == "lqr":
                params.update(corner_gains(model, c))
            self.components[name] = ("Controller", params)
            self.connections.append(("road", "zr" + c, "plant", "zr" + c))
            for m in MEASURED:
                self.connections.append(("plant", m + c, name, m))
            self.connections.append((name, "Bs_cmd", "plant", "Bs_cmd" + c))
            self.connections.append((name, "Fa", "plant", "Fa" + c))
        self.record = record_of(model)

    def recorded(self, name):
        """Where a recorded column comes from: the plant, or the road for zr."""
        return "road" if name.startswith("zr") else "plant"


class FmpyMaster:
    """The system's FMUs as fmpy instances, initialized: the plant's road input at the
    road's start value, so that it starts at rest on the road."""

    def __init__(self, system, stop):
        self.system = system
        self.slaves = {}
        try:
            for name, (fmu, _) in system.components.items():
                self.slaves[name] = Slave(FMU_DIR / f"{fmu}.fmu", name)
            for name, (_, params) in system.components.items():
                self.slaves[name].start(params, stop)
            self.slaves["road"].exit_initialization()
            self.transfer(only_from="road")
            for name in system.components:
                if name != "road":
                    self.slaves[name].exit_initialization()
        except BaseException:
            self.close()
            raise
        self.links = [(self.slaves[a], self.slaves[a].vr[o], self.slaves[b], self.slaves[b].vr[i])
                      for a, o, b, i in system.connections]

    def transfer(self, only_from=None):
        """Every connected output read first, then every input set (Jacobi)."""
        links = [(a, o, b, i) for a, o, b, i in self.system.connections if only_from in (None, a)]
        values = [self.slaves[a].fmu.getReal([self.slaves[a].vr[o]])[0] for a, o, _, _ in links]
        for (_, _, b, i), v in zip(links, values):
            self.slaves[b].fmu.setReal([self.slaves[b].vr[i]], [v])

    def step(self, t, h):
        values = [a.fmu.getReal([o])[0] for a, o, _, _ in self.links]
        for (_, _, b, i), v in zip(self.links, values):
            b.fmu.setReal([i], [v])
        for slave in self.slaves.values():
            slave.fmu.doStep(t, h)

    def row(self):
        out = []
        for name in self.system.record:
            slave = self.slaves[self.system.recorded(name)]
            out.append(slave.fmu.getReal([slave.vr[name]])[0])
        return out

    def close(self):
        for slave in self.slaves.values():
            slave.close()


def run_fmpy(system, stop, step, every):
    """One run under the fmpy master: rows [time] + the recorded columns."""
    from fmpy.fmi1 import FMICallException

    master = FmpyMaster(system, stop)
    progress = Progress(stop)
    try:
        rows = [[0.0] + master.row()]
        for k in range(int(round(stop / step))):
            try:
                master.step(k * step, step)
            except FMICallException:
                reason = f"{ERRORS[-1][0]}: {ERRORS[-1][1]}" if ERRORS else "without a message"
                raise UsageError(f"the step at t = {k * step:g} s failed: {reason}") from None
            if (k + 1) % every == 0:
                rows.append([(k + 1) * step] + master.row())
                progress.update((k + 1) * step)
        return np.array(rows)
    finally:
        progress.done()
        master.close()


def first_row(system, stop):
    """The t = 0 row, and the parameters checked by the FMUs themselves."""
    master = FmpyMaster(system, stop)
    try:
        return [0.0] + master.row()
    finally:
        master.close()


def run_libcosim(system, stop, step, every, first):
    """The same system under libcosim, its connections as libcosim connections."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=int(round(step * 1e9)))
    index, refs = {}, {}
    for name, (fmu, params) in system.components.items():
        index[name] = execution.add_local_slave(CosimLocalSlave(fmu_path=str(FMU_DIR / f"{fmu}.fmu"),
                                                                instance_name=name))
        refs[name] = {v.name.decode(): (v.reference, v.type) for v in execution.slave_variables(index[name])}
        types = parameters_of(fmu)
        for p, value in params.items():
            libcosim_initial_value(execution, index[name], refs[name][p][0], types[p], value, f"{name}.{p}")
    for a, o, b, i in system.connections:
        if execution.connect_real_variables(index[a], refs[a][o][0], index[b], refs[b][i][0]) < 0:
            raise UsageError(f"libcosim refused the connection {a}.{o} -> {b}.{i}")
    observer = CosimObserver.create_last_value()
    if not execution.add_observer(observer):
        raise UsageError("libcosim refused the observer")

    def read():
        return [observer.last_real_values(index[system.recorded(n)], [refs[system.recorded(n)][n][0]])[0]
                for n in system.record]

    return libcosim_rows(execution, stop, step, every, first, read)


def summary(system, rows):
    """The figures at the end of a run: comfort, mean tire load, mean travel."""
    comfort, tires, travels = figures_of(system.model)
    last = dict(zip(system.record, rows[-1, 1:]))
    return (last[comfort], float(np.mean([last[t] for t in tires])), float(np.mean([last[t] for t in travels])))


def run(args, model, law, road_class, importer, every=None):
    system = System(model, law, road_class, args.speed, args.sample_time or args.step, args.seed)
    every = every or 1
    if importer == "fmpy":
        return system, run_fmpy(system, args.stop, args.step, every)
    return system, run_libcosim(system, args.stop, args.step, every, first_row(system, args.stop))


def table(args):
    """Every law on classes B, C, D for both plants: Markdown (one row per plant and
    law, the classes side by side, the change against the passive car on class C),
    and the runs' figures."""
    results = {}
    every = int(round(args.stop / args.step))
    for model in ("QuarterCar", "FullCar"):
        for road_class in "BCD":
            for law in LAWS:
                system, rows = run(args, model, law, road_class, "fmpy", every)
                results[(model, road_class, law)] = summary(system, rows)
                print(f"control-cosim: {model} class {road_class} {law}: done", file=sys.stderr)
    lines = ["| plant | law | Wk comfort B / C / D [m/s2] | vs passive | tire load B / C / D [N] | vs passive "
             "| travel B / C / D [mm] | vs passive |",
             "|---|---|---|---|---|---|---|---|"]
    for model in ("QuarterCar", "FullCar"):
        passive = results[(model, "C", "passive")]
        for law in LAWS:
            cells = []
            for k, (scale, digits) in enumerate(((1.0, 3), (1.0, 0), (1000.0, 2))):
                values = " / ".join(f"{scale * results[(model, c, law)][k]:.{digits}f}" for c in "BCD")
                change = results[(model, "C", law)][k] / passive[k] - 1
                cells += [values, "" if law == "passive" else f"{100 * change:+.0f} %"]
            lines.append(f"| {model} | {law} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n", results


def plots(args, results, folder):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    folder.mkdir(parents=True, exist_ok=True)
    # Time plot: the quarter car on class C, 3 s of Wk-weighted body acceleration.
    window = (10.0, 13.0)
    short = argparse.Namespace(**{**vars(args), "stop": window[1]})
    fig, ax = plt.subplots(figsize=(8, 4))
    for law, style in (("passive", "k-"), ("skyhook", "C0-"), ("lqr", "C3-")):
        system, rows = run(short, "QuarterCar", law, "C", "fmpy")
        t = rows[:, 0]
        keep = t >= window[0]
        ax.plot(t[keep], rows[keep, 1 + system.record.index("acc_s_wk")], style, lw=0.8, label=law)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("Wk-weighted body acceleration [m/s2]")
    ax.set_title(f"QuarterCar on an ISO 8608 class C road at {args.speed:g} m/s")
    ax.legend()
    fig.tight_layout()
    fig.savefig(folder / "control-time.png", dpi=110)
    plt.close(fig)
    # Comfort against road holding, class C, relative to each plant's passive car.
    fig, ax = plt.subplots(figsize=(7, 5))
    for model, marker in (("QuarterCar", "o"), ("FullCar", "s")):
        p = results[(model, "C", "passive")]
        for k, law in enumerate(LAWS):
            f = results[(model, "C", law)]
            ax.scatter(f[1] / p[1], f[0] / p[0], marker=marker, color=f"C{k}",
                       label=law if model == "QuarterCar" else None)
    ax.axhline(1.0, color="grey", lw=0.5)
    ax.axvline(1.0, color="grey", lw=0.5)
    ax.set_xlabel("RMS dynamic tire load / passive (road holding)")
    ax.set_ylabel("Wk-weighted RMS acceleration / passive (comfort)")
    ax.set_title("Class C at 20 m/s: o QuarterCar, s FullCar (lower left is better)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(folder / "control-comfort-road-holding.png", dpi=110)
    plt.close(fig)


def parser():
    p = script_cli.Parser(prog="control-cosim", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--law", choices=list(LAWS), help="the control law of one run")
    p.add_argument("--table", action="store_true", help="every law on classes B, C, D for both plants")
    p.add_argument("--plots", metavar="DIR", help="with --table: draw the two plots into DIR")
    p.add_argument("--model", choices=list(CORNERS), default="QuarterCar", help="the plant (default: QuarterCar)")
    p.add_argument("--road-class", choices=list(CLASSES), default="C", help="ISO 8608 class (default: C)")
    p.add_argument("--speed", type=float, default=20.0, help="speed in m/s (default: 20)")
    p.add_argument("--seed", type=int, default=1, help="the road's random phases (default: 1)")
    p.add_argument("--sample-time", type=float, default=None, metavar="SECONDS",
                   help="the controllers' sample time (default: the step)")
    p.add_argument("--stop", type=float, default=60.0, help="stop time in s (default: 60)")
    p.add_argument("--step", type=float, default=1e-3, help="communication step in s (default: 0.001)")
    p.add_argument("--output-interval", type=float, default=None, metavar="SECONDS",
                   help="time between CSV rows, a whole number of steps (default: every step)")
    p.add_argument("--importer", choices=["fmpy", "libcosim"], default="fmpy", help="the master (default: fmpy)")
    p.add_argument("--out", default=str(DEFAULT_OUT),
                   help=f"the CSV of one run (default: {DEFAULT_OUT.relative_to(ROOT)})")
    return p


def check_arguments(args):
    if (args.law is None) == (not args.table):
        raise UsageError("give either --law LAW (one run) or --table")
    if args.plots and not args.table:
        raise UsageError("--plots needs --table")
    if not (math.isfinite(args.speed) and args.speed > 0):
        raise UsageError(f"--speed {args.speed:g} must be a positive finite number")
    if args.sample_time is not None and not (math.isfinite(args.sample_time) and args.sample_time > 0):
        raise UsageError(f"--sample-time {args.sample_time:g} must be a positive finite number")
    if not SUSPENSION.is_file():
        raise UsageError(f"{SUSPENSION} is missing: run scripts/build-fmu")
    for name in ("Road", "VehicleRoad", "QuarterCar", "FullCar", "Controller"):
        if not (FMU_DIR / f"{name}.fmu").is_file():
            raise UsageError(f"{FMU_DIR / name}.fmu is missing: run scripts/build-fmu")
    args.derivatives = False
    return check_run(args)


def main():
    args = parser().parse_args()
    try:
        every = check_arguments(args)
        if args.table:
            if args.plots:
                folder = pathlib.Path(args.plots)
                if folder.exists() and not folder.is_dir():
                    raise UsageError(f"--plots {folder} is a file, not a folder")
            for model in CORNERS:  # the parameters, checked by the FMUs before the work
                first_row(System(model, "lqr", "B", args.speed, args.step, args.seed), args.stop)
            text, results = table(args)
            sys.stdout.write(text)
            if args.plots:
                plots(args, results, pathlib.Path(args.plots))
            return
        system = System(args.model, args.law, args.road_class, args.speed, args.sample_time or args.step,
                        args.seed)
        first = first_row(system, args.stop)
        if args.importer == "fmpy":
            rows = run_fmpy(system, args.stop, args.step, every)
        else:
            rows = run_libcosim(system, args.stop, args.step, every, first)
    except UsageError as e:
        fail(str(e))
    with open(args.out, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["time"] + system.record)
        writer.writerows(rows.tolist())
    comfort, tire, travel = summary(system, rows)
    print(f"wrote {args.out} ({len(rows)} rows, {args.model}, {args.law}, class {args.road_class}, "
          f"{args.importer}): Wk comfort {comfort:.4f} m/s2, tire load {tire:.1f} N, travel {1000 * travel:.3f} mm")


if __name__ == "__main__":
    main()
