"""The split vehicle equals the whole one: Vehicle.ssp (VehicleRoad, four Corners,
Body) under the fmpy master of vehicle_cosim against FullCarOnRoad.ssp (the same road
driving FullCar with Karb_f = Karb_r = 0) run with derivatives at --reference-step.

For each road (a one-sided bump; an ISO 8608 class C road at 20 m/s with independent
left and right tracks) and each step, the error is the largest difference of the
body's heave, pitch and roll over the run, each relative to its own peak in the
reference, at the common output times (every 10 ms). The order between two steps is
log(e1 / e2) / log(h1 / h2). Prints the table as Markdown and writes
convergence.csv and convergence.png to --out."""

import argparse
import csv
import math
import pathlib
import sys

import numpy as np

from cosim import SSP_DIR, UsageError, multiple
from vehicle_cosim import run_fmpy
import script_cli

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_OUT = ROOT / "target" / "convergence"
OUTPUT_INTERVAL = 1e-2
BODY_MOTION = ("zs", "pitch", "roll")
NO_ROLL_BARS = {"Karb_f": 0.0, "Karb_r": 0.0}
ROADS = {
    "bump": {},
    "iso-C": {"profile": 5, "iso_class": 3, "speed": 20.0, "right_track": 2},
}


def fail(message):
    script_cli.fail("vehicle-convergence", message)


def body_motion(header, rows, component):
    return np.column_stack([rows[:, header.index(f"{component}.{v}")] for v in BODY_MOTION])


def error(split, whole):
    """The largest difference of each body motion relative to its peak, worst of three."""
    peaks = np.max(np.abs(whole), axis=0)
    return float(np.max(np.max(np.abs(split - whole), axis=0) / peaks))


def study(steps, stop, reference_step, progress=print):
    """{road: {"zoh"|"derivatives": [error per step]}} and the reference peaks."""
    results = {}
    for road, road_params in ROADS.items():
        header, rows = run_fmpy(SSP_DIR / "FullCarOnRoad.ssp", {"Road": road_params, "FullCar": NO_ROLL_BARS},
                                stop, reference_step, derivatives=True,
                                every=multiple(OUTPUT_INTERVAL, reference_step))
        whole = body_motion(header, rows, "FullCar")
        results[road] = {}
        for coupling in ("zoh", "derivatives"):
            errors = []
            for step in steps:
                header, rows = run_fmpy(SSP_DIR / "Vehicle.ssp", {"Road": road_params}, stop, step,
                                        derivatives=coupling == "derivatives",
                                        every=multiple(OUTPUT_INTERVAL, step))
                errors.append(error(body_motion(header, rows, "Body"), whole))
                progress(f"{road:6s} {coupling:11s} h = {step:.0e} s: error {errors[-1]:.3e}")
            results[road][coupling] = errors
    return results


def orders(steps, errors):
    return [math.nan] + [math.log(e1 / e2) / math.log(h1 / h2)
                         for h1, h2, e1, e2 in zip(steps, steps[1:], errors, errors[1:])]


def table(steps, results):
    lines = []
    for road, by_coupling in results.items():
        lines += [f"**{road}**", "",
                  "| step [s] | error, zero-order hold | order | error, with derivatives | order |",
                  "|---:|---:|---:|---:|---:|"]
        zoh, der = by_coupling["zoh"], by_coupling["derivatives"]
        for h, e0, p0, e1, p1 in zip(steps, zoh, orders(steps, zoh), der, orders(steps, der)):
            fmt = (lambda p: "" if math.isnan(p) else f"{p:.2f}")
            lines.append(f"| {h:.0e} | {e0:.2e} | {fmt(p0)} | {e1:.2e} | {fmt(p1)} |")
        lines.append("")
    return "\n".join(lines)


def plot(steps, results, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for road, by_coupling in results.items():
        for coupling, marker in (("zoh", "o"), ("derivatives", "s")):
            ax.loglog(steps, by_coupling[coupling], marker=marker, label=f"{road}, {coupling}")
    h = np.array(steps)
    anchor = results["bump"]
    ax.loglog(h, anchor["zoh"][0] * h / h[0], "k:", lw=0.8, label="slope 1")
    ax.loglog(h, anchor["derivatives"][0] * (h / h[0]) ** 2, "k--", lw=0.8, label="slope 2")
    ax.set_xlabel("communication step h [s]")
    ax.set_ylabel("max body-motion error / peak")
    ax.set_title("Vehicle.ssp (split at the mounts) against FullCar (Karb = 0)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def parse_steps(text):
    try:
        steps = [float(s) for s in text.split(",")]
    except ValueError:
        raise UsageError(f"--steps {text}: expected numbers separated by commas") from None
    for step in steps:
        if not (math.isfinite(step) and step > 0) or multiple(OUTPUT_INTERVAL, step) is None:
            raise UsageError(f"--steps: {step:g} does not divide the 10 ms output interval")
    if len(steps) < 2 or steps != sorted(steps, reverse=True):
        raise UsageError("--steps: give at least two steps, largest first")
    return steps


def main():
    p = script_cli.Parser(prog="vehicle-convergence", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--steps", default="1e-2,1e-3,1e-4,1e-5",
                   help="communication steps, largest first (default: 1e-2,1e-3,1e-4,1e-5)")
    p.add_argument("--stop", type=float, default=2.0, help="stop time in s (default: 2)")
    p.add_argument("--reference-step", type=float, default=1e-5,
                   help="FullCar's step, with derivatives (default: 1e-5)")
    p.add_argument("--out", default=str(DEFAULT_OUT),
                   help=f"folder for convergence.csv and convergence.png (default: "
                        f"{DEFAULT_OUT.relative_to(ROOT)})")
    args = p.parse_args()
    try:
        steps = parse_steps(args.steps)
        for name, value in (("--stop", args.stop), ("--reference-step", args.reference_step)):
            if not (math.isfinite(value) and value > 0):
                raise UsageError(f"{name} must be a positive finite number")
        if multiple(OUTPUT_INTERVAL, args.reference_step) is None:
            raise UsageError(f"--reference-step {args.reference_step:g} does not divide the 10 ms output interval")
        if multiple(args.stop, OUTPUT_INTERVAL) is None:
            raise UsageError(f"--stop {args.stop:g} is not a whole number of 10 ms")
        for name in ("Vehicle.ssp", "FullCarOnRoad.ssp"):
            if not (SSP_DIR / name).is_file():
                raise UsageError(f"{SSP_DIR / name} is missing: run scripts/build-fmu")
        out = pathlib.Path(args.out)
        if out.exists() and not out.is_dir():
            raise UsageError(f"--out {out} is a file, not a folder")
        out.mkdir(parents=True, exist_ok=True)
        results = study(steps, args.stop, args.reference_step,
                        progress=lambda line: print(line, file=sys.stderr))
    except UsageError as e:
        fail(str(e))
    with open(out / "convergence.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["road", "coupling"] + [f"{h:g}" for h in steps])
        for road, by_coupling in results.items():
            for coupling, errors in by_coupling.items():
                writer.writerow([road, coupling] + [repr(e) for e in errors])
    plot(steps, results, out / "convergence.png")
    print(table(steps, results))
    print(f"wrote {out / 'convergence.csv'} and {out / 'convergence.png'}")


if __name__ == "__main__":
    main()
