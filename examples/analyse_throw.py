"""The throwing experiment from Python, notebook style (docs/python.md).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/analyse_throw.py [OUT_DIR]

Runs schedules/paper/throw.yaml with a trace, prints what happened, reads the trace into
numpy arrays (pandas DataFrames when pandas is installed) and, if matplotlib is installed,
plots the balls' heights and the contact count into OUT_DIR/throw.png.
"""

import os
import sys
import tempfile

import numpy as np

import tactus

# %% Run the schedule, recording every port.
out_dir = sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp(prefix="tactus-throw-")
os.makedirs(out_dir, exist_ok=True)
trace_file = os.path.join(out_dir, "throw.trace")
result = tactus.run("schedules/paper/throw.yaml", trace=trace_file)
print(f"digest {result.digest}, {result.summary['instants']} instants, "
      f"{sum(e.passed for e in result.expectations)}/{len(result.expectations)} expectations held")

# %% The events: grasps and releases.
for e in result.events:
    if e.type in ("grasp", "release"):
        print(f"  {e.t:6.3f} s  {e.source}: {e.type} {e.values}")

# %% The trace as numpy structured arrays: one table per port, world.contacts in long form.
trace = tactus.read_trace(trace_file)
contacts = trace["world.contacts"]
times, per_instant = np.unique(contacts["time_ns"], return_counts=True)
print(f"world.contacts: {len(contacts)} contacts over {len(times)} instants, "
      f"at most {per_instant.max()} at once, deepest {contacts['depth_m'].max() * 1e3:.2f} mm")
for ball in ("ball1", "ball2", "ball3"):
    b = trace[f"world.{ball}"]
    print(f"{ball}: highest at {b['p_m[2]'].max():.3f} m, "
          f"ends at x = {b['p_m[0]'][-1]:.3f} m")

# %% The same as pandas DataFrames, if pandas is installed.
try:
    frames = trace.to_pandas()
    per_body = frames["world.contacts"].groupby("body1").size().sort_values(ascending=False)
    print("contacts by body1 (top 5):", per_body.head().to_dict())
except ImportError:
    print("(pandas not installed: skipping the DataFrames)")

# %% A plot, if matplotlib is installed.
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("(matplotlib not installed: no plot)")
else:
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
    for ball in ("ball1", "ball2", "ball3"):
        b = trace[f"world.{ball}"]
        top.plot(b["time_ns"] * 1e-9, b["p_m[2]"], label=ball)
    top.set_ylabel("height (m)")
    top.legend()
    bottom.step(times * 1e-9, per_instant, where="post")
    bottom.set_ylabel("contacts")
    bottom.set_xlabel("simulated time (s)")
    png = os.path.join(out_dir, "throw.png")
    fig.savefig(png, dpi=100)
    print(f"wrote {png}")
