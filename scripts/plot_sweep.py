"""Turn `suspension sweep` CSV into the carpet plot of the ride-handling conflict:
ride comfort (the RMS Wk-weighted body or seat acceleration) against road holding (the
RMS dynamic tire force), one line per value of each swept parameter (at most --lines
per parameter), the suspension travel (RMS deflection) as the colour of each design.
With two or more wheels the first wheel's columns are used unless --x and --colour
name others."""

import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import script_cli  # noqa: E402


def fail(message):
    script_cli.fail("plot-sweep", message)


def read(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror}")
    if len(rows) < 3:
        fail(f"{path} has fewer than two designs")
    header, body = rows[0], rows[1:]
    try:
        data = {name: [float(r[k]) for r in body] for k, name in enumerate(header)}
    except (IndexError, ValueError):
        fail(f"{path} has a short row or a value that is not a number")
    axes = [n for n in header if not n.startswith("rms_")]
    if not axes or len(axes) == len(header):
        fail(f"{path} is not `suspension sweep` output (swept parameters, then rms_ columns)")
    return header, axes, data


def pick(header, prefix, chosen):
    if chosen:
        if chosen not in header:
            fail(f"no column {chosen} (the CSV has {', '.join(header)})")
        return chosen
    found = [n for n in header if n.startswith(prefix)]
    if not found:
        fail(f"no {prefix}* column")
    return found[0]


def main():
    parser = script_cli.Parser(prog="plot-sweep", description=__doc__)
    parser.add_argument("csv", help="CSV from `suspension sweep --out FILE.csv`")
    parser.add_argument("png", help="the PNG to write")
    parser.add_argument("--x", help="road-holding column (default: the first rms_tire_force*)")
    parser.add_argument("--y", help="comfort column (default: rms_acc_s_wk or rms_acc_seat_wk)")
    parser.add_argument("--colour", help="colour column (default: the first rms_susp_defl*)")
    parser.add_argument("--lines", type=int, default=8, help="lines drawn per swept parameter (default 8)")
    parser.add_argument("--title", default=None, help="title above the plot")
    args = parser.parse_args()
    if args.lines < 1:
        fail("--lines must be at least 1")
    header, axes, data = read(args.csv)
    x, y = pick(header, "rms_tire_force", args.x), pick(header, "rms_acc_", args.y)
    colour = pick(header, "rms_susp_defl", args.colour)
    if not all(math.isfinite(v) for v in data[x] + data[y] + data[colour]):
        fail("a figure is not finite (a tire damper makes the tire force unbounded): choose other columns")

    fig, ax = plt.subplots(figsize=(9, 6.5))
    points = ax.scatter(data[x], data[y], c=[1000 * v for v in data[colour]], s=5, cmap="viridis", zorder=1)
    fig.colorbar(points, ax=ax, label=f"{colour} [mm]")
    styles = ["-", "--"]
    for k, axis in enumerate(axes[:2]):
        levels = sorted(set(data[axis]))
        step = max(1, math.ceil(len(levels) / args.lines))
        shown = levels[::step]
        if levels[-1] not in shown:
            shown[-1] = levels[-1]  # the grid's end, in place of a label next to it
        for level in shown:
            members = [i for i, v in enumerate(data[axis]) if v == level]
            if len(members) < 2:
                continue
            xs, ys = [data[x][i] for i in members], [data[y][i] for i in members]
            ax.plot(xs, ys, styles[k], color="0.15" if k == 0 else "firebrick", linewidth=0.9, zorder=2)
            # The first parameter's lines are labelled where the second is smallest,
            # the second's where the first is largest: the two families apart.
            at = 0 if k == 0 else -1
            ax.annotate(f"{axis}={level:g}", (xs[at], ys[at]), fontsize=7,
                        color="0.15" if k == 0 else "firebrick", xytext=(4, -2), textcoords="offset points")
    ax.set_xlabel(f"road holding: {x} [N]")
    ax.set_ylabel(f"ride comfort: {y} [m/s2]")
    families = " and ".join(f"constant {a} ({s})" for a, s in zip(axes[:2], ["solid", "dashed red"]))
    ax.set_title(args.title or f"Carpet plot: lines of {families}")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    try:
        fig.savefig(args.png, dpi=130)
    except OSError as e:
        fail(f"cannot write {args.png}: {e.strerror}")


if __name__ == "__main__":
    main()
