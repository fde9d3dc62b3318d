"""Sweeps (docs/sweeps.md) from Python: run through the tactus command, tables read back."""

import csv
import os
import shutil
import subprocess

import numpy as np

from . import _tactus
from .errors import RunError, ScheduleError


def tactus_command():
    """The tactus executable a sweep runs: $TACTUS_BIN, else PREFIX/bin/tactus-bin beside an
    installed package (PREFIX/lib/python3.X/dist-packages/tactus), else the build tree's
    bin/tactus-bin, else tactus-bin or tactus on PATH."""
    installed = os.path.join(os.path.dirname(os.path.abspath(__file__)), *[".."] * 4, "bin",
                             "tactus-bin")
    for candidate in (os.environ.get("TACTUS_BIN"), installed,
                      os.path.join(_tactus.bin_dir, "tactus-bin")):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    for name in ("tactus-bin", "tactus"):
        found = shutil.which(name)
        if found:
            return found
    raise RunError("no tactus executable: set TACTUS_BIN to the tactus-bin to run sweeps with")


def sweep(sweep_file, out_dir, jobs=None, resume=False, timeout=None, quiet=True):
    """Runs ``tactus sweep SWEEP_FILE -o OUT_DIR [-j JOBS]`` on this machine and returns
    load_results(out_dir). Exit code 2 (a bad sweep file) raises ScheduleError, any other
    failure RunError; rows that fail their expectations do not (see the table's ``status``)."""
    cmd = [tactus_command(), "sweep", str(sweep_file), "-o", str(out_dir)]
    if jobs is not None:
        cmd += ["-j", str(int(jobs))]
    if resume:
        cmd.append("--resume")
    if timeout is not None:
        cmd += ["--timeout", str(timeout)]
    done = subprocess.run(cmd, capture_output=quiet, text=True)
    if done.returncode == 2:
        raise ScheduleError((done.stderr or "").strip() or "tactus sweep: bad input")
    if done.returncode not in (0, 1):
        why = (done.stderr or "").strip()
        raise RunError(f"{' '.join(cmd)} exited with {done.returncode}: {why}")
    return load_results(out_dir)


# The columns that are text whatever they hold (a digest may be all digits).
_TEXT = ("group", "status", "reason", "digest", "command")


def _column(values):
    """A numpy column: int64 if every field is an integer, float64 if a number (empty: NaN),
    else str."""
    for kind in (np.int64, np.float64):
        try:
            return np.array([kind(v) if v != "" else np.nan for v in values], dtype=kind)
        except ValueError:
            continue
    return np.array(values, dtype=object)


def load_results(directory, as_pandas=None):
    """The sweep's ``results.csv`` as a pandas DataFrame when pandas is importable (or
    ``as_pandas`` is true), else a numpy structured array (text columns as objects)."""
    path = os.path.join(str(directory), "results.csv")
    if not os.path.exists(path):
        raise ScheduleError(f"{path}: no such file; is {directory} a finished sweep directory?")
    if as_pandas is None or as_pandas:
        try:
            import pandas as pd

            table = pd.read_csv(path, dtype={c: str for c in _TEXT}, keep_default_na=False,
                                na_values=[""])
            for c in _TEXT:
                if c in table:
                    table[c] = table[c].fillna("")
            return table
        except ImportError:
            if as_pandas:
                raise
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    cols = [(name, np.array([r[i] for r in body], dtype=object) if name in _TEXT
             else _column([r[i] for r in body])) for i, name in enumerate(header)]
    table = np.empty(len(body), dtype=[(n, c.dtype) for n, c in cols])
    for n, c in cols:
        table[n] = c
    return table
