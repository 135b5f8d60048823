"""Paper 2's Table 1 on its rig as built (Rig.fmu with fmpy): experiments A-D (pulse
width 50, 75, 50, 25 %; period 1, 1, 2, 2 s; 4 s each) for body masses Ms = 4.29, 4.59
and 4.79 kg with Mu = 1.48 kg, the valve's square wave at 0.4 MPa driving plate 1.
Beside each run, the linear quarter car (QuarterCar.fmu with Ks + K_gas, Bs, Kt; no
gravity, no friction) on the road the rig's plate 1 made: paper 2's simulation.

Writes one CSV per run and one PNG per experiment (the rig against the linear model,
body as in paper 2's Fig. 4, tire as in its Fig. 5), prints a row per run, then each of
paper 2's observations as reproduced or not, with the numbers it rests on.
--param NAME=VALUE sets a parameter of the rig (its page lists them and which are
assumptions); the observations are judged again for that rig."""

import csv
import os
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cosim  # noqa: E402
import script_cli  # noqa: E402
from script_cli import UsageError  # noqa: E402

EXPERIMENTS = {"A": (50.0, 1.0), "B": (75.0, 1.0), "C": (50.0, 2.0), "D": (25.0, 2.0)}
BODY_MASSES = [4.29, 4.59, 4.79]
STOP, STEP = 4.0, 1e-3
STEPS = round(STOP / STEP)
COLOURS = {4.29: "black", 4.59: "goldenrod", 4.79: "deeppink"}  # as paper 2's figures
RIG_OUTPUTS = ["z_plate", "z_wheel", "z_body"]
# A plate is back at its start when within this share of its peak.
RETURNED = 0.05
# Ripple is a reading's content above this frequency [Hz]: above the body's mode (about
# 2 Hz) and below the wheel's (about 9 Hz).
RIPPLE = 5.0


def fail(message):
    script_cli.fail("seed2-experiments", message)


def valve(width, period):
    """The valve at the start of each step: open for the first `width` % of each period."""
    k = np.arange(STEPS)
    return (k % round(period / STEP) < round(width / 100 * period / STEP)).astype(float)


def run_rig(params, command):
    """The rig's IR readings at every step's end, from t = 0."""
    rig = cosim.Slave(cosim.FMU_DIR / "Rig.fmu", "Rig")
    try:
        rig.start(params, STOP)
        rig.exit_initialization()
        valve_ref, refs = rig.vr["valve"], [rig.vr[n] for n in RIG_OUTPUTS]
        rows = [rig.fmu.getReal(refs)]
        for k in range(STEPS):
            rig.fmu.setReal([valve_ref], [command[k]])
            rig.fmu.doStep(k * STEP, STEP)
            rows.append(rig.fmu.getReal(refs))
        rows = np.array(rows)
        return {name: rows[:, i] for i, name in enumerate(RIG_OUTPUTS)}
    finally:
        rig.close()


def run_linear(params, road):
    """QuarterCar on `road` (sampled at every step's end), the road linear over each step
    as its derivative says: zs and zu at every step's end."""
    car = cosim.Slave(cosim.FMU_DIR / "QuarterCar.fmu", "QuarterCar")
    try:
        car.start(params, STOP)
        car.exit_initialization()
        zr, refs = car.vr["zr"], [car.vr["zs"], car.vr["zu"]]
        rows = [car.fmu.getReal(refs)]
        for k in range(STEPS):
            car.fmu.setReal([zr], [road[k]])
            car.fmu.setRealInputDerivatives([zr], [1], [(road[k + 1] - road[k]) / STEP])
            car.fmu.doStep(k * STEP, STEP)
            rows.append(car.fmu.getReal(refs))
        rows = np.array(rows)
        return rows[:, 0], rows[:, 1]
    finally:
        car.close()


def linear_twin(rig_params):
    """The QuarterCar parameters of the rig's stack: Ks + K_gas for Ks."""
    import fmpy

    description = fmpy.read_model_description(str(cosim.FMU_DIR / "Rig.fmu"))
    start = {v.name: float(v.start) for v in description.modelVariables
             if v.causality == "parameter" and v.start is not None}
    p = dict(start, **rig_params)
    return {"Ms": p["Ms"], "Mu": p["Mu"], "Ks": p["Ks"] + p["K_gas"], "Bs": p["Bs"], "Kt": p["Kt"], "Bt": 0.0}


def measures(run):
    """A run's figures [mm]."""
    body, wheel = run["z_body"], run["z_wheel"]

    def ripple(z):
        """The RMS of the reading's content above RIPPLE Hz (the run's trend removed)."""
        spectrum = np.fft.rfft(z - np.linspace(z[0], z[-1], len(z)))
        spectrum[np.fft.rfftfreq(len(z), STEP) < RIPPLE] = 0.0
        return float(np.sqrt(np.mean(np.fft.irfft(spectrum, len(z)) ** 2)))

    return {
        "body_peak": 1e3 * body.max(),
        "undershoot": -1e3 * body.min(),
        "tire_peak": 1e3 * wheel.max(),
        "body_rest": 1e3 * abs(body[-1]),
        "tire_rest": 1e3 * abs(wheel[-1]),
        "body_ripple": 1e3 * ripple(body),
        "tire_ripple": 1e3 * ripple(wheel),
        "travel": 1e3 * float(np.sum(np.abs(np.diff(body)))),
        "linear_travel": 1e3 * float(np.sum(np.abs(np.diff(run["linear_zs"])))),
    }


def listing(values):
    return ", ".join(f"{v:.2f}" for v in values)


def observations(figures):
    """Each of paper 2's observations: (reproduced?, what it says, the numbers)."""
    out = []
    by = {e: [figures[(e, ms)] for ms in BODY_MASSES] for e in EXPERIMENTS}
    masses = " / ".join(f"{ms}" for ms in BODY_MASSES)

    def across(key, better):
        ok = all(better(a[key], b[key]) for runs in by.values() for a, b in zip(runs, runs[1:]))
        numbers = "; ".join(f"{e}: {listing(r[key] for r in runs)}" for e, runs in by.items())
        return ok, numbers

    ok, numbers = across("undershoot", lambda light, heavy: heavy > light)
    out.append((ok, "heavier bodies undershoot more", f"body undershoot [mm] for Ms = {masses} kg, {numbers}"))
    ok, numbers = across("body_peak", lambda light, heavy: heavy < light)
    out.append((ok, "the peak magnitude decreases as Ms increases",
                f"body peak [mm] for Ms = {masses} kg, {numbers}"))
    runs = list(figures.values())
    ok = all(r["body_ripple"] < r["tire_ripple"] for r in runs)
    ratios = [r["body_ripple"] / r["tire_ripple"] for r in runs]
    out.append((ok, "the body is smoother than the tire",
                f"the body's ripple (its reading's RMS above {RIPPLE:g} Hz) over the tire's: "
                f"{min(ratios):.2f} to {max(ratios):.2f} over the 12 runs"))
    tire_back = [r["tire_rest"] <= RETURNED * r["tire_peak"] for r in runs]
    body_off = [r["body_rest"] > RETURNED * r["body_peak"] for r in runs]
    ok = all(tire_back) and all(body_off)
    out.append((ok, "the tire returns to its starting position and the body does not fully return",
                f"at the end of the run (in the last off phase), from the start: tire {listing(r['tire_rest'] for r in runs)} mm "
                f"(within {RETURNED:.0%} of its peak in {sum(tire_back)} of 12 runs), body "
                f"{listing(r['body_rest'] for r in runs)} mm (beyond {RETURNED:.0%} of its peak in "
                f"{sum(body_off)} of 12)"))
    ok = all(r["travel"] < r["linear_travel"] for r in runs)
    out.append((ok, "the rig oscillates less than the linear simulation",
                f"the body's total travel (the sum of |change| of its reading) [mm], rig against linear: "
                + "; ".join(f"{e} {ms}: {figures[(e, ms)]['travel']:.1f} / {figures[(e, ms)]['linear_travel']:.1f}"
                            for e in EXPERIMENTS for ms in BODY_MASSES[:1] + BODY_MASSES[-1:])
                + " (Ms = 4.29 and 4.79 kg)"))
    return out


def check_arguments(args):
    for name in ("Rig.fmu", "QuarterCar.fmu"):
        if not (cosim.FMU_DIR / name).is_file():
            raise UsageError(f"{cosim.FMU_DIR / name} is missing: run scripts/build-fmu")
    params = cosim.parse_params(args.param, "--param", "Rig")
    if "Ms" in params:
        raise UsageError("--param Ms: Table 1 sets Ms (4.29, 4.59, 4.79 kg)")
    for ms in BODY_MASSES:  # the rig's own checks, before any run
        rig = cosim.Slave(cosim.FMU_DIR / "Rig.fmu", "Rig")
        try:
            rig.start(dict(params, Ms=ms), STOP)
            rig.exit_initialization()
        finally:
            rig.close()
    out = pathlib.Path(args.out)
    existing = out
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir() or not os.access(existing, os.W_OK):
        raise UsageError(f"--out {out}: {existing} is not a writable folder")
    return params, out


def main():
    parser = script_cli.Parser(prog="seed2-experiments", description=__doc__,
                               formatter_class=__import__("argparse").RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=str(cosim.ROOT / "target" / "seed2"),
                        help="folder for CSVs and PNGs (default: target/seed2)")
    parser.add_argument("--param", action="append", metavar="NAME=VALUE",
                        help="a parameter of the rig (repeatable), e.g. F_body=0 or bore=0.025")
    args = parser.parse_args()
    try:
        params, out = check_arguments(args)
    except UsageError as error:
        fail(str(error))
    out.mkdir(parents=True, exist_ok=True)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    time = np.arange(STEPS + 1) * STEP
    figures = {}
    print(f"{'run':>8} {'body peak':>10} {'undershoot':>11} {'tire peak':>10} {'body rest':>10} "
          f"{'tire rest':>10} {'travel':>8} {'linear':>8}   [mm]")
    for experiment, (width, period) in EXPERIMENTS.items():
        command = valve(width, period)
        fig, (body_ax, tire_ax) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
        for ms in BODY_MASSES:
            run = run_rig(dict(params, Ms=ms), command)
            run["linear_zs"], run["linear_zu"] = run_linear(dict(linear_twin(params), Ms=ms), run["z_plate"])
            run["valve"] = np.append(command, command[-1])
            with open(out / f"experiment_{experiment}_Ms_{ms:.2f}.csv", "w", newline="") as f:
                writer = csv.writer(f)
                names = ["time", "valve", "z_plate", "z_wheel", "z_body", "linear_zs", "linear_zu"]
                writer.writerow(names)
                writer.writerows(np.column_stack([time] + [run[n] for n in names[1:]]).tolist())
            f_ = figures[(experiment, ms)] = measures(run)
            print(f"{experiment} {ms:.2f} {f_['body_peak']:10.3f} {f_['undershoot']:11.3f} {f_['tire_peak']:10.3f} "
                  f"{f_['body_rest']:10.3f} {f_['tire_rest']:10.3f} {f_['travel']:8.2f} {f_['linear_travel']:8.2f}")
            colour = COLOURS[ms]
            body_ax.plot(time, 1e3 * run["z_body"], color=colour, label=f"rig, Ms = {ms} kg")
            body_ax.plot(time, 1e3 * run["linear_zs"], "--", color=colour, linewidth=0.8, label="linear")
            tire_ax.plot(time, 1e3 * run["z_wheel"], color=colour, label=f"rig, Ms = {ms} kg")
            tire_ax.plot(time, 1e3 * run["linear_zu"], "--", color=colour, linewidth=0.8, label="linear")
        for ax in (body_ax, tire_ax):
            ax.plot(time, 1e3 * run["z_plate"], color="royalblue", linewidth=1, label="plate 1 (road)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, loc="upper right", ncol=2)
        body_ax.set_ylabel("body (plate 3) [mm]")
        tire_ax.set_ylabel("tire (plate 2) [mm]")
        tire_ax.set_xlabel("time [s]")
        body_ax.set_title(f"Paper 2 experiment {experiment} on the rig as built: pulse width {width:.0f} %, "
                          f"period {period:.0f} s, 0.4 MPa")
        fig.tight_layout()
        fig.savefig(out / f"experiment_{experiment}.png", dpi=100)
        plt.close(fig)
    print()
    for ok, claim, numbers in observations(figures):
        print(f"{'reproduced' if ok else 'NOT reproduced'}: {claim}. {numbers}")
    print(f"\nwrote 12 CSVs and 4 PNGs to {out}")


if __name__ == "__main__":
    main()
