"""pcl_terrain.ground gives what pcl_terrain_ground gives, labels in the input's order and shape."""
import numpy as np
import pytest

import pcl_terrain
from conftest import run_json, tool, without_times

HEIGHT = 1.7  # sensor above the ground [m]


def spinning_scan():
    """A 32-beam, 720-column scan (H, W, 3) of level ground z = -HEIGHT with a 3 m wall across x = 12 m
    (|y| < 4 m); truth 1 ground, 0 wall; rays that hit nothing within 60 m are NaN."""
    el = np.deg2rad(-25.0 + 26.0 * np.arange(32) / 31.0)[:, None]
    az = (-np.pi + 2.0 * np.pi * (np.arange(720) + 0.5) / 720.0)[None, :]
    d = np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el) + 0 * az], axis=-1)
    t_ground = np.where(d[..., 2] < 0, HEIGHT / -np.minimum(d[..., 2], -1e-9), np.inf)
    t_wall = np.where(d[..., 0] > 0, 12.0 / np.maximum(d[..., 0], 1e-9), np.inf)
    p_wall = t_wall[..., None] * d
    wall_ok = (np.abs(p_wall[..., 1]) < 4.0) & (p_wall[..., 2] > -HEIGHT) & (p_wall[..., 2] < 3.0 - HEIGHT)
    t_wall = np.where(wall_ok, t_wall, np.inf)
    t = np.minimum(t_ground, t_wall)
    truth = (t_ground < t_wall).astype(np.uint8)
    points = (t[..., None] * d).astype(np.float32)
    points[~(t < 60.0)] = np.nan
    truth[~(t < 60.0)] = 0
    return points, truth


def test_ground_equals_the_tool(tmp_path):
    points, _ = spinning_scan()
    path = tmp_path / "scan.npy"
    np.save(path, points.reshape(-1, 3))
    expected, code = run_json([tool("pcl_terrain_ground"), "--json", "--sensor-height", str(HEIGHT), str(path)])
    assert code == 0
    got = pcl_terrain.ground(points.reshape(-1, 3), sensor_height=HEIGHT)
    labels, grid = got.pop("labels"), got.pop("grid")
    got["file"] = str(path)
    assert without_times(got) == without_times(expected[0])
    assert int(labels.sum()) == got["ground_points"]
    assert len(grid["x"]) == got["cells"]
    assert int(grid["passable"].sum()) == got["passable_cells"]
    assert grid["class_names"] == ["unknown", "floor", "ramp", "step", "obstacle"]


def test_labels_follow_the_input_order_and_shape():
    points, truth = spinning_scan()
    got = pcl_terrain.ground(points, sensor_height=HEIGHT)
    assert got["labels"].shape == (32, 720) and got["labels"].dtype == np.uint8
    finite = np.isfinite(points).all(axis=-1)
    agree = (got["labels"] == truth)[finite].mean()
    assert agree > 0.97, agree  # ground and the wall told apart per point
    assert got["labels"][~finite].sum() == 0  # no-returns are never ground
    flat = pcl_terrain.ground(points.reshape(-1, 3), sensor_height=HEIGHT)
    assert np.array_equal(flat["labels"], got["labels"].reshape(-1))


def test_bad_options_and_arrays_raise_the_tools_message():
    points, _ = spinning_scan()
    with pytest.raises(ValueError, match="max"):
        pcl_terrain.ground(points, max_range=-5)
    with pytest.raises(ValueError, match="unknown option 'no_such_option'"):
        pcl_terrain.ground(points, no_such_option=1)
    with pytest.raises(ValueError):
        pcl_terrain.ground(np.zeros((5, 2), dtype=np.float32))
