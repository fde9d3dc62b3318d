"""A small local sweep from Python, and its results table."""

import numpy as np

import tactus

SWEEP = """tactus_sweep: 1
name: minimal-cutoff
schedule: {schedule}
seeds: {{from: 1, to: 2}}
axes:
  - set: smooth.cutoff_Hz
    values: [1, 50]
"""


def test_sweep_and_results(tmp_path):
    import os

    sweep_file = tmp_path / "cutoff.yaml"
    sweep_file.write_text(SWEEP.format(schedule=os.path.abspath("examples/minimal.yaml")))
    table = tactus.sweep(str(sweep_file), str(tmp_path / "out"), jobs=2)
    assert len(table) == 4
    assert sorted(table["status"]) == ["failed", "failed", "passed", "passed"]
    # Each row's digest is the digest of the same run from Python.
    for _, row in table.iterrows():
        r = tactus.run("examples/minimal.yaml", seed=int(row["seed"]),
                       overrides={"smooth.cutoff_Hz": row["smooth.cutoff_Hz"]})
        assert r.digest == row["digest"]
    plain = tactus.load_results(str(tmp_path / "out"), as_pandas=False)
    assert isinstance(plain, np.ndarray) and len(plain) == 4
    assert plain["digest"].tolist() == table["digest"].tolist()
    assert plain["passed"].dtype == np.int64 and plain["passed"].sum() == 2
