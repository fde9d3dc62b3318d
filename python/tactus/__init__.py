"""tactus from Python: load, step and finish runs, read traces, run sweeps (docs/python.md).

    import tactus
    r = tactus.run("schedules/paper/throw.yaml")
    print(r.digest)            # the digest `tactus run` prints
"""

from .errors import RunError, ScheduleError
from .system import Event, Expectation, Result, System, load, run
from .sweeps import load_results, sweep
from .trace import Trace, read_trace

__all__ = ["Event", "Expectation", "Result", "RunError", "ScheduleError", "System", "Trace",
           "load", "load_results", "read_trace", "run", "sweep"]
