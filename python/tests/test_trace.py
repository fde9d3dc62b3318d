"""Trace files as numpy structured arrays and pandas DataFrames, variable-length ports whole."""

import numpy as np
import pytest

import tactus



@pytest.fixture(scope="module")
def throw(tmp_path_factory):
    path = tmp_path_factory.mktemp("trace") / "throw.trace"
    result = tactus.run("schedules/paper/throw.yaml", trace=str(path))
    return result, tactus.read_trace(str(path))


def test_fixed_ports_are_one_row_per_instant(throw):
    result, trace = throw
    assert trace.footer == {"digest": result.digest, "instants": result.summary["instants"]}
    ball = trace["world.ball1"]
    assert ball.dtype.names[:4] == ("time_ns", "p_m[0]", "p_m[1]", "p_m[2]")
    assert ball.dtype["time_ns"] == np.int64 and ball.dtype["p_m[0]"] == np.float64
    assert np.all(np.diff(ball["time_ns"]) > 0)
    assert trace.ports["world.contacts"]["tables"] == ["world.contacts"]


def test_a_list_port_is_long_with_every_element(throw):
    _, trace = throw
    contacts = trace["world.contacts"]
    assert contacts.dtype.names[:5] == ("time_ns", "index", "body1", "body2", "region")
    assert "depth_m" in contacts.dtype.names and contacts.dtype["body1"] == np.int32
    # Independently: step a second run to just after each activation of world and add up
    # the lengths of the lists it committed.
    times = np.unique(trace["world.contacts"]["time_ns"])
    sys = tactus.load("schedules/paper/throw.yaml")
    total, deepest = 0, 0.0
    for t in np.unique(trace["world.ball1"]["time_ns"]):  # every activation of world
        sys.run_until_ns(int(t) + 1)
        now = sys.port("world.contacts")["contacts"]
        total += len(now)
        deepest = max([deepest] + [c["depth_m"] for c in now])
    assert len(contacts) == total > 1000
    assert contacts["depth_m"].max() == deepest
    # The index counts within each instant from 0.
    first = contacts[contacts["time_ns"] == times[-1]]
    assert first["index"].tolist() == list(range(len(first)))


def test_a_port_with_fields_and_a_list_keeps_both(throw):
    _, trace = throw
    tables = [t for p in trace.ports.values() for t in p["tables"]]
    proxies = [p for p, info in trace.ports.items() if info["type"] == "physics.HandProxies"]
    assert proxies, "throw.yaml has the hand's proxies"
    p = proxies[0]
    assert trace.ports[p]["tables"] == [p, p + ".bodies"]
    assert trace[p].dtype.names == ("time_ns", "left", "length_m", "breadth_m")
    bodies = trace[p + ".bodies"]
    assert bodies.dtype.names[:3] == ("time_ns", "index", "p_m[0]")
    assert len(bodies) > 0 and len(bodies) % len(trace[p]) == 0  # as many proxies each time
    assert len(tables) == len(trace)


def test_pandas(throw):
    _, trace = throw
    frames = trace.to_pandas()
    df = frames["world.contacts"]
    assert list(df.columns[:2]) == ["time_ns", "index"]
    assert len(df) == len(trace["world.contacts"])
    assert df["depth_m"].sum() == pytest.approx(trace["world.contacts"]["depth_m"].sum())
    assert trace.to_pandas("world.ball1").shape == (len(trace["world.ball1"]),
                                                     len(trace["world.ball1"].dtype.names))


def test_not_a_trace(tmp_path):
    path = tmp_path / "x.trace"
    path.write_text("hello")
    with pytest.raises(tactus.ScheduleError) as e:
        tactus.read_trace(str(path))
    assert e.value.file == str(path)
