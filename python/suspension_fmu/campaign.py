"""Design campaigns on Dask: many nonlinear time-domain runs, spread over a cluster.

Every design is checked on the client before any task is sent (its names, its
values, the model's own initialization checks), so a bad row stops the campaign
naming the row and the parameter, and nothing runs. The designs are then grouped
into tasks, each a few hundred native runs (about a second of work), that any Dask
worker runs with this package installed. A design that fails at run time is
recorded with its reason; the others complete.

Results: one row per (design, road) with the design's id, its parameters, the
figures of :func:`suspension_fmu._native.design_metrics` and a ``status``, written as
a Parquet dataset partitioned by road (``<out>/road=<k>/task-<n>.parquet``), and
returned as one DataFrame sorted by design and road. A task's file is named by the
task, so a task that Dask reruns after losing a worker rewrites its own file and no
design is counted twice."""

from __future__ import annotations

import math
import os
import pathlib
import shutil
import sys
import tempfile
import time
from typing import Mapping, Sequence

import numpy as np
import pandas as pd

from . import _native
from ._core import _finite, _pairs, iso_road
from ._errors import SuspensionError

#: Seconds of work a task aims at: far above Dask's overhead per task (about 1 ms
#: on the scheduler), short enough that a lost worker costs little.
TASK_SECONDS = 1.0
#: Tasks per worker thread at least, so that the last tasks balance.
TASKS_PER_THREAD = 4
#: Tasks per campaign at most: Dask's scheduler spends about 1 ms on each, and its
#: documentation warns against graphs of millions of tasks.
MOST_TASKS = 50_000
STATUS_OK = "ok"


def _road(road, times: list[float]) -> tuple:
    """One road as (the road model's parameters, sampled road inputs): ``"iso:C"`` or
    ``"iso:C:7"`` (seed 7, at 20 m/s), a dict of the road model's parameters, or a
    measured profile, a dict of road inputs to their values at the campaign's times
    (``{"zr": heights}``, one per step and one for the start)."""
    if isinstance(road, str):
        parts = road.split(":")
        if parts[0] != "iso" or len(parts) not in (2, 3):
            raise SuspensionError(f"road {road!r}: expected \"iso:CLASS\" or \"iso:CLASS:SEED\" or a dict", "roads")
        seed = 1
        if len(parts) == 3:
            try:
                seed = int(parts[2])
            except ValueError:
                raise SuspensionError(f"road {road!r}: the seed {parts[2]!r} is not an integer", "roads") from None
        return list(iso_road(parts[1], seed=seed, speed=20.0).items()), []
    if isinstance(road, Mapping):
        sampled = {name: values for name, values in road.items() if np.ndim(values) > 0}
        if not sampled:
            return _pairs(road, "roads"), []
        if len(sampled) != len(road):
            raise SuspensionError("a road is either the road model's parameters or sampled inputs, not both", "roads")
        profile = []
        for name, values in sampled.items():
            values = np.asarray(values, dtype=np.float64).ravel()
            if len(values) != len(times):
                raise SuspensionError(f"the profile of {name} has {len(values)} values; the campaign's times are "
                                      f"{len(times)} (duration / step + 1)", "roads")
            profile.append((str(name), values.tolist()))
        return None, profile
    raise SuspensionError(f"road {road!r}: expected \"iso:CLASS[:SEED]\", a dict of road parameters or a profile",
                          "roads")


def _design_rows(designs: pd.DataFrame) -> tuple[list[int], list[str], np.ndarray]:
    if not isinstance(designs, pd.DataFrame):
        raise SuspensionError("designs must be a pandas DataFrame, one row per design", "designs")
    if len(designs) == 0:
        raise SuspensionError("designs has no rows", "designs")
    frame = designs
    if "design_id" in frame.columns:
        ids = frame["design_id"]
        frame = frame.drop(columns=["design_id"])
    else:
        ids = pd.Series(frame.index)
    try:
        ids = [int(i) for i in ids]
    except (TypeError, ValueError):
        raise SuspensionError("the design ids (column design_id, or the index) must be integers", "design_id") from None
    if len(set(ids)) != len(ids):
        raise SuspensionError("the design ids (column design_id, or the index) repeat", "design_id")
    names = [str(c) for c in frame.columns]
    try:
        values = frame.to_numpy(dtype=np.float64)
    except (TypeError, ValueError):
        raise SuspensionError("every design column must be numeric", "designs") from None
    return ids, names, values


def _times(duration: float, step: float) -> list[float]:
    duration = _finite(duration, "duration")
    step = _finite(step, "step")
    if duration <= 0 or step <= 0:
        raise SuspensionError("duration and step must be positive", "duration" if duration <= 0 else "step")
    count = int(round(duration / step))
    if count < 1 or count > 10_000_000:
        raise SuspensionError(f"duration / step = {duration / step:g} steps; give 1 to 10^7", "step")
    return [k * step for k in range(count + 1)]


def validate(model: str, designs: pd.DataFrame, roads: Sequence, duration: float, step: float = 1e-3):
    """Check every design and road as the campaign would, raising
    :class:`SuspensionError` for the first bad row (naming the row and the parameter);
    returns what the campaign runs: (ids, names, values, road parameters, times)."""
    ids, names, values = _design_rows(designs)
    if isinstance(roads, (str, Mapping)):
        roads = [roads]
    times = _times(duration, step)
    road_list = [_road(road, times) for road in roads]
    if not road_list:
        raise SuspensionError("roads is empty", "roads")
    for k, (parameters, profile) in enumerate(road_list):
        try:
            _native.check_run(model, [], parameters, profile, times)
        except SuspensionError as error:
            raise SuspensionError(f"road {k}: {error.reason}", f"road.{error.parameter}") from None
    # A design is checked on the first road, over the first step's times only.
    parameters, profile = road_list[0]
    first = [(name, samples[:2]) for name, samples in profile]
    for row, design_id in enumerate(ids):
        pairs = list(zip(names, values[row].tolist()))
        try:
            _native.check_run(model, pairs, parameters, first, times[:2])
        except SuspensionError as error:
            raise SuspensionError(f"design {design_id} (row {row}): {error.reason}", error.parameter) from None
    return ids, names, values, road_list, times


def run_task(model, ids, names, values, roads, times) -> pd.DataFrame:
    """One task on a worker: each design on each road, natively. A design that the
    model refuses at run time gets status ``failed: <reason>`` and NaN figures."""
    records = []
    for design_id, row in zip(ids, values):
        pairs = list(zip(names, row))
        for road_index, (parameters, profile) in enumerate(roads):
            record = {"design_id": design_id, "road": road_index}
            record.update(zip(names, row))
            try:
                figures = _native.design_metrics(model, pairs, parameters, profile, times)
                record.update(figures)
                record["status"] = STATUS_OK
            except SuspensionError as error:
                record["status"] = f"failed: {error}"
            records.append(record)
    return pd.DataFrame.from_records(records)


def build_fingerprint() -> str:
    """The SHA-256 of this process's native library: the same on every worker, or a
    campaign's results would depend on where each task ran."""
    import hashlib

    return hashlib.sha256(pathlib.Path(_native.__file__).read_bytes()).hexdigest()


def _check_workers(client):
    """Every worker must run this very build of the package."""
    try:
        found = client.run(build_fingerprint)
    except Exception as error:  # a worker without the package cannot unpickle the call
        raise RuntimeError(f"the Dask workers cannot run suspension_fmu ({error}); install this package on them") \
            from None
    mine = build_fingerprint()
    others = sorted(worker for worker, fingerprint in found.items() if fingerprint != mine)
    if others:
        raise RuntimeError(f"the workers {', '.join(others)} run another build of suspension_fmu than this client; "
                           "install the same one everywhere (the results must not depend on where a task ran)")


def task_size(designs: int, threads: int, seconds_per_design: float) -> int:
    """Designs per task: about :data:`TASK_SECONDS` of work, and at least
    :data:`TASKS_PER_THREAD` tasks per worker thread, but no more than
    :data:`MOST_TASKS` tasks in all."""
    by_time = max(1, int(TASK_SECONDS / max(seconds_per_design, 1e-9)))
    by_balance = max(1, math.ceil(designs / (threads * TASKS_PER_THREAD)))
    return max(min(by_time, by_balance), math.ceil(designs / MOST_TASKS))


def _write(out: pathlib.Path, task: int, frame: pd.DataFrame):
    for road, part in frame.groupby("road"):
        folder = out / f"road={road}"
        folder.mkdir(parents=True, exist_ok=True)
        scratch = folder / f".task-{task:06d}.parquet.partial"
        part.drop(columns=["road"]).to_parquet(scratch, index=False)
        os.replace(scratch, folder / f"task-{task:06d}.parquet")


def campaign(
    designs: pd.DataFrame,
    roads,
    duration: float,
    out: str | os.PathLike,
    client=None,
    *,
    model: str = "QuarterCar",
    step: float = 1e-3,
    designs_per_task: int | None = None,
    progress: bool | None = None,
    dashboard: bool = False,
) -> pd.DataFrame:
    """Run every design of ``designs`` (one row per design, columns named as the
    model's parameters; the ``design_id`` column or else the index is the id) on every
    road of ``roads`` (``"iso:C"``, ``"iso:C:SEED"``, dicts of road parameters, or
    measured profiles: dicts of road inputs to their heights at every time) for
    ``duration`` [s] in steps of ``step`` [s], on the Dask ``client`` (without one,
    a LocalCluster of processes on this machine). Writes the Parquet dataset ``out``
    and returns the summary DataFrame.

    ``progress`` shows Dask's progress bar (default: when stderr is a terminal);
    ``dashboard`` gives the embedded cluster Dask's dashboard on 127.0.0.1 (it needs
    bokeh) and prints its address. A cluster of your own shows its dashboard as usual."""
    started = time.perf_counter()
    ids, names, values, road_list, times = validate(model, designs, roads, duration, step)
    if designs_per_task is not None and (not isinstance(designs_per_task, int) or designs_per_task < 1):
        raise SuspensionError(f"designs_per_task = {designs_per_task!r} must be a whole number >= 1", "designs_per_task")
    out = pathlib.Path(out)
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise SuspensionError(f"{out} exists and is not empty; give a new folder", "out")
    # One design run here times the work per design (and proves the pipeline).
    probe = time.perf_counter()
    run_task(model, ids[:1], names, values[:1].tolist(), road_list, times)
    seconds_per_design = time.perf_counter() - probe
    own_cluster = None
    if client is None:
        from distributed import Client, LocalCluster

        # The workers' scratch space is the campaign's own, removed when it ends.
        scratch = tempfile.mkdtemp(prefix="suspension-campaign-")
        import dask

        scratch_config = dask.config.set({"temporary-directory": scratch})
        own_cluster = LocalCluster(n_workers=os.cpu_count() or 2, threads_per_worker=1, processes=True,
                                   host="127.0.0.1", dashboard_address="127.0.0.1:0" if dashboard else None,
                                   local_directory=scratch)
        client = Client(own_cluster)
        if dashboard:
            print(f"campaign: Dask's dashboard at {client.dashboard_link}", file=sys.stderr)
    try:
        _check_workers(client)
        threads = sum(client.nthreads().values()) or 1
        size = designs_per_task or task_size(len(ids), threads, seconds_per_design)
        chunks = [(start, min(start + size, len(ids))) for start in range(0, len(ids), size)]
        # A key of its own (not the data's hash): another campaign on this client that
        # scatters the same roads must not release this one's.
        roads_future = client.scatter(road_list, broadcast=True, hash=False)
        futures = [
            client.submit(run_task, model, ids[a:b], names, values[a:b].tolist(), roads_future, times,
                          key=f"suspension-campaign-{os.getpid()}-{started}-{task}", pure=False)
            for task, (a, b) in enumerate(chunks)
        ]
        task_of = {future.key: task for task, future in enumerate(futures)}
        if progress if progress is not None else sys.stderr.isatty():
            from distributed import progress as show_progress

            show_progress(futures, notebook=False)
        from distributed import as_completed

        frames = []
        for future in as_completed(futures):
            frame = future.result()
            _write(out, task_of[future.key], frame)
            frames.append(frame)
    finally:
        if own_cluster is not None:
            client.close()
            own_cluster.close()
            scratch_config.__exit__(None, None, None)  # the caller's setting back
            shutil.rmtree(scratch, ignore_errors=True)
    summary = pd.concat(frames, ignore_index=True).sort_values(["design_id", "road"], ignore_index=True)
    summary.attrs["designs_per_task"] = size
    summary.attrs["tasks"] = len(chunks)
    summary.attrs["seconds"] = time.perf_counter() - started
    return summary


def serial(designs: pd.DataFrame, roads, duration: float, *, model: str = "QuarterCar", step: float = 1e-3) -> pd.DataFrame:
    """The campaign's summary computed in this process, one design after another:
    what :func:`campaign` returns, without Dask (for small studies and for checks)."""
    ids, names, values, road_list, times = validate(model, designs, roads, duration, step)
    frame = run_task(model, ids, names, values.tolist(), road_list, times)
    return frame.sort_values(["design_id", "road"], ignore_index=True)
