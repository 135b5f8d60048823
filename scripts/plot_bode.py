"""Turn `suspension analyze --bode` CSV (and its --json report, for the mode
frequencies) into a PNG Bode plot of zs/zr, acc_s/zr, susp_defl/zr and tire_defl/zr."""

import argparse
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PLOTTED = [
    ("zs/zr", "body displacement zs/zr"),
    ("acc_s/zr", "body acceleration acc_s/zr [1/s2]"),
    ("susp_defl/zr", "suspension deflection susp_defl/zr"),
    ("tire_defl/zr", "tire deflection tire_defl/zr"),
]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot-bode: {path} has no data rows")
    missing = [f"{n}_magnitude_db" for n, _ in PLOTTED if f"{n}_magnitude_db" not in rows[0]]
    if "frequency_hz" not in rows[0] or missing:
        sys.exit(f"plot-bode: {path} is not `suspension analyze --bode` output (missing {missing or 'frequency_hz'})")
    columns = {key: [float(r[key]) for r in rows] for key in rows[0]}
    return columns


def main():
    parser = argparse.ArgumentParser(prog="plot-bode", description=__doc__)
    parser.add_argument("csv", help="Bode CSV from `suspension analyze --bode FILE.csv`")
    parser.add_argument("analysis", help="JSON from `suspension analyze --json` with the same parameters")
    parser.add_argument("png", help="the PNG to write")
    args = parser.parse_args()
    data = read_csv(args.csv)
    try:
        with open(args.analysis) as f:
            modes = json.load(f)["modes"]
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"plot-bode: cannot read the modes from {args.analysis}: {e}")

    f = data["frequency_hz"]
    fig, (mag, phase) = plt.subplots(2, 1, sharex=True, figsize=(9, 7))
    for name, label in PLOTTED:
        mag.semilogx(f, data[f"{name}_magnitude_db"], label=label)
        phase.semilogx(f, data[f"{name}_phase_deg"], label=label)
    for mode, style in zip(modes, ["--", ":"]):
        for ax in (mag, phase):
            ax.axvline(mode["natural_frequency_hz"], color="gray", linestyle=style)
        mag.annotate(f"{mode['name']}\n{mode['natural_frequency_hz']:.2f} Hz",
                     (mode["natural_frequency_hz"], 0.97), xycoords=("data", "axes fraction"),
                     ha="left", va="top", fontsize=8, color="dimgray")
    mag.set_ylabel("magnitude [dB]")
    phase.set_ylabel("phase [deg]")
    phase.set_xlabel("frequency [Hz]")
    mag.set_title("Quarter car: road-to-response Bode plot")
    mag.grid(True, which="both", alpha=0.3)
    phase.grid(True, which="both", alpha=0.3)
    mag.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    fig.savefig(args.png, dpi=110)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
