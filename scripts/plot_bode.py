"""Turn `suspension analyze --bode` CSV (and its --json report, for the mode
frequencies) into a PNG Bode plot: for the quarter car zs/zr, acc_s/zr, susp_defl/zr
and tire_defl/zr; for another model (--model HalfCar, FullCar) every reported
response to its first road input."""

import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import script_cli  # noqa: E402


def fail(message):
    script_cli.fail("plot-bode", message)

PLOTTED = [
    ("zs/zr", "body displacement zs/zr"),
    ("acc_s/zr", "body acceleration acc_s/zr [1/s2]"),
    ("susp_defl/zr", "suspension deflection susp_defl/zr"),
    ("tire_defl/zr", "tire deflection tire_defl/zr"),
]


def read_csv(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror}")
    if not rows:
        fail(f"{path} has no data rows")
    if "frequency_hz" not in rows[0] or not any(k.endswith("_magnitude_db") for k in rows[0]):
        fail(f"{path} is not `suspension analyze --bode` output (no frequency_hz "
                 "or magnitude columns)")
    try:
        return {key: [float(r[key]) for r in rows] for key in rows[0]}
    except (TypeError, ValueError):
        fail(f"{path} has a value that is not a number")


def curves(data):
    """(column stem, label) pairs to plot: the quarter car's four, or every response
    to the first road input of another model."""
    names = [k[: -len("_magnitude_db")] for k in data if k.endswith("_magnitude_db")]
    if all(n in names for n, _ in PLOTTED):
        return PLOTTED
    road = next((n.split("/")[1] for n in names if n.split("/")[1].startswith("zr")), None)
    if road is None:
        fail("the CSV has no response to a road input (zr...)")
    return [(n, n) for n in names if n.endswith("/" + road)]


def main():
    parser = script_cli.Parser(prog="plot-bode", description=__doc__)
    parser.add_argument("csv", help="Bode CSV from `suspension analyze --bode FILE.csv`")
    parser.add_argument("analysis", help="JSON from `suspension analyze --json` with the same parameters")
    parser.add_argument("png", help="the PNG to write")
    args = parser.parse_args()
    data = read_csv(args.csv)
    try:
        with open(args.analysis) as f:
            report = json.load(f)
        modes = report["modes"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        fail(f"cannot read the modes from {args.analysis}: {e}")
    title = report.get("model", "Quarter car") if isinstance(report, dict) else "Quarter car"

    f = data["frequency_hz"]
    fig, (mag, phase) = plt.subplots(2, 1, sharex=True, figsize=(9, 7))
    for name, label in curves(data):
        mag.semilogx(f, data[f"{name}_magnitude_db"], label=label)
        phase.semilogx(f, data[f"{name}_phase_deg"], label=label)
    for i, (mode, style) in enumerate(zip(modes, ["--", ":", "-.", (0, (1, 3)), "--", ":", "-."])):
        for ax in (mag, phase):
            ax.axvline(mode["natural_frequency_hz"], color="gray", linestyle=style)
        mag.annotate(f"{mode['name']} {mode['natural_frequency_hz']:.2f} Hz",
                     (mode["natural_frequency_hz"], 0.97 - 0.06 * (i % 4)), xycoords=("data", "axes fraction"),
                     ha="left", va="top", fontsize=8, color="dimgray")
    mag.set_ylabel("magnitude [dB]")
    phase.set_ylabel("phase [deg]")
    phase.set_xlabel("frequency [Hz]")
    mag.set_title(f"{title}: road-to-response Bode plot")
    mag.grid(True, which="both", alpha=0.3)
    phase.grid(True, which="both", alpha=0.3)
    mag.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    try:
        fig.savefig(args.png, dpi=110)
    except OSError as e:
        fail(f"cannot write {args.png}: {e.strerror}")
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
