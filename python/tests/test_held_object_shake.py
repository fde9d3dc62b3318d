"""A held object is not shaken by the devices' noise more than the tracker's own noise allows
(issue 18; schedules/users/cube_table_sim.yaml, the simulation-controlled hand).

The tracker runs at its specification noise, 0.8 mm RMS per axis (schedules/users/*.yaml,
docs/users.md "Device noise"): a hand that passed it on unchanged would move a held cube by
sqrt(3) * 0.8 = 1.39 mm RMS. The bound is twice that, 2.77 mm: the cube, coupled to the
simulated palm (which follows the tracked hand through its drive), may take the noise but not
amplify it into a visible shake. Measured over users 1-10: 1.2-1.9 mm."""

import math

import numpy as np
import pytest

import tactus

TRACKER_NOISE_M = 0.8e-3
BOUND_M = 2 * math.sqrt(3) * TRACKER_NOISE_M


@pytest.mark.parametrize("seed", [1, 2, 3, 4, 5])
def test_a_held_cube_shakes_less_than_twice_the_tracker_noise(tmp_path, seed):
    trace = tmp_path / "t.trace"
    r = tactus.run("schedules/users/cube_table_sim.yaml", seed=seed, trace=trace)
    user = {e.type: e for e in r.events if e.source == "user"}
    if "wait" not in user or user["wait"].values["outcome"] != 0:
        pytest.skip(f"user {seed} did not hold the cube through the wait")
    # The user's `wait 1 s` with the cube lifted, from 0.2 s after the lift ended (the hand is
    # still; the tremor is 0.05 mm) to the wait's end.
    cube = tactus.read_trace(trace)["world.cube"]
    t = cube["time_ns"]
    during = cube[(t >= round((user["lift"].t + 0.2) * 1e9)) & (t <= round(user["wait"].t * 1e9))]
    assert len(during) > 100
    p = np.column_stack([during["p_m[0]"], during["p_m[1]"], during["p_m[2]"]])
    rms = math.sqrt(((p - p.mean(axis=0)) ** 2).sum(axis=1).mean())
    assert rms <= BOUND_M, f"the held cube moved {rms * 1e3:.2f} mm RMS"
