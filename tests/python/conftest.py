"""Shared fixtures: where the samples and the built tools are (ctest passes them in the environment)."""
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("PCL_TERRAIN_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def tool(name):
    """Path of a built tool, from PCL_TERRAIN_TOOL_<NAME> (set by tests/python/CMakeLists.txt)."""
    path = os.environ.get("PCL_TERRAIN_TOOL_" + name.upper())
    if not path:
        pytest.skip(f"{name} is not built")
    return path


def run_json(args):
    """Runs a tool; its stdout JSON lines as dicts, and the exit code."""
    done = subprocess.run(args, capture_output=True, text=True, check=False)
    return [json.loads(line) for line in done.stdout.splitlines() if line.strip()], done.returncode


def without_times(record):
    """A record without the fields that measure time (they differ from run to run)."""
    if isinstance(record, dict):
        return {k: without_times(v) for k, v in record.items() if not k.endswith("_ms")}
    if isinstance(record, list):
        return [without_times(v) for v in record]
    return record


@pytest.fixture
def samples():
    return SOURCE / "samples"
