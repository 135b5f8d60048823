"""`suspension-campaign`: :func:`suspension_fmu.campaign` from a shell.

Every argument and every design is checked before any work starts; a refusal is one
line on stderr and exit status 2."""

import argparse
import pathlib
import sys


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise _Usage(message)


class _Usage(Exception):
    pass


def _parser():
    parser = _Parser(
        prog="suspension-campaign",
        description="Run every design of a CSV or Parquet table (one row per design, columns named as the "
                    "model's parameters) on every road, on Dask, and write the results as a Parquet dataset.",
    )
    parser.add_argument("designs", help="CSV or Parquet file of designs")
    parser.add_argument("--road", action="append", required=True,
                        help="iso:CLASS or iso:CLASS:SEED (A to H, at 20 m/s); repeat for several roads")
    parser.add_argument("--duration", type=float, required=True, help="seconds of each run")
    parser.add_argument("--step", type=float, default=1e-3, help="communication step [s] (default 0.001)")
    parser.add_argument("--model", default="QuarterCar", help="the model (default QuarterCar)")
    parser.add_argument("--out", required=True, help="a new folder for the Parquet dataset")
    parser.add_argument("--scheduler", help="a Dask scheduler's address (default: a local cluster)")
    parser.add_argument("--designs-per-task", type=int, help="designs per Dask task (default: about 1 s of work)")
    return parser


def main(argv):
    import pandas as pd

    from . import SuspensionError, campaign

    try:
        args = _parser().parse_args(argv)
        source = pathlib.Path(args.designs)
        if not source.is_file():
            raise _Usage(f"{source}: no such file")
        try:
            designs = pd.read_parquet(source) if source.suffix == ".parquet" else pd.read_csv(source)
        except Exception as error:  # the reader's own reason, in one line
            raise _Usage(f"{source}: cannot read the designs: {error}") from None
        if args.designs_per_task is not None and args.designs_per_task < 1:
            raise _Usage("--designs-per-task must be at least 1")
        client = None
        if args.scheduler:
            from distributed import Client

            try:
                client = Client(args.scheduler, timeout=30)
            except OSError as error:
                raise _Usage(f"--scheduler {args.scheduler}: cannot connect: {error}") from None
        try:
            summary = campaign(designs, args.road, args.duration, args.out, client=client, model=args.model,
                               step=args.step, designs_per_task=args.designs_per_task)
        finally:
            if client is not None:
                client.close()
    except (_Usage, SuspensionError) as error:
        print(f"suspension-campaign: {error}", file=sys.stderr)
        return 2
    failed = int((summary.status != "ok").sum())
    print(f"{len(summary)} runs ({failed} failed) in {summary.attrs['seconds']:.1f} s, "
          f"{summary.attrs['tasks']} tasks of {summary.attrs['designs_per_task']} designs; written to {args.out}")
    return 0
