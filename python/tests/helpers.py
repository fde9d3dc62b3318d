"""What the Python tests share: the tactus command line, to compare with."""

import subprocess

import tactus.sweeps


def cli(*args):
    """Runs the tactus executable; (exit code, stdout, stderr)."""
    done = subprocess.run([tactus.sweeps.tactus_command(), *args], capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


def cli_digest(*args):
    """The digest `tactus run ARGS --quiet` prints."""
    code, out, err = cli("run", *args, "--quiet")
    assert code in (0, 1), err
    assert out.startswith("digest "), out
    return out.split()[1]
