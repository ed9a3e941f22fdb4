"""extract_blocks and DrivingSession give what pcl_terrain_stepfield and pcl_terrain_map give."""
import math

import numpy as np

import pcl_terrain
from conftest import run_json, tool

MOUNT = {"sensor_height": 0.75, "sensor_pitch": 40}


def test_extract_blocks_equals_the_tool(samples):
    frame = str(samples / "map" / "frame_02.pcd")
    expected, code = run_json([tool("pcl_terrain_stepfield"), "--json", "--sensor-height", "0.75", "--sensor-pitch", "40", frame])
    assert code == 0
    got = pcl_terrain.extract_blocks(pcl_terrain.load(frame), **MOUNT)
    assert got["status"] == expected[0]["status"] == "ok"
    assert len(got["blocks"]) == len(expected[0]["blocks"])
    for a, b in zip(got["blocks"], expected[0]["blocks"]):
        assert math.isclose(a["height_m"], b["height_m"], abs_tol=1e-9)
        assert math.isclose(a["x"], b["x"], abs_tol=1e-9)
    assert math.isclose(got["grids"][0]["theta_deg"], expected[0]["grids"][0]["theta_deg"], abs_tol=1e-9)
    h = got["heightfield"]
    assert h.dtype == np.float32 and h.ndim == 2 and np.isfinite(h).sum() > 1000


def test_driving_session_decides_as_the_map_tool(samples):
    frames = sorted(str(p) for p in (samples / "map").glob("frame_*.pcd"))
    expected, code = run_json([tool("pcl_terrain_map"), "--json", "--sensor-height", "0.75", "--sensor-pitch", "40"] + frames)
    assert code == 0 and len(expected) == len(frames)
    session = pcl_terrain.DrivingSession(**MOUNT)
    for path, record in zip(frames, expected):
        got = session.process(pcl_terrain.load(path))
        assert got["action"] == record["action"]
        assert got["rule_path"] == record["rule_path"]
        assert got["map_blocks"] == record["map_blocks"]
        assert sorted(got["features"]) == sorted(record["features"])
    assert len(session.map_blocks) == expected[-1]["map_blocks"]
    assert "IF" in session.rules_text() or "THEN" in session.rules_text() or session.rules_text()
