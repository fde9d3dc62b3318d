"""Loading, stepping and finishing a run (docs/python.md)."""

import json
import numbers

from . import _tactus


def _yaml_text(value):
    """A Python value as the YAML text of a ``--set`` override (a str is YAML already)."""
    if isinstance(value, str):
        return value
    if hasattr(value, "tolist"):  # numpy arrays and scalars
        value = value.tolist()
    return json.dumps(value)


def _pairs(mapping, text=str):
    """``{"glove": "glove.replay"}`` or ``["glove=glove.replay"]`` as "KEY=VALUE" strings; ``text``
    writes a dict's values (the overrides' values are YAML)."""
    if mapping is None:
        return []
    if isinstance(mapping, dict):
        return [f"{k}={text(v)}" for k, v in mapping.items()]
    if isinstance(mapping, str):
        return [mapping]
    return list(mapping)


def _ns(t):
    """Seconds (an int or a float) as integer nanoseconds, rounded to the nearest."""
    if isinstance(t, bool) or not isinstance(t, numbers.Real):
        raise TypeError(f"expected a time in seconds (int or float), got {type(t).__name__}")
    if isinstance(t, numbers.Integral):
        return int(t) * 1_000_000_000
    return int(round(float(t) * 1e9))


class Event:
    """Something that happened: ``t`` (s), ``type``, ``source`` (the instance), ``values``."""

    def __init__(self, entry):
        entry = dict(entry)
        self.t = entry.pop("t_s")
        self.type = entry.pop("type")
        self.source = entry.pop("source")
        self.values = entry

    def __repr__(self):
        return (f"Event(t={self.t!r}, type={self.type!r}, source={self.source!r}, "
                f"values={self.values!r})")


class Expectation:
    """One ``expect:`` entry's result: ``name``, ``kind``, ``passed``, ``detail``, ``where``."""

    def __init__(self, entry):
        self.name = entry["name"]
        self.kind = entry["kind"]
        self.passed = entry["passed"]
        self.detail = entry["detail"]
        self.where = entry["where"]

    def __repr__(self):
        state = "ok" if self.passed else "FAIL"
        return f"Expectation({state} {self.name!r}: {self.detail})"


class Result:
    """A finished run.

    ``digest`` is the run digest as ``tactus run`` prints it (16 hex digits); ``summary`` the
    dict ``tactus run --summary FILE.json`` writes; ``events`` and ``expectations`` come from
    it as objects; ``passed`` is true when every expectation held.
    """

    def __init__(self, summary_json):
        self.summary = json.loads(summary_json)
        self.digest = self.summary["digest"]
        self.events = [Event(e) for e in self.summary["events"]]
        self.expectations = [Expectation(e) for e in self.summary["expectations"]]
        self.passed = all(e.passed for e in self.expectations)

    def __repr__(self):
        return f"Result(digest={self.digest!r}, passed={self.passed})"


class System:
    """An elaborated schedule, initialised at time 0, run step by step.

    Times are in seconds (an int or a float, rounded to the nearest nanosecond); ``time_ns``
    and ``run_until_ns`` give the exact integer nanoseconds the kernel counts in.
    """

    def __init__(self, native):
        self._run = native

    @property
    def time(self):
        """The time reached, in seconds: every instant before it has run."""
        return self._run.time_ns / 1e9

    @property
    def time_ns(self):
        return self._run.time_ns

    @property
    def duration(self):
        """The schedule's run.duration, in seconds."""
        return self._run.end_ns / 1e9

    @property
    def instances(self):
        """The instance names, in the schedule's order."""
        return self._run.instances

    @property
    def digest(self):
        """The run digest so far (16 hex digits)."""
        return self._run.digest

    def ports(self, instance):
        """An instance's ports as (name, type, unit, frame, "in" | "out") tuples."""
        return self._run.ports(instance)

    def run_until(self, t):
        """Runs every instant before ``t`` seconds (at most the schedule's duration)."""
        self._run.run_until(_ns(t))
        return self

    def run_until_ns(self, t_ns):
        self._run.run_until(int(t_ns))
        return self

    def port(self, name):
        """The committed value of output ``"instance.port"``: a dict for a struct, a numpy
        array for an array or list of numbers, a list for other lists, else int/float/bool/str."""
        return self._run.port(name)

    def set_input(self, instance, port, value):
        """Sets output ``port`` of the ``external`` instance ``instance`` (docs/schedules.md) to
        ``value`` (as port() returns it) from that instance's next activation on."""
        self._run.set_input(instance, port, value)

    def finish(self):
        """Runs to the schedule's duration, closes the trace and journals, checks the
        expectations; returns the Result. The System cannot run further."""
        return Result(self._run.finish())


def load(path, overrides=None, impl=None, seed=None, trace=None, journal=None):
    """Loads and elaborates a schedule as ``tactus run`` does, and initialises it.

    ``overrides``: ``{"PATH": value}`` (a value other than a str is written as JSON, which is
    YAML) or a list of ``"PATH=VALUE"`` as ``--set`` takes them; ``impl``: ``{"INSTANCE":
    "IMPL"}`` or ``["INSTANCE=IMPL"]`` as ``--impl``; ``seed`` as ``--seed``; ``trace`` a trace
    file to write (``--trace``); ``journal`` ``{"INSTANCE": FILE}`` as ``--journal``.
    Raises ScheduleError with the file, line and column of the problem.
    """
    native = _tactus.Run(str(path), _pairs(overrides, _yaml_text), _pairs(impl), _pairs(journal),
                         seed, "" if trace is None else str(trace))
    return System(native)


def run(path, **options):
    """``load(path, **options).finish()``: the whole run; the digest of ``tactus run``."""
    return load(path, **options).finish()
