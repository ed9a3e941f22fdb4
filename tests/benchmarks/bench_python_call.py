#!/usr/bin/env python3
"""Python overhead of pcl_terrain.classify against the same call in C++ (issue 14 target: <= 10 %).

Runs bench_python_call (C++: HoughTerrainPipeline::process + the classify/1 record) before and after
the Python call on the same frame, and prints the medians of both in CPU time (the thread's own
time: on a shared machine wall time measures the neighbours):

    PYTHONPATH=build/python /usr/bin/python3 tests/benchmarks/bench_python_call.py \
        build/tests/benchmarks/bench_python_call samples/classify/ramp.pcd
"""
import json
import statistics
import subprocess
import sys
import time

import pcl_terrain


def cpp_median_us(binary, frame):
    out = subprocess.run([binary, frame, "--benchmark_format=json", "--benchmark_repetitions=5",
                          "--benchmark_report_aggregates_only=true"], capture_output=True, text=True, check=True)
    runs = json.loads(out.stdout)["benchmarks"]
    return next(r["cpu_time"] for r in runs if r["aggregate_name"] == "median")


def python_median_us(points, rounds=5, calls=400):
    medians = []
    for _ in range(rounds):
        times = []
        for _ in range(calls):
            t0 = time.thread_time()
            pcl_terrain.classify(points, sensor_height=0.5, sensor_pitch=20)
            times.append((time.thread_time() - t0) * 1e6)
        medians.append(statistics.median(times))
    return statistics.median(medians)


def main():
    binary, frame = sys.argv[1], sys.argv[2]
    points = pcl_terrain.load(frame)
    cpp_first = cpp_median_us(binary, frame)
    py = python_median_us(points)
    cpp_second = cpp_median_us(binary, frame)
    cpp = statistics.median([cpp_first, cpp_second])
    print(f"frame {frame}: {points.reshape(-1, 3).shape[0]} points")
    print(f"C++ HoughTerrainPipeline::process + record: {cpp:.1f} us CPU (runs {cpp_first:.1f}, {cpp_second:.1f})")
    print(f"Python pcl_terrain.classify:                 {py:.1f} us CPU")
    print(f"overhead: {100.0 * (py - cpp) / cpp:+.1f} %")


if __name__ == "__main__":
    main()
