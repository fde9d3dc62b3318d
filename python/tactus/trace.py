"""Trace files (``tactus run --trace FILE``) as numpy structured arrays (docs/python.md)."""

import numpy as np

from . import _tactus


def _structured(columns):
    n = len(columns[0][1])
    table = np.empty(n, dtype=[(name, a.dtype) for name, a in columns])
    for name, a in columns:
        table[name] = a
    return table


class Trace(dict):
    """Table name -> numpy structured array, in the trace's port order.

    A fixed-size port is one table named after it: ``time_ns`` (int64), then its fields
    flattened ("p_m[2]", "status.light"; "value" for a scalar), one row per recorded instant.
    A list is a long table, one row per element: ``time_ns``, ``index``, the element's fields;
    a port that is only a list (``world.contacts``) is that table, while a port with fields
    besides its lists keeps them under its name and each list is "PORT.FIELD".
    ``ports`` maps each port to its type, schema, unit, frame and tables; ``header`` and
    ``footer`` (None if the run did not end normally) describe the file.
    """

    def __init__(self, raw):
        super().__init__((name, _structured(cols)) for name, cols in raw["tables"])
        self.ports = raw["ports"]
        self.header = raw["header"]
        self.footer = raw["footer"]
        self.fault = raw["fault"]
        self.cut_off = raw["cut_off"]

    def to_pandas(self, name=None):
        """A pandas DataFrame of one table, or a dict of every table's DataFrame."""
        import pandas as pd

        if name is not None:
            return pd.DataFrame(self[name])
        return {k: pd.DataFrame(v) for k, v in self.items()}


def read_trace(path):
    """Reads a whole trace (or journal) file; ScheduleError if it is not one or is damaged."""
    return Trace(_tactus.read_trace_tables(str(path)))
