"""Seed 2's Table 1 through the FMUs: experiments A-D (pulse width 50, 75, 50, 25 %;
period 1, 1, 2, 2 s; 4 s each) for body masses Ms = 4.29, 4.59, 4.79 kg with
Mu = 1.48 kg. Writes one CSV per run and one PNG per experiment (body displacement as
in seed 2's Fig. 4, tire displacement as in its Fig. 5), and prints per run the peak,
the undershoot and where body and tire are at the end of the last pulse's off phase
(seed 2: the tire returns to its start, the body does not fully return).

With --friction F (N) the strut has dry friction F (seed 2 blames friction for the
gap between its rig and its simulation), with --frame-friction F each plate has dry
friction F against the rig's frame (its bearings); experiment A is then also plotted
linear against friction (experiment_A_friction.png).

The paper gives no spring or damper constants, only that kt is stiffer than ks; the
laboratory-scale set and the road below are assumptions (see docs/cosimulation.md)."""

import csv
import os
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cosim  # noqa: E402
import script_cli  # noqa: E402


def fail(message):
    script_cli.fail("seed2-experiments", message)

EXPERIMENTS = {"A": (50.0, 1.0), "B": (75.0, 1.0), "C": (50.0, 2.0), "D": (25.0, 2.0)}
BODY_MASSES = [4.29, 4.59, 4.79]
RIG = {"Mu": 1.48, "Ks": 800.0, "Bs": 12.0, "Kt": 4000.0, "Bt": 0.0}
ROAD = {"profile": 1, "pulse_amplitude": 0.01, "pulse_start": 0.0, "pulse_time_constant": 0.15}
STOP, STEP = 4.0, 1e-3
COLOURS = {4.29: "black", 4.59: "goldenrod", 4.79: "deeppink"}  # as seed 2's figures


def run(experiment, ms, friction=None):
    from fmpy.fmi1 import FMICallException

    width, period = EXPERIMENTS[experiment]
    road = dict(ROAD, pulse_width=width, pulse_period=period)
    try:
        rows = cosim.run_fmpy(road, dict(RIG, Ms=ms, **(friction or {})), STOP, STEP, derivatives=True)
    except FMICallException:
        reason = cosim.ERRORS[-1][1] if cosim.ERRORS else "refused without a message"
        fail(f"experiment {experiment}, Ms = {ms} kg: {reason}")
    return {name: rows[:, i] for i, name in enumerate(["time", "zr"] + cosim.CAR_OUTPUTS)}


def main():
    parser = script_cli.Parser(prog="seed2-experiments", description=__doc__)
    parser.add_argument("--out", default=str(cosim.ROOT / "target" / "seed2"),
                        help="folder for CSVs and PNGs (default: target/seed2)")
    parser.add_argument("--friction", type=str, default="0", metavar="F",
                        help="dry friction in the strut [N] (default 0: none)")
    parser.add_argument("--frame-friction", type=str, default="0", metavar="F",
                        help="dry friction of each plate against the frame [N] (default 0: none)")
    args = parser.parse_args()
    forces = {}
    for option, text in (("--friction", args.friction), ("--frame-friction", args.frame_friction)):
        try:
            value = float(text)
        except ValueError:
            value = float("nan")
        if not (np.isfinite(value) and value >= 0.0):
            fail(f"{option} {text}: a friction force must be a finite number >= 0 N")
        forces[option] = value
    friction = {"F_strut": forces["--friction"], "F_body": forces["--frame-friction"],
                "F_wheel": forces["--frame-friction"]}
    with_friction = any(v > 0 for v in friction.values())
    for name in ("Road.fmu", "QuarterCar.fmu"):
        if not (cosim.FMU_DIR / name).is_file():
            fail(f"{cosim.FMU_DIR / name} is missing: run scripts/build-fmu")
    out = pathlib.Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        fail(f"cannot create {out}: {e.strerror}")
    if not os.access(out, os.W_OK):
        fail(f"{out} is not writable")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    print(f"{'run':>10} {'body peak [mm]':>15} {'body undershoot [mm]':>21} {'tire peak [mm]':>15} "
          f"{'body - road at rest [mm]':>25} {'tire - road at rest [mm]':>25}")
    for experiment, (width, period) in EXPERIMENTS.items():
        fig, (body, tire) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
        for ms in BODY_MASSES:
            r = run(experiment, ms, friction if with_friction else None)
            path = out / f"experiment_{experiment}_Ms_{ms:.2f}.csv"
            with open(path, "w", newline="") as f:
                writer = csv.writer(f)
                writer.writerow(list(r))
                writer.writerows(np.column_stack(list(r.values())).tolist())
            # The last sample before the run ends, in the last pulse's off phase.
            rest = np.searchsorted(r["time"], STOP - STEP / 2) - 1
            print(f"{experiment + ' ' + format(ms, '.2f'):>10} {1e3 * r['zs'].max():15.3f} "
                  f"{1e3 * r['zs'].min():21.3f} {1e3 * r['zu'].max():15.3f} "
                  f"{1e3 * (r['zs'] - r['zr'])[rest]:25.4f} {1e3 * (r['zu'] - r['zr'])[rest]:25.4f}")
            body.plot(r["time"], 1e3 * r["zs"], color=COLOURS[ms], label=f"Ms = {ms} kg")
            tire.plot(r["time"], 1e3 * r["zu"], color=COLOURS[ms], label=f"Ms = {ms} kg")
        for ax in (body, tire):
            ax.plot(r["time"], 1e3 * r["zr"], color="royalblue", linewidth=1, label="road zr")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8, loc="upper right")
        body.set_ylabel("body displacement zs [mm]")
        tire.set_ylabel("tire displacement zu [mm]")
        tire.set_xlabel("time [s]")
        body.set_title(f"Seed 2 experiment {experiment}: pulse width {width:.0f} %, period {period:.0f} s")
        fig.tight_layout()
        png = out / f"experiment_{experiment}.png"
        fig.savefig(png, dpi=100)
        plt.close(fig)
    pngs = 4
    if with_friction:
        fig, (body, tire) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
        ms = BODY_MASSES[0]
        for label, r, style in (("linear", run("A", ms), "--"), ("with friction", run("A", ms, friction), "-")):
            body.plot(r["time"], 1e3 * r["zs"], style, color="black", label=f"{label}")
            tire.plot(r["time"], 1e3 * r["zu"], style, color="black", label=f"{label}")
        for ax in (body, tire):
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8, loc="upper right")
        body.set_ylabel("body displacement zs [mm]")
        tire.set_ylabel("tire displacement zu [mm]")
        tire.set_xlabel("time [s]")
        body.set_title(f"Seed 2 experiment A, Ms = {ms} kg: linear against strut friction "
                       f"{friction['F_strut']:g} N, frame friction {friction['F_body']:g} N")
        fig.tight_layout()
        fig.savefig(out / "experiment_A_friction.png", dpi=100)
        plt.close(fig)
        pngs += 1
    print(f"wrote 12 CSVs and {pngs} PNGs to {out}")


if __name__ == "__main__":
    main()
