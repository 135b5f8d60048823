"""Campaigns on Dask with real parts: a `dask scheduler` and two `dask worker`
processes on 127.0.0.1, a worker killed by its pid in the middle, and the results
against the serial run, bit for bit and by id."""

import os
import signal
import socket
import subprocess
import threading
import time

import numpy as np
import pandas as pd
import pytest

from conftest import ROOT

import suspension_fmu as sf  # scripts/test builds it into target/<build>/python
from suspension_fmu.campaign import serial

DASK = ROOT / ".venv" / "bin" / "dask"
ROADS = ["iso:D:1", {"profile": 2, "bump_height": 0.08, "bump_start": 0.05, "speed": 12.0}]
NONLINEAR = {"tire_lift_off": 1.0, "end_stops": 1.0, "bump_clearance": 0.03, "rebound_clearance": 0.03}


def designs(count, seed=11):
    rng = np.random.default_rng(seed)
    frame = pd.DataFrame({
        "Ms": rng.uniform(200.0, 400.0, count),
        "Ks": rng.uniform(12e3, 30e3, count),
        "Bs": rng.uniform(500.0, 4000.0, count),
    })
    for name, value in NONLINEAR.items():
        frame[name] = value
    return frame


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Cluster:
    """A scheduler and two single-thread workers, each its own process on 127.0.0.1
    (without a nanny: a killed worker stays dead, and the other must finish)."""

    def __init__(self, tmp_path):
        self.port = free_port()
        self.address = f"tcp://127.0.0.1:{self.port}"
        self.logs = tmp_path
        self.scheduler = self._start("scheduler", [str(DASK), "scheduler", "--host", "127.0.0.1", "--port",
                                                   str(self.port), "--no-dashboard"])
        self.workers = [
            self._start(f"worker{k}", [str(DASK), "worker", self.address, "--host", "127.0.0.1", "--nworkers", "1",
                                       "--nthreads", "1", "--no-nanny", "--no-dashboard", "--name", f"w{k}"])
            for k in range(2)
        ]

    def _start(self, name, command):
        log = open(self.logs / f"{name}.log", "w")
        return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)

    def client(self):
        from distributed import Client

        client = Client(self.address, timeout=60)
        client.wait_for_workers(2, timeout=60)
        return client

    def worker_pids(self, client):
        """The pid of each worker process the scheduler knows."""
        return client.run(os.getpid)

    def close(self):
        for process in [*self.workers, self.scheduler]:
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGTERM)
        for process in [*self.workers, self.scheduler]:
            try:
                process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)


@pytest.fixture
def cluster(tmp_path):
    cluster = Cluster(tmp_path)
    try:
        yield cluster
    finally:
        cluster.close()


def read_dataset(folder):
    frame = pd.read_parquet(folder)
    frame["road"] = frame["road"].astype(int)
    return frame


def assert_same_rows(left, right):
    left = left.sort_values(["design_id", "road"], ignore_index=True)
    right = right.sort_values(["design_id", "road"], ignore_index=True)[list(left.columns)]
    assert list(left["design_id"]) == list(right["design_id"])
    for column in left.columns:
        if left[column].dtype.kind == "f":
            assert np.array_equal(left[column].to_numpy().view(np.uint64), right[column].to_numpy().view(np.uint64)), column
        else:
            assert list(left[column]) == list(right[column]), column


@pytest.mark.slow
def test_a_campaign_on_a_scheduler_and_two_workers_equals_the_serial_run_and_survives_a_killed_worker(cluster, tmp_path):
    frame = designs(300)
    expected = serial(frame, ROADS, duration=0.6)
    assert set(expected.status) == {"ok"}
    assert (expected.stop_hits > 0).any() and (expected.time_in_air > 0).any()
    client = cluster.client()
    try:
        # The first campaign, untouched.
        first = sf.campaign(frame, ROADS, 0.6, tmp_path / "first", client=client, designs_per_task=10)
        assert_same_rows(first, expected)
        assert_same_rows(read_dataset(tmp_path / "first"), expected)

        # The second: a worker is killed by its pid once some tasks are written.
        pids = cluster.worker_pids(client)
        victim = sorted(pids.values())[0]
        out = tmp_path / "second"
        done = {}
        runner = threading.Thread(target=lambda: done.update(
            frame=sf.campaign(frame, ROADS, 0.6, out, client=client, designs_per_task=5)))
        runner.start()
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and len(list(out.glob("road=0/task-*.parquet"))) < 3:
            time.sleep(0.01)
        os.kill(victim, signal.SIGKILL)
        killed_at = len(list(out.glob("road=0/task-*.parquet")))
        runner.join(timeout=600)
        assert not runner.is_alive()
        tasks = -(-len(frame) // 5)
        assert killed_at < tasks, "the campaign ended before the worker was killed"
        assert victim not in cluster.worker_pids(client).values()
        second = done["frame"]
        assert len(second) == len(frame) * len(ROADS)
        assert not second.duplicated(["design_id", "road"]).any()
        assert_same_rows(second, expected)
        assert_same_rows(read_dataset(out), expected)
    finally:
        client.close()


def with_a_design_that_fails_while_it_runs(frame):
    """A linear design with Kt = 1e11 passes initialization, but a 0.5 s step spans
    more of its time scales than the running maxima locate: the first step is refused."""
    frame = frame.copy()
    frame["Kt"] = 160000.0
    frame.loc[4, ["Kt", "tire_lift_off", "end_stops"]] = [1e11, 0.0, 0.0]
    return frame


def assert_only_the_stiff_design_failed(summary):
    failed = summary[summary.status != "ok"]
    assert list(failed.design_id) == [4]
    assert failed.status.iloc[0].startswith("failed: ") and "take shorter steps" in failed.status.iloc[0]
    assert failed.rms_tire_force.isna().all()
    assert summary[summary.status == "ok"].rms_tire_force.notna().all()


def test_a_design_that_fails_while_it_runs_is_recorded_and_the_others_complete():
    summary = serial(with_a_design_that_fails_while_it_runs(designs(8)), "iso:C:2", duration=2.0, step=0.5)
    assert_only_the_stiff_design_failed(summary)


@pytest.mark.slow
def test_a_campaign_without_a_client_runs_on_an_embedded_local_cluster(tmp_path):
    frame = with_a_design_that_fails_while_it_runs(designs(12, seed=3))
    summary = sf.campaign(frame, "iso:C:2", 2.0, tmp_path / "out", step=0.5)
    assert_same_rows(summary, serial(frame, "iso:C:2", duration=2.0, step=0.5))
    assert_only_the_stiff_design_failed(summary)


def test_the_figures_are_the_fmus_own_statistics_and_count_what_they_say():
    """A design's figures against a native run of the same design read every step."""
    frame = designs(1, seed=5)
    row = serial(frame, ROADS[1], duration=0.6).iloc[0]
    params = frame.iloc[0].to_dict()
    run = sf.simulate("QuarterCar", params, t=np.arange(601) * 1e-3, road=ROADS[1])
    for name in ("rms_acc_s_wk", "rms_tire_force", "rms_susp_defl", "max_susp_defl"):
        assert row[name] == run[name].iloc[-1], name
    air = np.sum((2.0 - run.contact.to_numpy()[1:] - run.contact.to_numpy()[:-1]) / 2.0 * np.diff(run.time))
    assert row.time_in_air == pytest.approx(air, rel=1e-12)
    assert row.time_in_air > 0
    defl = run.susp_defl.to_numpy()
    side = np.where(-defl > 0.03, -1, np.where(defl > 0.03, 1, 0))
    hits = np.sum((side[1:] != 0) & (side[1:] != side[:-1]))
    assert row.stop_hits == hits and hits > 0


@pytest.mark.parametrize("change, parameter, words", [
    (lambda f: f.assign(Ms=f.Ms.where(f.index != 7, -5.0)), "Ms", "design 7 (row 7)"),
    (lambda f: f.assign(Mass=1.0), "Mass", "no parameter"),
    (lambda f: f.assign(Bs=f.Bs.where(f.index != 3, np.nan)), "Bs", "design 3"),
    (lambda f: f.assign(tire_lift_off=0.5), "tire_lift_off", "Boolean"),
])
def test_a_bad_row_is_refused_by_row_and_parameter_before_anything_runs(tmp_path, change, parameter, words):
    out = tmp_path / "out"
    with pytest.raises(sf.SuspensionError) as caught:
        sf.campaign(change(designs(10)), ROADS, 0.2, out, client="never used: validation comes first")
    assert caught.value.parameter == parameter
    assert words in str(caught.value)
    assert not out.exists()


def test_bad_campaign_arguments_are_refused(tmp_path):
    for call, parameter in [
        (lambda: sf.campaign(designs(2), "iso:Q", 0.2, tmp_path / "a"), "road_class"),
        (lambda: sf.campaign(designs(2), ROADS, -1.0, tmp_path / "b"), "duration"),
        (lambda: sf.campaign(designs(2), [], 0.2, tmp_path / "c"), "roads"),
        (lambda: sf.campaign([1, 2], ROADS, 0.2, tmp_path / "d"), "designs"),
        (lambda: sf.campaign(designs(2), [{"iso_class": 11, "profile": 5}], 0.2, tmp_path / "e"), "road.iso_class"),
        (lambda: sf.campaign(designs(2), ROADS, 0.2, tmp_path / "f", designs_per_task=0), "designs_per_task"),
        (lambda: sf.campaign(designs(2), ROADS, 0.2, ROOT / "README.md"), "out"),
    ]:
        with pytest.raises(sf.SuspensionError) as caught:
            call()
        assert caught.value.parameter == parameter


def test_the_task_size_is_a_second_of_work_four_tasks_per_thread_and_never_too_many_tasks():
    from suspension_fmu.campaign import task_size

    assert task_size(designs=10_000, threads=2, seconds_per_design=0.01) == 100  # one second of work
    assert task_size(designs=100, threads=2, seconds_per_design=0.01) == 13  # four tasks per thread
    assert task_size(designs=10, threads=8, seconds_per_design=5.0) == 1
    # 10^6 designs of 0.33 s on 100 workers: 3 by time, but at most 50,000 tasks.
    assert task_size(designs=1_000_000, threads=100, seconds_per_design=0.33) == 20


def test_a_measured_profile_is_a_road_too():
    times = np.arange(501) * 1e-3
    heights = 0.02 * np.sin(2 * np.pi * 3.0 * times) * (times > 0.1)
    frame = designs(3, seed=8)
    summary = serial(frame, [{"zr": heights}], duration=0.5)
    for k in range(3):
        run = sf.simulate("QuarterCar", frame.iloc[k].to_dict(), t=times, inputs={"zr": heights},
                          outputs=["rms_tire_force", "max_susp_defl"])
        assert summary.rms_tire_force[k] == run.rms_tire_force.iloc[-1]
        assert summary.max_susp_defl[k] == run.max_susp_defl.iloc[-1]
    with pytest.raises(sf.SuspensionError, match="501") as caught:
        serial(frame, [{"zr": heights[:-1]}], duration=0.5)
    assert caught.value.parameter == "roads"


def test_a_full_car_campaign_reports_every_corner_with_its_axle_clearances():
    frame = pd.DataFrame({"Ms": [1200.0, 1500.0], "end_stops": 1.0, "tire_lift_off": 1.0,
                          "bump_clearance_f": 0.01, "rebound_clearance_f": 0.01,
                          "bump_clearance_r": 0.2, "rebound_clearance_r": 0.2})
    road = {"profile": 2, "bump_height": 0.1, "bump_start": 0.05, "speed": 15.0}
    summary = serial(frame, [road], duration=0.8, model="FullCar")
    for corner in ("fl", "fr", "rl", "rr"):
        assert f"time_in_air_{corner}" in summary and f"stop_hits_{corner}" in summary
    run = sf.simulate("FullCar", frame.iloc[0].to_dict(), t=np.arange(801) * 1e-3, road=road)
    for corner, clearance in (("fl", 0.01), ("rr", 0.2)):
        defl = run[f"susp_defl_{corner}"].to_numpy()
        side = np.where(-defl > clearance, -1, np.where(defl > clearance, 1, 0))
        hits = np.sum((side[1:] != 0) & (side[1:] != side[:-1]))
        assert summary[f"stop_hits_{corner}"].iloc[0] == hits
    assert summary.stop_hits_fl.iloc[0] > 0 and summary.stop_hits_rr.iloc[0] == 0


@pytest.mark.slow
def test_a_worker_with_another_build_is_refused_before_any_task(tmp_path, monkeypatch):
    from distributed import Client, LocalCluster

    from suspension_fmu import _native

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None, local_directory=str(tmp_path / "scratch")) as cluster, \
            Client(cluster) as client:
        # This process now sees another file as its native library; the worker does not.
        monkeypatch.setattr(_native, "__file__", str(ROOT / "README.md"))
        with pytest.raises(RuntimeError, match="another build of suspension_fmu"):
            sf.campaign(designs(4), ROADS, 0.1, tmp_path / "out", client=client)
    assert not list((tmp_path / "out").glob("road=*"))
