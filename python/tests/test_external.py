"""Stepping, reading ports and driving an `external` instance from a Python loop."""

import numpy as np
import pytest

import tactus

SCHEDULE = "python/tests/data/controller.yaml"


def control(gain, target=1.0, step_s=0.1):
    """A proportional controller in Python: every 0.1 s, u = gain * (target - y)."""
    sys = tactus.load(SCHEDULE)
    ys = []
    while sys.time < sys.duration:
        y = sys.port("plant.y")
        ys.append(y)
        sys.set_input("ctrl", "u", gain * (target - y))
        sys.run_until(round(sys.time + step_s, 9))
    return ys, sys.finish()


def test_the_controller_drives_the_plant_deterministically():
    ys, r = control(gain=2.0)
    # The integrator under u = 2 (1 - y), held for 0.1 s at a time: y rises towards 1 without
    # overshoot.
    assert ys[0] == 0.0
    assert 0.9 < ys[-1] < 1.0
    assert all(a < b for a, b in zip(ys, ys[1:]))
    ys2, r2 = control(gain=2.0)
    assert ys2 == ys and r2.digest == r.digest
    _, r3 = control(gain=4.0)
    assert r3.digest != r.digest


def test_the_value_holds_from_the_next_activation():
    sys = tactus.load(SCHEDULE)
    sys.run_until(0.5)
    assert sys.time == 0.5 and sys.time_ns == 500_000_000
    assert sys.port("ctrl.u") == 0.0
    sys.set_input("ctrl", "u", 3.0)
    assert sys.port("ctrl.u") == 0.0  # nothing ran yet
    sys.run_until_ns(500_000_001)  # the activation at 0.5 s
    assert sys.port("ctrl.u") == 3.0
    sys.set_input("ctrl", "gains", np.array([1.0, 2.0, 3.0]))
    sys.set_input("ctrl", "target", {"p_m": (0.1, 0.2, 0.3), "q": [1, 0, 0, 0]})
    sys.run_until(0.52)
    g = sys.port("ctrl.gains")
    assert isinstance(g, np.ndarray) and g.dtype == np.float64 and g.tolist() == [1.0, 2.0, 3.0]
    target = sys.port("ctrl.target")
    assert target["p_m"].tolist() == [0.1, 0.2, 0.3] and target["q"].tolist() == [1, 0, 0, 0]
    # y_k = y_(k-1) + u_(k-1) dt (components/signal/filters.h): at 0.51 s, one 10 ms step of 3 V.
    assert sys.port("plant.y") == pytest.approx(3.0 * 0.01, abs=1e-12)


def test_struct_ports_are_dicts():
    sys = tactus.load("schedules/paper/throw.yaml")
    sys.run_until(0.05)
    ball = sys.port("world.ball1")
    assert set(ball) >= {"p_m", "q"}
    assert ball["p_m"].shape == (3,)
    contacts = sys.port("world.contacts")
    assert isinstance(contacts["contacts"], list)


def test_setting_a_non_external_instance_is_refused():
    sys = tactus.load(SCHEDULE)
    with pytest.raises(tactus.ScheduleError) as e:
        sys.set_input("plant", "y", 1.0)
    assert str(e.value) == ("instance 'plant' is not external (its impl is filter.integrator): "
                            "only an instance with `impl: external` takes values from the "
                            "program that runs the schedule")
    with pytest.raises(tactus.ScheduleError) as e:
        sys.set_input("ctrll", "u", 1.0)
    assert str(e.value) == ("no instance named 'ctrll' in python/tests/data/controller.yaml; "
                            "did you mean 'ctrl'?")
    with pytest.raises(tactus.ScheduleError) as e:
        sys.set_input("ctrl", "v", 1.0)
    assert str(e.value) == "external 'ctrl' has no port 'v'; did you mean 'u'?"
    with pytest.raises(ValueError) as e:
        sys.set_input("ctrl", "target", {"p_m": [1.0, 2.0], "q": [1.0, 0.0, 0.0, 0.0]})
    assert str(e.value) == "external 'ctrl', port 'target': 'p_m': expected 3 elements, got 2"
    with pytest.raises(ValueError) as e:
        sys.set_input("ctrl", "target", {"p_m": [1.0, 2.0, 3.0]})
    assert str(e.value) == "external 'ctrl', port 'target': 'q': missing"
    with pytest.raises(TypeError) as e:
        sys.set_input("ctrl", "u", "fast")
    assert str(e.value) == "external 'ctrl', port 'u': the value: expected a number (f64), got str"


def test_time_limits():
    sys = tactus.load(SCHEDULE)
    sys.run_until(1)
    with pytest.raises(tactus.ScheduleError) as e:
        sys.run_until(0.5)
    assert str(e.value) == "run_until: 0.5 s is before the time reached, 1 s"
    with pytest.raises(tactus.ScheduleError) as e:
        sys.run_until(3)
    assert str(e.value) == ("run_until: 3 s is past the end of the run (2 s); raise run.duration "
                            "in the schedule")
    r = sys.finish()
    assert r.summary["sim_time_s"] == 2.0
