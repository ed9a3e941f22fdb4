#!/usr/bin/env python3
"""pcl_terrain_classify --json over a directory of scans, spread over a Dask cluster.

    python3 samples/batch/dask_classify.py --option sensor_pitch=20 samples/classify -o results.jsonl
    python3 samples/batch/dask_classify.py --scheduler tcp://head:8786 --option sensor_height=1.73 scans/

Inputs are expanded as the tool expands them (files and directories, recursively, in name order).
Without --scheduler a dask.distributed LocalCluster is started: one worker with --workers threads
(the classifier releases the GIL, so threads run in parallel and no worker process has to start),
or --workers processes of one thread each with --processes. Files go to the workers in chunks (--chunk), each worker runs pcl_terrain.classify_file, the
lines come back in input order: the output is what pcl_terrain_classify --json prints for the same
files and options (time_ms aside), failed files included as {"file", "status": "error", "error"}
lines; the exit code is the tool's (0 all classified, 1 some failed, 2 bad options).
"""
import argparse
import os
import sys

import dask
import pcl_terrain
from dask.distributed import Client, LocalCluster


def parse_options(pairs):
    """["sensor_pitch=20", "preset=extended"] -> {"sensor_pitch": "20", "preset": "extended"}."""
    options = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        if not sep or not name:
            raise ValueError(f"--option '{pair}' is not name=value")
        options[name] = value
    return options


def classify_chunk(paths, options):
    """Runs on a worker: the tool's JSON line for each file of the chunk."""
    return [pcl_terrain.classify_file(path, **options) for path in paths]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("inputs", nargs="+", help="scan files or directories")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    parser.add_argument("--workers", type=int, default=2,
                        help="LocalCluster worker threads, or processes with --processes (default 2)")
    parser.add_argument("--processes", action="store_true",
                        help="LocalCluster of --workers processes instead of threads in one worker")
    parser.add_argument("--chunk", type=int, default=0,
                        help="files per task (default 0: the files split into 4 tasks per worker thread)")
    parser.add_argument("--option", action="append", default=[], metavar="NAME=VALUE",
                        help="a pcl_terrain_classify option, '-' as '_' (sensor_pitch=20); repeatable")
    parser.add_argument("-o", "--output", help="JSON Lines file to write (default: stdout)")
    args = parser.parse_args(argv)
    try:
        options = parse_options(args.option)
        pcl_terrain.classify_file("", **options)  # checks the options here, before any worker starts
    except ValueError as e:
        print(f"dask_classify: {e}", file=sys.stderr)
        return 2
    if args.chunk < 0 or args.workers < 1:
        print("dask_classify: --chunk must be >= 0 and --workers >= 1", file=sys.stderr)
        return 2

    files, errors = pcl_terrain.expand_inputs(args.inputs)
    lines = [pcl_terrain.failure_line(argument, reason) for argument, reason in errors]  # as the tool, first
    if not args.scheduler and args.processes:
        # Dask's nanny starts workers with MALLOC_TRIM_THRESHOLD_=65536, so glibc hands every freed
        # block above 64 KiB back to the system and the next file's buffers fault in again: measured
        # 4.0 ms against 0.45-0.66 ms to load one 25k-point PCD, the batch 4x slower than the tool.
        # The LocalCluster's workers keep glibc's default (a remote scheduler's are their owner's).
        environ = dict(dask.config.get("distributed.nanny.pre-spawn-environ", {}))
        environ.pop("MALLOC_TRIM_THRESHOLD_", None)
        dask.config.set({"distributed.nanny.pre-spawn-environ": environ})
    cluster = None
    if not args.scheduler:
        workers, threads = (args.workers, 1) if args.processes else (1, args.workers)
        cluster = LocalCluster(n_workers=workers, threads_per_worker=threads,
                               processes=args.processes, dashboard_address=None)
    with Client(args.scheduler or cluster) as client:
        # Four tasks per thread: few enough that the scheduler's per-task cost stays small (2,000
        # frames on 2 threads: 1.46-1.51x the tool's time with 25 files a task, 1.36x with 250), and
        # enough that one slow chunk does not leave the other threads idle for long.
        threads = max(1, sum(client.nthreads().values()))
        chunk = args.chunk or max(1, -(-len(files) // (4 * threads)))
        chunks = [files[i:i + chunk] for i in range(0, len(files), chunk)]
        futures = client.map(classify_chunk, chunks, options=options, pure=False)
        for chunk_lines in client.gather(futures):  # in submission order: the input order
            lines.extend(chunk_lines)
    if cluster is not None:
        cluster.close()

    text = "".join(line + "\n" for line in lines)
    if args.output:
        # Through a temporary file and a rename, as the tools write: a reader never sees half a file.
        partial = f"{args.output}.{os.getpid()}.tmp"
        with open(partial, "w", encoding="utf-8") as out:
            out.write(text)
        os.replace(partial, args.output)
    else:
        sys.stdout.write(text)
    return 1 if any('"status":"error"' in line for line in lines) else 0


if __name__ == "__main__":
    sys.exit(main())
