#!/usr/bin/env python3
"""Issue 28's speed targets, each against its baseline, from one run on this machine.

    scripts/bench_compare.py [--build build] [--repetitions 3] [--only classify,ground,...]

Runs the Google Benchmarks (tests/benchmarks, built with the project) and times whole tool runs,
then prints one line per target: the figure, its baseline in the same run, the ratio, the target
and whether it is met. Benchmarks and single-file runs are pinned to one core (--cpu, taskset):
on the 2-vCPU VM of 2026-12-25 the two cores differed by 25 % (BM_Classify45 82 vs 104 us), so
say which core a figure came from.
Times are CPU time (the process's own), medians over the repetitions; run it on an idle machine
and say so next to any figure you quote (docs/PERFORMANCE.md).
"""
import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "data")
ROWS = []


def row(target, value, unit, baseline=None, ratio=None, goal="", met=None):
    ROWS.append((target, value, unit, baseline, ratio, goal, met))
    mark = {True: "met", False: "MISSED", None: "-"}[met]
    base = "" if baseline is None else f"  baseline {baseline}"
    rat = "" if ratio is None else f"  ratio {ratio:.2f}x"
    print(f"{target:<58} {value:>10.3f} {unit:<3}{base}{rat}  target {goal}: {mark}", flush=True)


CPU = "0"


def pin():
    return ["taskset", "-c", CPU] if shutil.which("taskset") and CPU != "none" else []


def benchmark(build, name, pattern, repetitions):
    """Median CPU time [ms] per benchmark name matching pattern."""
    exe = os.path.join(build, "tests", "benchmarks", name)
    if not os.path.exists(exe):
        print(f"{name}: not built ({exe})", file=sys.stderr)
        return {}
    out = subprocess.run(pin() + [exe, f"--benchmark_filter={pattern}", "--benchmark_format=json",
                                  f"--benchmark_repetitions={repetitions}",
                                  "--benchmark_report_aggregates_only=true"],
                         capture_output=True, text=True, env=dict(os.environ, PCL_TERRAIN_SOURCE_DIR=ROOT),
                         check=True)
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
    result = {}
    for b in json.loads(out.stdout)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            result[b["run_name"]] = b["cpu_time"] * scale[b["time_unit"]]
    return result


def process_cpu_ms(cmd, runs=5):
    """Median CPU time [ms] of a whole process (its start-up included)."""
    times = []
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        times.append(1e3 * (after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime))
    return statistics.median(times)


def tool(build, name):
    for sub in (name, name.replace("_tool", "")):
        path = os.path.join(build, "apps", sub, name)
        if os.path.exists(path):
            return path
    return os.path.join(build, "apps", name, name)


def classify(build, reps):
    b = benchmark(build, "bench_hough_voting", "BM_Classify(45|9)/|BM_RansacPlane", reps)
    for scene, goal in ((0, 10.0), (1, 30.0)):
        ours, ransac = b.get(f"BM_Classify45/scene:{scene}"), b.get(f"BM_RansacPlane/scene:{scene}")
        if ours and ransac:
            row(f"classify 45 deg, {'floor' if scene == 0 else 'clutter'} frame [vs PCL RANSAC]", ours,
                "ms", f"{ransac:.3f} ms", ransac / ours, f">= {goal:.0f}x", ransac / ours >= goal)
    for scene in (0, 1):
        ours = b.get(f"BM_Classify9/scene:{scene}")
        if ours:
            row(f"classify 9 deg, scene {scene}", ours, "ms", goal="<= 0.2 ms", met=ours <= 0.2)


def ground(build, reps):
    b = benchmark(build, "bench_ground", "BM_HoughGroundSegmentation", reps)
    warm, first = b.get("BM_HoughGroundSegmentation"), b.get("BM_HoughGroundSegmentationFirstScan")
    if warm:
        row("ground, warm scan (124k-point KITTI scan)", warm, "ms", goal="<= 3.5 ms", met=warm <= 3.5)
    if warm and first:
        row("ground, new instance + first scan [vs warm]", first, "ms", f"{warm:.3f} ms", first / warm,
            "<= 2x", first / warm <= 2.0)
    print("  (Patchwork++ is built outside the repository: ../shared/reference/lidar-ground.md)")


def texton(build, reps):
    b = benchmark(build, "bench_texton", "^imageToHistogram/|^defaultImageToFeature", reps)
    for name, goal in (("imageToHistogram/0", 20.0), ("defaultImageToFeature", 30.0)):
        if name in b:
            row(f"texton {name} (500 x 500 photo)", b[name], "ms", goal=f"<= {goal:.0f} ms",
                met=b[name] <= goal)


def stepfield(build, reps):
    frames = sorted(os.path.join(ROOT, "samples", "map", f) for f in os.listdir(os.path.join(ROOT, "samples", "map"))
                    if f.endswith(".pcd"))
    mount = ["--sensor-height", "0.75", "--sensor-pitch", "40", "--json", "--threads", "1"]
    for name, goal in (("pcl_terrain_stepfield", 5.0), ("pcl_terrain_map", 6.0)):
        exe = tool(build, name)
        times = []
        for _ in range(reps):
            out = subprocess.run(pin() + [exe] + mount + frames, capture_output=True, text=True)
            for line in out.stdout.splitlines():
                record = json.loads(line)
                if "time_ms" in record:
                    times.append(record["time_ms"])
        if times:
            t = statistics.median(times)
            row(f"{name} frame time_ms (samples/map, median)", t, "ms", goal=f"<= {goal:.0f} ms", met=t <= goal)


def startup(build, reps):
    for name in ("pcl_terrain_classify", "pcl_terrain_ground", "pcl_terrain_stepfield", "pcl_terrain_map",
                 "pcl_terrain_simulate", "pcl_terrain_eval", "pcl_terrain_texton", "pcl_terrain_render"):
        exe = tool(build, name)
        if os.path.exists(exe):
            t = process_cpu_ms([exe, "--version"], runs=max(reps, 5))
            row(f"{name} --version, whole process CPU", t, "ms", goal="<= 20 ms", met=t <= 20.0)


def isprs(build, reps):
    folder = os.path.join(SHARED, "pointclouds", "isprs_filtertest_pcd")
    if not os.path.isdir(folder):
        print("  (ISPRS samples not found beside the checkout: skipped)")
        return
    exe = tool(build, "pcl_terrain_ground")
    worst, worst_split = 0.0, 0.0
    with tempfile.TemporaryDirectory() as out:
        for f in sorted(os.listdir(folder)):
            if f.endswith("-utm.pcd"):
                cmd = pin() + [exe, "--preset", "survey", "--json", "-q", os.path.join(folder, f)]
                worst = max(worst, process_cpu_ms(cmd, runs=max(reps, 5)))
                # With the outputs issue 31 counts: the ground and non-ground clouds written.
                worst_split = max(worst_split, process_cpu_ms(cmd + ["--split", out], runs=max(reps, 5)))
    row("ground --preset survey, one ISPRS sample end to end (worst)", worst, "ms", goal="<= 50 ms",
        met=worst <= 50.0)
    row("  the same with --split DIR (worst)", worst_split, "ms", goal="<= 50 ms", met=worst_split <= 50.0)


def batch(build, reps):
    exe = tool(build, "pcl_terrain_classify")
    folder = os.path.join(tempfile.gettempdir(), "pcl_terrain_tof6800")
    samples = sorted(f for f in os.listdir(os.path.join(ROOT, "samples", "classify")) if f.endswith(".pcd"))
    if len([f for f in os.listdir(folder)] if os.path.isdir(folder) else []) != 6800:
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        for k in range(6800):  # copies: a file reached through several links is taken once
            src = samples[k % len(samples)]
            shutil.copyfile(os.path.join(ROOT, "samples", "classify", src), os.path.join(folder, f"{k:04d}_{src}"))
    args = ["--sensor-pitch", "20", "--json", "-q", folder]
    outputs = {}
    for threads in ("1", "2"):
        start = time.monotonic()
        outputs[threads] = subprocess.run([exe, "--threads", threads] + args, capture_output=True, text=True).stdout
        wall = time.monotonic() - start
        if threads == "2":
            row("classify 6,800 ToF frames, --threads 2, I/O included (wall)", wall, "s", goal="<= 5 s",
                met=wall <= 5.0)

    def strip(text):  # time_ms differs from run to run; every other field must not
        return [{k: v for k, v in json.loads(l).items() if k not in ("time_ms", "wall_ms")} for l in text.splitlines()]

    same = strip(outputs["1"]) == strip(outputs["2"])
    print(f"  results with --threads 2 identical to --threads 1: {same}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"), help="the build folder")
    parser.add_argument("--repetitions", type=int, default=3, help="benchmark repetitions (medians)")
    parser.add_argument("--cpu", default="0", help="core to pin to (taskset -c), or none")
    parser.add_argument("--only", default="classify,ground,texton,stepfield,startup,isprs,batch",
                        help="comma-separated parts to run")
    args = parser.parse_args()
    global CPU
    CPU = args.cpu
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, load average "
          f"{os.getloadavg()[0]:.2f}, {os.cpu_count()} cores, pinned to {CPU}, build {args.build}")
    for part in args.only.split(","):
        globals()[part](args.build, args.repetitions)
    missed = [r for r in ROWS if r[6] is False]
    print(f"# {len(ROWS) - len(missed)} of {len(ROWS)} figures meet their targets")


if __name__ == "__main__":
    main()
