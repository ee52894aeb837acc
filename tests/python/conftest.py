"""Shared fixtures of the Python package's tests: the `locoid` executable of the same build (to
compare the package with the command) and a small noise-free multi-experiment dataset."""

import json
import os
import subprocess

import pytest

import locoid


@pytest.fixture(scope="session")
def locoid_exe():
    exe = os.environ.get("LOCOID_EXE")
    if not exe or not os.path.exists(exe):
        pytest.skip("LOCOID_EXE is not set to the locoid executable (ctest sets it)")
    return exe


@pytest.fixture(scope="session")
def run_cli(locoid_exe):
    """Runs `locoid ARGS...`; returns (exit code, stdout, stderr)."""

    def run(*args):
        done = subprocess.run([locoid_exe, *map(str, args)], capture_output=True, text=True,
                              env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))
        return done.returncode, done.stdout, done.stderr

    return run


@pytest.fixture()
def noise_free():
    """n = 4, m = 2, p = 3, K = 3 experiments of 300 to 500 samples, no noise."""
    return locoid.synth.lti(states=4, inputs=2, outputs=3, experiments=3, samples=300,
                            samples_max=500, seed=7)


def cli_json(text):
    return json.loads(text)
