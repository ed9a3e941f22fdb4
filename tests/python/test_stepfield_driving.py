"""extract_blocks and DrivingSession give what pcl_terrain_stepfield and pcl_terrain_map give."""
import math

import numpy as np
import pytest

import pcl_terrain
from conftest import run_json, tool

MOUNT = {"sensor_height": 0.75, "sensor_pitch": 40}


# What a record may differ in between a file and an array of it: the name, and the time it took.
PER_RUN = ("file", "time_ms")


def same_record(got, expected):
    return {k: v for k, v in got.items() if k not in PER_RUN} == {k: v for k, v in expected.items() if k not in PER_RUN}


def test_extract_blocks_is_the_tools_stepfield_record(samples):
    frame = str(samples / "map" / "frame_02.pcd")
    expected, code = run_json([tool("pcl_terrain_stepfield"), "--json", "--sensor-height", "0.75", "--sensor-pitch", "40", frame])
    assert code == 0
    got = pcl_terrain.extract_blocks(pcl_terrain.load(frame), **MOUNT)
    assert got["schema"] == "stepfield/1" and got["file"] == "<array>" and got["status"] == "ok"
    assert len(got["blocks"]) > 10 and {"level_m", "a", "b"} <= set(got["blocks"][0])
    record = {k: v for k, v in got.items() if not k.startswith("heightfield")}
    assert same_record(record, expected[0])
    h = got["heightfield"]
    assert h.dtype == np.float32 and h.ndim == 2 and np.isfinite(h).sum() > 1000


def test_extract_blocks_takes_the_tools_levels(samples):
    frame = pcl_terrain.load(str(samples / "map" / "frame_02.pcd"))
    got = pcl_terrain.extract_blocks(frame, levels="0.1,0.3", **MOUNT)
    assert {b["level_m"] for b in got["blocks"]} <= {0.1, 0.3}
    with pytest.raises(ValueError, match="--levels"):
        pcl_terrain.extract_blocks(frame, levels="nan", **MOUNT)


def test_driving_session_decides_as_the_map_tool(samples):
    frames = sorted(str(p) for p in (samples / "map").glob("frame_*.pcd"))
    expected, code = run_json([tool("pcl_terrain_map"), "--json", "--sensor-height", "0.75", "--sensor-pitch", "40"] + frames)
    assert code == 0 and len(expected) == len(frames)
    session = pcl_terrain.DrivingSession(**MOUNT)
    for path, record in zip(frames, expected):
        got = session.process(pcl_terrain.load(path))
        assert got["schema"] == "map/1" and got["file"] == "<array>"
        assert isinstance(got["motion"], dict) and "quality" in got["motion"]
        assert same_record(got, record)
    assert len(session.map_blocks) == expected[-1]["map_blocks"]
    assert "IF" in session.rules_text() or "THEN" in session.rules_text() or session.rules_text()
