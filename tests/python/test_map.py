"""pcl_terrain.TraversabilityMap: integrate a labelled scan, layers as read-only views without a copy."""
import numpy as np
import pytest

import pcl_terrain as pt


def flat_patch():
    # Ground 2.5 .. 8 m ahead of a sensor 1.7 m up, plus a 1 m tall post of non-ground points at x = 6 m.
    xs, ys = np.meshgrid(np.linspace(2.5, 8, 60), np.linspace(-3, 3, 60))
    ground = np.stack([xs.ravel(), ys.ravel(), np.full(xs.size, -1.7)], 1)
    zs = np.linspace(-1.4, -0.7, 20)
    post = np.stack([np.full(20, 6.05), np.full(20, 0.05), zs], 1)
    points = np.vstack([ground, post]).astype(np.float32)
    labels = np.concatenate([np.ones(len(ground), np.uint8), np.zeros(len(post), np.uint8)])
    return points, labels


def test_integrate_and_views():
    m = pt.TraversabilityMap(resolution=0.5, min_x=-10, max_x=10, min_y=-5, max_y=5)
    assert m.shape == (20, 40)
    assert m.origin == (-10.0, -5.0)
    points, labels = flat_patch()
    pose = np.eye(4)
    pose[2, 3] = 1.7  # map_from_sensor: the sensor 1.7 m above the map's z = 0
    r = m.integrate(points, labels, pose)
    assert r["ground_points"] == 3600
    e = m.elevation
    assert e.shape == (20, 40) and e.dtype == np.float32
    assert not e.flags.writeable
    assert np.shares_memory(e, m.elevation)  # the map's own memory, twice
    assert np.nanmax(np.abs(e)) < 1e-4
    # Cell (row, col) of x = 6.05, y = 0.05: col (6.05 + 10) / 0.5 = 32, row (0.05 + 5) / 0.5 = 10.
    assert m.cost[10, 32] == 1.0
    assert m.cell_class[10, 32] == 4  # obstacle
    assert m.cost[10, 28] < 0.5  # x = 4 m: free ground
    assert np.isnan(m.cost[0, 0])  # never seen: unknown, not free
    assert m.layer_names[0] == "elevation"


def test_views_survive_the_next_scan_and_bad_input_raises():
    m = pt.TraversabilityMap(resolution=0.5, min_x=-10, max_x=10, min_y=-5, max_y=5)
    view = m.last_seen
    points, labels = flat_patch()
    m.integrate(points, labels, None, time=3.0)
    assert np.nanmax(view) == 3.0  # the view sees the update: no copy
    with pytest.raises(ValueError, match="resolution"):
        pt.TraversabilityMap(resolution=0)
    with pytest.raises(ValueError, match="unknown setting"):
        pt.TraversabilityMap(resolutoin=0.2)
    with pytest.raises(ValueError, match="labels"):
        m.integrate(points, labels[:-1])
