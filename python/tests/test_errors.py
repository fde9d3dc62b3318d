"""Bad input raises tactus.ScheduleError with the place and message `tactus run` prints."""

import pytest

import tactus
from helpers import cli

BAD = """tactus: 1
run: {duration: 1 s}
instances:
  - name: sine
    impl: signal.sin
    rate: 100 Hz
"""


def test_schedule_error_carries_file_line_column_and_message(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD)
    with pytest.raises(tactus.ScheduleError) as e:
        tactus.load(str(path))
    err = e.value
    assert (err.file, err.line, err.column) == (str(path), 5, 11)
    assert err.message == ("instance 'sine': unknown implementation 'signal.sin'; did you mean "
                           "'signal.sine'? (`tactus list` shows all)")
    assert str(err) == f"{path}:5:11: {err.message}"
    code, _, stderr = cli("run", str(path))
    assert code == 2 and str(err) in stderr


def test_an_override_that_reaches_nothing():
    with pytest.raises(tactus.ScheduleError) as e:
        tactus.load("examples/minimal.yaml", overrides={"smooth.cutof_Hz": 2})
    assert e.value.file == "--set smooth.cutof_Hz=2"
    assert (e.value.line, e.value.column) == (0, 0)
    code, _, stderr = cli("run", "examples/minimal.yaml", "--set", "smooth.cutof_Hz=2")
    assert code == 2 and str(e.value) in stderr


def test_an_impl_for_a_missing_instance():
    with pytest.raises(tactus.ScheduleError) as e:
        tactus.load("examples/minimal.yaml", impl={"sin": "replay"})
    assert str(e.value) == "--impl: no instance named 'sin' in examples/minimal.yaml"
    assert e.value.file == "" and e.value.message == str(e.value)


def test_a_missing_port():
    sys = tactus.load("examples/minimal.yaml")
    with pytest.raises(tactus.ScheduleError) as e:
        sys.port("smooth.x")
    assert str(e.value) == ("port: no output 'smooth.x' in examples/minimal.yaml (give "
                            "INSTANCE.PORT; `tactus list IMPL` shows an instance's ports)")
