"""A run from Python gives the digest, summary and expectations of `tactus run`."""

import subprocess
import sys

import tactus
from helpers import cli_digest


def test_throw_digest_equals_the_command_line():
    # The check, as a user types it.
    code = "import tactus; r = tactus.run('schedules/paper/throw.yaml'); print(r.digest)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == cli_digest("schedules/paper/throw.yaml")


def test_summary_events_and_expectations():
    r = tactus.run("schedules/paper/throw.yaml")
    assert r.summary["digest"] == r.digest
    assert r.summary["complete"] is True
    assert r.summary["schedule"] == "schedules/paper/throw.yaml"
    assert len(r.expectations) == 24
    assert all(e.passed for e in r.expectations) and r.passed
    grasps = [e for e in r.events if e.type == "grasp" and e.source == "grasp"]
    assert len(grasps) == 3
    assert grasps[0].t < grasps[1].t < grasps[2].t
    names = [i["name"] for i in r.summary["instances"]]
    assert "world" in names and "grasp" in names


def test_overrides_as_dict_or_list_equal_set():
    want = cli_digest("examples/minimal.yaml", "--set", "smooth.cutoff_Hz=2.5")
    assert tactus.run("examples/minimal.yaml", overrides={"smooth.cutoff_Hz": 2.5}).digest == want
    assert tactus.run("examples/minimal.yaml", overrides=["smooth.cutoff_Hz=2.5"]).digest == want
    assert tactus.run("examples/minimal.yaml").digest != want


def test_failed_expectation_is_a_result_not_an_exception():
    r = tactus.run("examples/minimal.yaml", overrides={"smooth.cutoff_Hz": 50})
    assert not r.passed
    [e] = r.expectations
    assert (e.name, e.kind, e.passed) == ("the filter attenuates by 3 dB", "range", False)
    assert e.where == "examples/minimal.yaml:16:5"


def test_seed_equals_seed_flag():
    want = cli_digest("schedules/users/cube_table.yaml", "--seed", "2")
    assert tactus.run("schedules/users/cube_table.yaml", seed=2).digest == want
    assert tactus.run("schedules/users/cube_table.yaml", seed=3).digest != want


def test_journal_then_impl_replay_gives_the_digest(tmp_path):
    journal = tmp_path / "sine.journal"
    recorded = tactus.run("examples/minimal.yaml", journal={"sine": str(journal)})
    replayed = tactus.run("examples/minimal.yaml", impl={"sine": "replay"},
                          overrides={"sine.file": str(journal)})
    assert replayed.digest == recorded.digest
    assert replayed.digest == cli_digest("examples/minimal.yaml", "--impl", "sine=replay",
                                         "--set", f"sine.file={journal}")
