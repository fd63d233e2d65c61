"""Shared fixtures: the shipped scene, the seeground CLI to compare with, the module itself."""
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("SG_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
SEEGROUND_EXE = os.environ.get("SG_SEEGROUND_EXE", os.path.join(SOURCE_DIR, "build", "seeground"))
SCENES_DIR = os.path.join(SOURCE_DIR, "data", "scenes")
BEDROOM = os.path.join(SCENES_DIR, "synth_bedroom_01")


@pytest.fixture(scope="session")
def sg():
    import seeground  # built into build/python; ctest puts it on PYTHONPATH

    return seeground


@pytest.fixture(scope="session")
def bedroom(sg):
    return sg.load_scene(BEDROOM)


@pytest.fixture(scope="session")
def bedroom_queries():
    with open(os.path.join(BEDROOM, "queries.jsonl")) as f:
        return [json.loads(line) for line in f if line.strip()]


def run_cli(*args):
    """Runs the seeground CLI; fails the test with its output when it does not succeed."""
    r = subprocess.run([SEEGROUND_EXE, *args], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, f"seeground {' '.join(args)} failed:\n{r.stdout}\n{r.stderr}"
    return r.stdout
