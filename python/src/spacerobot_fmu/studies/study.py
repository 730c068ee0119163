"""What a study is, apart from how it runs: the Study (kind, config, samples, schema, chunking, the
FMU files as bytes) and the helpers the kinds build one with. Imports pyarrow only.

A Study is everything that defines its results: its kind (a key of kinds.KINDS: the worker
function that runs a chunk), a JSON-able config (seed, spreads, FMU digests, parameters,
step...), the samples (one dict per sample, drawn on the client so that neither chunking nor
scheduling can change them) and the chunk size.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import pyarrow as pa

FORMAT_VERSION = 1


@dataclass
class Study:
    kind: str  # key of kinds.KINDS
    config: dict  # JSON-able; includes "fmus": instance -> {"name", "sha256"}
    samples: list[dict]  # one dict per sample, "sample" (its index) first
    schema: pa.Schema  # the rows' columns, in order
    chunk_size: int = 16
    fmu_bytes: dict = field(default_factory=dict, repr=False)  # sha256 -> bytes of the FMU file

    def chunks(self) -> list[list[dict]]:
        n = self.chunk_size
        return [self.samples[i:i + n] for i in range(0, len(self.samples), n)]

    def description(self) -> dict:
        samples = json.dumps(self.samples, sort_keys=True, allow_nan=True).encode()
        return {
            "format": FORMAT_VERSION,
            "kind": self.kind,
            "config": self.config,
            "samples": len(self.samples),
            "samples_sha256": hashlib.sha256(samples).hexdigest(),
            "chunk_size": self.chunk_size,
            "columns": self.schema.names,
        }


def fmu_entries(paths: dict[str, Path]) -> tuple[dict, dict]:
    """config["fmus"] (instance -> name and digest) and the bytes by digest."""
    entries, blobs = {}, {}
    for inst, p in paths.items():
        data = Path(p).read_bytes()
        digest = hashlib.sha256(data).hexdigest()
        entries[inst] = {"name": Path(p).name, "sha256": digest}
        blobs[digest] = data
    return entries, blobs


def float_columns(names: Sequence[str]) -> list[pa.Field]:
    return [pa.field(n, pa.float64()) for n in names]
