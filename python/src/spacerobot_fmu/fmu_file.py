"""An FMU file: unpacked once per process, its model description read once per file version, its
variables by name and their values in Python types. Imports FMPy only.
"""

from __future__ import annotations

import atexit
import shutil
import tempfile
import threading
from pathlib import Path

from fmpy import extract, read_model_description

_EXTRACT_ROOT: Path | None = None
_EXTRACTED: dict[tuple, Path] = {}
_EXTRACT_LOCK = threading.Lock()


def _cleanup() -> None:
    if _EXTRACT_ROOT is not None:
        shutil.rmtree(_EXTRACT_ROOT, ignore_errors=True)


atexit.register(_cleanup)


def extracted(fmu: str | Path) -> Path:
    """The FMU unpacked once per process (keyed by path, size and mtime: a rebuilt FMU is
    unpacked anew); removed when the process exits. A directory is taken as extracted."""
    global _EXTRACT_ROOT
    p = Path(fmu).resolve()
    if p.is_dir():
        return p
    st = p.stat()
    key = (str(p), st.st_size, st.st_mtime_ns)
    with _EXTRACT_LOCK:
        if key not in _EXTRACTED:
            if _EXTRACT_ROOT is None:
                _EXTRACT_ROOT = Path(tempfile.mkdtemp(prefix="spacerobot-fmu-"))
            target = _EXTRACT_ROOT / f"{p.stem}-{len(_EXTRACTED)}"
            _EXTRACTED[key] = Path(extract(str(p), unzipdir=str(target)))
        return _EXTRACTED[key]


_DESCRIPTIONS: dict[tuple, object] = {}


def model_description(fmu: str | Path):
    """fmpy's ModelDescription, read once per process and file version."""
    p = Path(fmu).resolve()
    st = p.stat()
    key = (str(p), st.st_size, st.st_mtime_ns)
    if key not in _DESCRIPTIONS:
        _DESCRIPTIONS[key] = read_model_description(str(p))
    return _DESCRIPTIONS[key]


def variables(fmu: str | Path) -> dict:
    """Variable name -> fmpy ScalarVariable."""
    return {v.name: v for v in model_description(fmu).modelVariables}


#: The FMI type of a variable (FMI 2.0 and 3.0 names) -> the Python type of its values.
PYTHON_TYPE = {
    "Real": float, "Float64": float, "Float32": float,
    "Integer": int, "Enumeration": int, "Int8": int, "UInt8": int, "Int16": int, "UInt16": int, "Int32": int,
    "UInt32": int, "Int64": int, "UInt64": int,
    "Boolean": bool, "String": str,
}


def start_value(variable):
    """A variable's declared start value in its Python type (None if it has none)."""
    s = variable.start
    if s is None or not isinstance(s, str):
        return s
    python_type = PYTHON_TYPE.get(variable.type, str)
    if python_type is bool:
        return s.strip().lower() in ("true", "1")
    return python_type(s)


def parse_value(variable, text: str):
    """A command-line value for this variable, converted to its FMI type."""
    python_type = PYTHON_TYPE.get(variable.type, str)
    if python_type is bool:
        low = text.strip().lower()
        if low not in ("true", "false", "1", "0"):
            raise ValueError(f"{variable.name} is Boolean: give true or false, not {text!r}")
        return low in ("true", "1")
    return python_type(text)
