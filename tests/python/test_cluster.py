"""The studies on a real multi-process Dask cluster on the loopback: a `dask scheduler` and
`dask worker` processes started here (127.0.0.1, ports the system picks), the study sent by its
command line (`python -m spacerobot_fmu.studies uncertainty --scheduler ADDRESS`). A worker
killed with SIGKILL while chunks run, a replacement joining: the table equals the serial run's
bit for bit (the other worker is paused meanwhile, so that chunks are left for the replacement
however fast this machine is). A client killed with SIGKILL mid-study: the same command with
`--resume` (here in this process) finishes the same table.

Bounded in time: every wait has a deadline, and every process started here is killed in a
finally (the module's cluster fixture, and each test's client); should this process die first,
the scheduler stops after 5 idle minutes and its workers a minute later."""

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from dask.distributed import Client

from conftest import DIST, assert_bit_identical
from spacerobot_fmu.studies import engine
from spacerobot_fmu.studies.__main__ import main as studies_main

DASK = Path(sys.executable).with_name("dask")
#: A seeded study of the paper's robot: 12 chunks of one sample (0.2 to 0.6 s each).
STUDY = ["uncertainty", "--samples", "12", "--spread", "0.05", "--seed", "7", "--step", "0.01",
         "--chunk-size", "1", "--fmus", str(DIST), "--no-plots", "--no-progress"]
CHUNKS = 12
TIMEOUT = 120.0  # seconds for any one wait


def environment() -> dict:
    return {k: v for k, v in os.environ.items() if k != engine.SCHEDULER_ENV}


def wait_until(condition, what: str, timeout: float = TIMEOUT, processes=()):
    deadline = time.monotonic() + timeout
    while not condition():
        for p in processes:
            assert p.poll() is None, f"{p.args[:3]} exited with {p.returncode} while waiting for {what}"
        assert time.monotonic() < deadline, f"timed out after {timeout:.0f} s waiting for {what}"
        time.sleep(0.05)


def scheduler_address(scheduler_file: Path) -> str | None:
    """The address in the scheduler's file, None while it is not (completely) written."""
    try:
        return json.loads(scheduler_file.read_text())["address"]
    except (OSError, ValueError, KeyError):
        return None


def finished_chunks(out: Path) -> int:
    return len(list(out.glob("chunks/chunk-*.parquet")))


class LoopbackCluster:
    """A scheduler and named single-threaded worker processes without nannies (so that a
    killed worker stays dead until a replacement is started)."""

    def __init__(self, directory: Path):
        self.directory = directory
        self.processes: dict[str, subprocess.Popen] = {}
        scheduler_file = directory / "scheduler.json"
        self._start("scheduler", [DASK, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                  "--idle-timeout", "300", "--scheduler-file", scheduler_file])
        wait_until(lambda: scheduler_address(scheduler_file), "the scheduler's address",
                   processes=self.processes.values())
        self.address = scheduler_address(scheduler_file)
        assert self.address.startswith("tcp://127.0.0.1:"), self.address
        self.client = Client(self.address, timeout=TIMEOUT)

    def _start(self, name: str, args: list) -> None:
        log = open(self.directory / f"{name}.log", "w")
        self.processes[name] = subprocess.Popen([str(a) for a in args], cwd=self.directory, env=environment(),
                                                stdout=log, stderr=subprocess.STDOUT)
        log.close()

    def start_worker(self, name: str) -> None:
        self._start(name, [DASK, "worker", self.address, "--name", name, "--host", "127.0.0.1", "--nthreads", "1",
                           "--no-nanny", "--no-dashboard", "--death-timeout", "60"])

    def workers(self) -> dict[str, str]:
        """Name -> address of the workers the scheduler knows."""
        return {w["name"]: a for a, w in self.client.scheduler_info()["workers"].items()}

    def wait_for_workers(self, *names: str) -> None:
        wait_until(lambda: set(names) <= set(self.workers()), f"workers {names}",
                   processes=[self.processes[n] for n in names])

    def signal(self, name: str, signum: signal.Signals) -> None:
        self.processes[name].send_signal(signum)

    def kill(self, name: str) -> None:
        self.signal(name, signal.SIGKILL)
        self.processes[name].wait(timeout=TIMEOUT)
        wait_until(lambda: name not in self.workers(), f"the scheduler to drop {name}")

    def executed(self, name: str) -> int:
        """How many tasks worker `name` has run."""
        address = self.workers()[name]
        return self.client.run(lambda dask_worker: dask_worker.state.executed_count, workers=[address])[address]

    def close(self) -> None:
        self.client.close()
        for process in self.processes.values():
            if process.poll() is None:
                process.send_signal(signal.SIGKILL)  # a stopped process too
        for process in self.processes.values():
            process.wait(timeout=TIMEOUT)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    cluster = LoopbackCluster(tmp_path_factory.mktemp("cluster"))
    try:
        cluster.start_worker("worker-1")
        cluster.start_worker("worker-2")
        cluster.wait_for_workers("worker-1", "worker-2")
        yield cluster
    finally:
        cluster.close()


@pytest.fixture(scope="module")
def serial(tmp_path_factory) -> pa.Table:
    out = tmp_path_factory.mktemp("serial")
    assert studies_main(STUDY + ["--workers", "0", "--scheduler", "", "--out", str(out)]) == 0
    return pq.read_table(out / "results.parquet")


def start_client(cluster: LoopbackCluster, out: Path) -> subprocess.Popen:
    """The study's command line as a client of the cluster, its output in files beside `out` (a
    pipe nobody reads while it runs could fill and stall it)."""
    with open(out.parent / "client.out", "w") as stdout, open(out.parent / "client.err", "w") as stderr:
        return subprocess.Popen([sys.executable, "-m", "spacerobot_fmu.studies", *STUDY, "--out", str(out),
                                 "--scheduler", cluster.address], env=environment(), stdout=stdout, stderr=stderr)


def finish(client: subprocess.Popen, out: Path) -> str:
    """The client's stdout once it exited successfully."""
    client.wait(timeout=TIMEOUT)
    assert client.returncode == 0, (out.parent / "client.err").read_text()
    return (out.parent / "client.out").read_text()


def test_a_worker_killed_mid_study_is_replaced_and_the_table_is_the_serial_one(cluster, serial, tmp_path):
    out = tmp_path / "study"
    client = start_client(cluster, out)
    try:
        wait_until(lambda: finished_chunks(out) >= 1, "the first chunk", processes=[client])
        cluster.signal("worker-2", signal.SIGSTOP)
        victim = cluster.workers()["worker-1"]
        assert cluster.client.processing(workers=[victim])[victim], "worker-1 runs no chunk"
        cluster.kill("worker-1")
        assert finished_chunks(out) < CHUNKS
        cluster.start_worker("worker-3")
        cluster.wait_for_workers("worker-3")
        cluster.signal("worker-2", signal.SIGCONT)
        stdout = finish(client, out)
    finally:
        cluster.signal("worker-2", signal.SIGCONT)
        client.kill()
        client.wait()
    assert f"on scheduler {cluster.address}: {CHUNKS} chunks run" in stdout, stdout
    assert cluster.executed("worker-3") >= 1, "the replacement ran no chunk"
    assert_bit_identical(pq.read_table(out / "results.parquet"), serial)


def test_a_client_killed_mid_study_resumes_to_the_serial_table(cluster, serial, tmp_path, capsys):
    out = tmp_path / "study"
    client = start_client(cluster, out)
    try:
        wait_until(lambda: finished_chunks(out) >= 2, "two chunks", processes=[client])
        client.send_signal(signal.SIGKILL)
        client.wait(timeout=TIMEOUT)
    finally:
        client.kill()
        client.wait()
    done = finished_chunks(out)
    assert 2 <= done < CHUNKS and not (out / "results.parquet").exists()
    capsys.readouterr()
    assert studies_main(STUDY + ["--out", str(out), "--scheduler", cluster.address, "--resume"]) == 0
    stdout = capsys.readouterr().out
    run, skipped = map(int, re.search(r"(\d+) chunks run, (\d+) already done", stdout).groups())
    assert skipped >= done and run + skipped == CHUNKS, stdout
    assert_bit_identical(pq.read_table(out / "results.parquet"), serial)
