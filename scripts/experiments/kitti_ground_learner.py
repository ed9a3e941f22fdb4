#!/usr/bin/env python3
"""How far per-point geometry can go on the two SemanticKITTI demo scans (docs/GROUND.md).

An experiment, not a test: it asks a learner instead of a rule whether the F1 targets of issue 12
(0.99 under protocol (a), 0.97 under (b)) are within reach of geometric features on these scans.
It segments both scans with pcl_terrain.ground (the settings of tests/ground/test_ground_real_data),
computes 31 features per point from the points and our labels, trains scikit-learn classifiers on
one scan's truth and scores them on the other scan (train and test never share a scan), on halves
of a scan split by azimuth, and as the two hand rules read off a shallow tree. It prints Markdown.

Needs the built Python module (PYTHONPATH=build/python) and Debian's python3-numpy, python3-scipy
and python3-sklearn (not installed by scripts/setup.sh: nothing else uses them). About 2 minutes
on one core; --coarse adds twelve larger-scale features (about 5 minutes more).

  PYTHONPATH=build/python python3 scripts/experiments/kitti_ground_learner.py
"""
import argparse
import sys
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree
from sklearn.ensemble import HistGradientBoostingClassifier
from sklearn.tree import DecisionTreeClassifier

import pcl_terrain

# Learning-map ids of the demo labels: road, parking, sidewalk, other-ground, terrain.
GROUND = [9, 10, 11, 12, 17]
UNLABELED, VEGETATION = 0, 15
# Scan 000700's sensor is not at the origin: the offset tests/hough/test_real_data.cpp removes [m].
OFFSETS = {"000750": (0.0, 0.0), "000700": (1.5, -99.75)}


def scored_mask(truth, protocol):
    """The points a protocol scores (and a learner trained for it trains on): (a) leaves out
    vegetation and unlabeled, (b) only unlabeled."""
    mask = truth != UNLABELED
    return mask & (truth != VEGETATION) if protocol == "a" else mask


def f1_scores(truth, ground):
    """{"a": F1, "b": F1} of the ground labels against the truth (docs/GROUND.md protocols)."""
    is_ground = np.isin(truth, GROUND)
    out = {}
    for protocol in "ab":
        scored = scored_mask(truth, protocol)
        tp = np.sum(is_ground & ground)
        fp = np.sum(~is_ground & scored & ground)
        fn = np.sum(is_ground & ~ground)
        p, r = tp / (tp + fp), tp / (tp + fn)
        out[protocol] = 2 * p * r / (p + r)
    return out


def pca_features(xyz, tree, radius):
    """Per point, over the points within radius [m]: count, |normal z|, the two smallest standard
    deviations [m] and the z extent [m]."""
    out = np.zeros((len(xyz), 5))
    for i, near in enumerate(tree.query_ball_point(xyz, radius)):
        if len(near) < 4:
            out[i] = [len(near), 0.0, 9.0, 9.0, 0.0]
            continue
        q = xyz[near]
        c = q - q.mean(0)
        w, v = np.linalg.eigh(c.T @ c / len(near))
        w = np.maximum(w, 0.0)
        out[i] = [len(near), abs(v[2, 0]), np.sqrt(w[0]), np.sqrt(w[1]), np.ptp(q[:, 2])]
    return out


def features(xyz, ours):
    """The 31 features of docs/GROUND.md; the last column is our label."""
    xy = xyz[:, :2]
    columns = [np.hypot(xyz[:, 0], xyz[:, 1])]
    ground = np.flatnonzero(ours)
    ground_tree = cKDTree(xy[ground])
    for radius in (0.5, 1.0, 2.0):  # height over the median and the lowest of our ground nearby
        near = ground_tree.query_ball_point(xy, radius)
        median = np.array([np.median(xyz[ground[n], 2]) if n else np.nan for n in near])
        lowest = np.array([xyz[ground[n], 2].min() if n else np.nan for n in near])
        columns += [np.nan_to_num(xyz[:, 2] - median, nan=2.0),
                    np.nan_to_num(xyz[:, 2] - lowest, nan=2.0)]
    column_tree = cKDTree(xy)
    for radius in (0.2, 0.5):  # vertical columns: rise above the point, depth below it, count
        near = column_tree.query_ball_point(xy, radius)
        columns += [np.array([xyz[n, 2].max() - xyz[i, 2] for i, n in enumerate(near)]),
                    np.array([xyz[i, 2] - xyz[n, 2].min() for i, n in enumerate(near)]),
                    np.array([len(n) for n in near])]
    tree = cKDTree(xyz)
    for radius in (0.3, 0.6, 1.2):
        pca = pca_features(xyz, tree, radius)
        columns += [pca[:, k] for k in range(5)]
    columns.append(ours.astype(float))
    return np.column_stack(columns)


def coarse_features(xyz):
    """Twelve larger-scale features: within 1, 2 and 4 m horizontally, the share of points 0.3 m
    over the lowest, the 90th height percentile over it, the point's height over it, the count."""
    tree = cKDTree(xyz[:, :2])
    columns = []
    for radius in (1.0, 2.0, 4.0):
        rows = np.zeros((len(xyz), 4))
        for i, near in enumerate(tree.query_ball_point(xyz[:, :2], radius)):
            z = xyz[near, 2]
            lowest = z.min()
            rows[i] = [np.mean(z > lowest + 0.3), np.percentile(z, 90) - lowest,
                       xyz[i, 2] - lowest, len(near)]
        columns.append(rows)
    return np.hstack(columns)


# Feature columns the hand rules read (see features()): the lowest ground within 2 m, |normal z| at
# 0.6 m and at 1.2 m.
LOWEST_GROUND_2M, NORMAL_Z_06, NORMAL_Z_12 = 6, 19, 24


def hand_rules(f, ours):
    """The two rules read off the depth-3 tree trained on 000750 for (a) (docs/GROUND.md)."""
    remove = ours & (f[:, NORMAL_Z_06] <= 0.64) & (f[:, NORMAL_Z_12] <= 0.52)
    add = ~ours & (f[:, NORMAL_Z_06] > 0.71) & (f[:, LOWEST_GROUND_2M] <= 0.3)
    return ours & ~remove, (ours & ~remove) | add


def voxel_block_normal_z(xyz, voxel):
    """|normal z| of the points in the 27 voxels around each point's voxel: the cheap form of a
    ball of radius about 1.5 voxels, from moments summed per voxel (not centred on the point)."""
    keys = np.floor(xyz / voxel).astype(np.int64)
    uniq, inverse = np.unique(keys, axis=0, return_inverse=True)
    inverse = inverse.ravel()
    local = xyz - uniq[inverse] * voxel
    n = np.bincount(inverse, minlength=len(uniq)).astype(float)
    s = np.stack([np.bincount(inverse, local[:, k], len(uniq)) for k in range(3)], 1)
    ss = np.stack([np.stack([np.bincount(inverse, local[:, a] * local[:, b], len(uniq))
                             for b in range(3)], 1) for a in range(3)], 1)
    index = {tuple(u): i for i, u in enumerate(uniq)}
    normal_z = np.ones(len(uniq))
    for i, u in enumerate(uniq):
        count, total, outer = 0.0, np.zeros(3), np.zeros((3, 3))
        for offset in np.ndindex(3, 3, 3):
            j = index.get((u[0] + offset[0] - 1, u[1] + offset[1] - 1, u[2] + offset[2] - 1))
            if j is None:
                continue
            d = (uniq[j] - u) * voxel  # voxel j's coordinates in voxel i's frame
            outer += ss[j] + np.outer(s[j], d) + np.outer(d, s[j]) + n[j] * np.outer(d, d)
            total += s[j] + n[j] * d
            count += n[j]
        if count >= 4:
            mean = total / count
            normal_z[i] = abs(np.linalg.eigh(outer / count - np.outer(mean, mean))[1][2, 0])
    return normal_z[inverse]


def row(cells):
    return "| " + " | ".join(cells) + " |"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", type=Path,
                        default=Path(__file__).resolve().parents[3] / "shared" / "data" /
                        "pointclouds" / "semantickitti_open3dml_demo",
                        help="folder with points/ and labels/ (default: ../shared/data/...)")
    parser.add_argument("--coarse", action="store_true", help="add the twelve 1-4 m features")
    args = parser.parse_args()
    if not (args.data / "points").is_dir():
        sys.exit(f"{args.data}: no points/ folder (the SemanticKITTI demo scans)")

    scans = {}
    for name, (dx, dy) in OFFSETS.items():
        xyz = np.load(args.data / "points" / f"{name}.npy").astype(np.float64)
        truth = np.load(args.data / "labels" / f"{name}.npy").astype(int).ravel()
        xyz[:, 0] -= dx
        xyz[:, 1] -= dy
        record = pcl_terrain.ground(xyz.astype(np.float32), sensor_height=1.73, min_range=2.7,
                                    max_range=80)
        ours = record["labels"].astype(bool)
        f = features(xyz, ours)
        if args.coarse:
            f = np.hstack([f, coarse_features(xyz)])
        scans[name] = (xyz, truth, ours, f)
        s = f1_scores(truth, ours)
        print(f"{name}: ours F1 (a) {s['a']:.4f} (b) {s['b']:.4f}", file=sys.stderr)

    print(row(["trained on", "scored on", "trained for", "rounds", "threshold", "F1 (a)", "F1 (b)"]))
    print(row(["---"] * 7))
    for train, test in (("000750", "000700"), ("000700", "000750")):
        _, truth, _, f = scans[train]
        _, test_truth, _, test_f = scans[test]
        for protocol in "ab":
            mask = scored_mask(truth, protocol)
            for rounds, rate in ((100, 0.1), (300, 0.05)):
                model = HistGradientBoostingClassifier(max_iter=rounds, learning_rate=rate,
                                                       random_state=0)
                model.fit(f[mask], np.isin(truth[mask], GROUND))
                p = model.predict_proba(test_f)[:, 1]
                for threshold in (0.3, 0.5, 0.7):
                    s = f1_scores(test_truth, p > threshold)
                    print(row([train, test, f"({protocol})", str(rounds), str(threshold),
                               f"{s['a']:.4f}", f"{s['b']:.4f}"]))

    print("\nHalves split by azimuth, trained for (b), 300 rounds: the held-out half scored")
    print(row(["scan", "held-out half", "learner F1 (a)", "(b)", "ours F1 (a)", "(b)",
               "learner on its training points (b)"]))
    print(row(["---"] * 7))
    for name, (xyz, truth, ours, f) in scans.items():
        east = np.arctan2(xyz[:, 1], xyz[:, 0]) > 0
        for train_half, label in ((east, "west"), (~east, "east")):
            mask = scored_mask(truth, "b") & train_half
            model = HistGradientBoostingClassifier(max_iter=300, learning_rate=0.05,
                                                   random_state=0)
            model.fit(f[mask], np.isin(truth[mask], GROUND))
            held_out = np.where(train_half, UNLABELED, truth)
            trained_on = np.where(train_half, truth, UNLABELED)
            p = model.predict(f).astype(bool)
            s, o, t = f1_scores(held_out, p), f1_scores(held_out, ours), f1_scores(trained_on, p)
            print(row([name, label, f"{s['a']:.4f}", f"{s['b']:.4f}", f"{o['a']:.4f}",
                       f"{o['b']:.4f}", f"{t['b']:.4f}"]))

    print("\nShallow trees on the other scan: change of F1 against ours, in points")
    print(row(["trained on", "for", "depth", "min leaf", "(a)", "(b)"]))
    print(row(["---"] * 6))
    for train, test in (("000750", "000700"), ("000700", "000750")):
        _, truth, _, f = scans[train]
        _, test_truth, test_ours, test_f = scans[test]
        base = f1_scores(test_truth, test_ours)
        for protocol in "ab":
            mask = scored_mask(truth, protocol)
            for depth in (2, 3, 4, 5):
                for leaf in (100, 500):
                    model = DecisionTreeClassifier(max_depth=depth, min_samples_leaf=leaf,
                                                   random_state=0)
                    model.fit(f[mask], np.isin(truth[mask], GROUND))
                    s = f1_scores(test_truth, model.predict(test_f).astype(bool))
                    print(row([train, f"({protocol})", str(depth), str(leaf),
                               f"{100 * (s['a'] - base['a']):+.2f}",
                               f"{100 * (s['b'] - base['b']):+.2f}"]))

    print("\nThe two hand rules (exact ball features), F1 (a) / (b)")
    print(row(["rule"] + list(scans)))
    print(row(["---"] * (1 + len(scans))))
    results = {name: (f1_scores(t, o), *[f1_scores(t, r) for r in hand_rules(f, o)])
               for name, (_, t, o, f) in scans.items()}
    for name, (xyz, truth, ours, f) in scans.items():
        blocks = f.copy()  # the same rules on 27-voxel blocks of 0.3 m and 0.6 m voxels
        blocks[:, NORMAL_Z_06] = voxel_block_normal_z(xyz, 0.3)
        blocks[:, NORMAL_Z_12] = voxel_block_normal_z(xyz, 0.6)
        results[name] += (f1_scores(truth, hand_rules(blocks, ours)[1]),)
    labels = ("ours", "remove", "remove + add", "remove + add on 27-voxel blocks")
    for k, label in enumerate(labels):
        print(row([label] + [f"{results[n][k]['a']:.4f} / {results[n][k]['b']:.4f}"
                             for n in scans]))

    print("\nVegetation we call ground within 3 cm of correctly found ground 0.3 m away")
    for name, (xyz, truth, ours, _) in scans.items():
        correct = np.flatnonzero(np.isin(truth, GROUND) & ours)
        tree = cKDTree(xyz[correct, :2])
        wrong = np.flatnonzero((truth == VEGETATION) & ours)
        near = tree.query_ball_point(xyz[wrong, :2], 0.3)
        close = sum(1 for i, n in zip(wrong, near)
                    if n and abs(xyz[i, 2] - np.median(xyz[correct[n], 2])) < 0.03)
        print(f"- {name}: {close} of {len(wrong)}")


if __name__ == "__main__":
    main()
