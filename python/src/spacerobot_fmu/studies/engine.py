"""The study engine: chunks of samples on dask.distributed (or serially in this process), each
chunk's rows written to Parquet as soon as it completes, resumable, one merged table at the end.

A Study (study.py) is everything that defines its results; its FMU files travel as bytes
(scattered once to every worker), so a worker on another machine needs the package installed
but not the files. The workers run runner.run_chunk.

Output directory:
    study.json                the study (config, chunking, a digest of the samples): --resume
                              continues only the same study
    chunks/chunk-000007.parquet   one file per finished chunk (written atomically)
    results.parquet           every sample, ordered by sample index (the merged table)

Nothing lost: a chunk's file is written on the client only when the chunk completed, so a killed
study leaves only whole chunks and --resume skips exactly those; a worker that dies is replaced by
its nanny and the scheduler reruns its chunk (Dask's retries), and since a chunk has one file
named by its index a rerun cannot duplicate rows. Errors of single samples (an FMU refusing a
parameter set or a target) are rows with the FMU's message, not failures of the study.
"""

from __future__ import annotations

import json
import math
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import pyarrow as pa
import pyarrow.parquet as pq

from . import runner
from .study import Study

SCHEDULER_ENV = "SPACEROBOT_DASK_SCHEDULER"


class StudyError(RuntimeError):
    pass


# ---- output directory ----------------------------------------------------------------------------


def chunk_path(out: Path, index: int) -> Path:
    return out / "chunks" / f"chunk-{index:06d}.parquet"


def _write_atomically(table: pa.Table, path: Path) -> None:
    tmp = path.with_name(path.name + ".tmp")
    pq.write_table(table, tmp)
    os.replace(tmp, path)  # a kill leaves the old file or the new one, never half of one


def _finished_chunk(out: Path, index: int, chunk: list[dict], schema: pa.Schema) -> bool:
    """Whether chunk `index` has a complete file with exactly its samples."""
    path = chunk_path(out, index)
    if not path.is_file():
        return False
    try:
        table = pq.read_table(path)
    except Exception:  # a file that does not read is rerun
        return False
    return table.schema.names == schema.names and table.column("sample").to_pylist() == [s["sample"] for s in chunk]


def prepare_output(study: Study, out: Path, resume: bool, overwrite: bool) -> set[int]:
    """Create or check the output directory; returns the indices of chunks already done."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "chunks").mkdir(exist_ok=True)
    desc_path = out / "study.json"
    description = study.description()
    if desc_path.exists() and not overwrite:
        if not resume:
            raise StudyError(f"{out} already holds a study: pass --resume to continue it or --overwrite to start over")
        old = json.loads(desc_path.read_text())
        if old != json.loads(json.dumps(description)):
            changed = sorted(k for k in set(old) | set(description) if old.get(k) != json.loads(json.dumps(description)).get(k))
            raise StudyError(f"{out} holds a different study (differs in: {', '.join(changed)}): "
                             "resume it with the same options, or --overwrite")
    if overwrite or not desc_path.exists():
        for p in (out / "chunks").glob("chunk-*.parquet*"):
            p.unlink()
        (out / "results.parquet").unlink(missing_ok=True)
        desc_path.write_text(json.dumps(description, indent=1) + "\n")
    return {i for i, chunk in enumerate(study.chunks()) if _finished_chunk(out, i, chunk, study.schema)}


def merge_chunks(study: Study, out: Path) -> pa.Table:
    """Every chunk's rows in sample order, checked complete and unique; writes results.parquet."""
    tables = []
    for i, chunk in enumerate(study.chunks()):
        if not _finished_chunk(out, i, chunk, study.schema):
            raise StudyError(f"chunk {i} of {out} is missing or incomplete")
        tables.append(pq.read_table(chunk_path(out, i)))
    table = pa.concat_tables(tables) if tables else study.schema.empty_table()
    ids = table.column("sample").to_pylist()
    if ids != [s["sample"] for s in study.samples]:
        raise StudyError("merged table does not hold every sample exactly once")
    _write_atomically(table, out / "results.parquet")
    return table


def rows_to_table(rows: list[dict], schema: pa.Schema) -> pa.Table:
    return pa.Table.from_pylist(rows, schema=schema)


# ---- progress --------------------------------------------------------------------------------------


class Progress:
    """A one-line progress bar on stderr (a line per tenth when stderr is not a terminal)."""

    def __init__(self, total_samples: int, done_samples: int, label: str, enabled: bool = True, stream=None):
        self.total, self.done, self.label = total_samples, done_samples, label
        self.stream = stream or sys.stderr
        self.enabled = enabled and total_samples > 0
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.start, self.start_done = time.perf_counter(), done_samples
        self.errors = 0
        self._last_tenth = -1
        self.show()

    def advance(self, samples: int, errors: int = 0) -> None:
        self.done += samples
        self.errors += errors
        self.show()

    def show(self) -> None:
        if not self.enabled:
            return
        frac = self.done / self.total
        elapsed = time.perf_counter() - self.start
        rate = (self.done - self.start_done) / elapsed if elapsed > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 else math.nan
        bar = "#" * int(30 * frac) + "." * (30 - int(30 * frac))
        text = (f"{self.label} [{bar}] {self.done}/{self.total} samples, {rate:.1f}/s"
                + (f", ETA {eta:.0f} s" if math.isfinite(eta) and self.done < self.total else "")
                + (f", {self.errors} with errors" if self.errors else ""))
        if self.tty:
            self.stream.write("\r" + text.ljust(100))
            if self.done >= self.total:
                self.stream.write("\n")
        elif int(10 * frac) != self._last_tenth:
            self._last_tenth = int(10 * frac)
            self.stream.write(text + "\n")
        self.stream.flush()


# ---- running ---------------------------------------------------------------------------------------


@dataclass
class RunInfo:
    table: pa.Table
    chunks_run: int
    chunks_skipped: int
    wall_time: float
    engine: str


def default_workers() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:
        return max(1, os.cpu_count() or 1)


def run_study(
    study: Study,
    out: str | Path,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    resume: bool = False,
    overwrite: bool = False,
    progress: bool = True,
    retries: int = 2,
    on_chunk: Callable[[int], None] | None = None,
) -> RunInfo:
    """Run the study's pending chunks and merge the table.

    scheduler: address of an existing Dask scheduler (None: $SPACEROBOT_DASK_SCHEDULER if set;
    "": none);
    else workers: 0 runs serially in this process, N > 0 a LocalCluster of N worker processes
    (default: one per core). on_chunk(index) is called after each chunk's file is written."""
    out = Path(out)
    done = prepare_output(study, out, resume, overwrite)
    chunks = study.chunks()
    pending = [i for i in range(len(chunks)) if i not in done]
    bar = Progress(len(study.samples), sum(len(chunks[i]) for i in done), study.kind, progress)
    t0 = time.perf_counter()

    def finished(index: int, rows: list[dict]) -> None:
        ids = [r["sample"] for r in rows]
        if ids != [s["sample"] for s in chunks[index]]:
            raise StudyError(f"chunk {index} returned samples {ids[:3]}..., expected {[s['sample'] for s in chunks[index]][:3]}...")
        _write_atomically(rows_to_table(rows, study.schema), chunk_path(out, index))
        bar.advance(len(rows), sum(1 for r in rows if r.get("error")))
        if on_chunk is not None:
            on_chunk(index)

    if scheduler is None:  # "" means: no scheduler, whatever the environment says
        scheduler = os.environ.get(SCHEDULER_ENV)
    scheduler = scheduler or None
    if scheduler is None and workers == 0:
        engine = "serial"
        for i in pending:
            finished(i, runner.run_chunk(study.kind, study.config, study.fmu_bytes, i, chunks[i]))
    elif pending:
        from dask.distributed import Client, LocalCluster, as_completed

        cluster = None
        if scheduler is None:
            n = workers or default_workers()
            # processes, one thread each: FMU instances are per worker process and the GIL
            # would serialize threads' Python parts anyway
            cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                                   silence_logs=40)
            engine = f"LocalCluster({n} workers)"
        else:
            engine = f"scheduler {scheduler}"
        try:
            with Client(cluster if cluster is not None else scheduler) as client:
                # the FMU files once to every worker, not with every task
                blobs = client.scatter(study.fmu_bytes, broadcast=True, hash=False)
                token = study.description()["samples_sha256"][:12]
                futures = {
                    client.submit(runner.run_chunk, study.kind, study.config, blobs, i, chunks[i],
                                  key=f"{study.kind}-{token}-chunk-{i}", retries=retries, pure=False): i
                    for i in pending
                }
                for future in as_completed(futures):
                    finished(futures[future], future.result())
        finally:
            if cluster is not None:
                cluster.close()
    else:
        engine = "nothing to run"
    table = merge_chunks(study, out)
    return RunInfo(table, len(pending), len(done), time.perf_counter() - t0, engine)
