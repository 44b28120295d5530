"""Batch runs against one call per rotor file: 1, 10 and 100 rotor files, side by side.

For each count, N variants of the bundled default rotor (collective and rotor speed
changed) are written to a temporary folder, then timed (wall clock, median of --rounds
interleaved rounds):

- one by one: `helicalc hover FILE --csv -` once per file, one after the other (a shell
  loop's cost: a cold start per file);
- batch: `helicalc hover FILE... --csv -` (the default --jobs: the machine's cores; for one
  file this is the one-rotor run itself);
- batch --jobs 1: the same in one process.

The same for `helicalc trim FILE --weight-kg 1000:2000:100` (11 trims a file, each a
few dozen BEMT solves: work enough per file for the worker processes to pay), at 1 and
10 files by default.

Each batch's CSV is checked against the one-by-one rows (the same text after the source
cell). Run it with the package installed:
`python benchmarks/bench_batch.py` (helicalc next to the interpreter, or on PATH; --smoke:
one file, one round).
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def helicalc() -> str:
    exe = shutil.which("helicalc", path=os.path.dirname(sys.executable)) or shutil.which("helicalc")
    if exe is None:
        sys.exit("bench_batch: the helicalc console script is not installed (pip install .)")
    return exe


def write_variants(folder: Path, count: int) -> list[str]:
    text = (ROOT / "configs" / "default.toml").read_text(encoding="utf-8")
    paths = []
    for k in range(count):
        variant = text.replace("collective_deg = 8.0", f"collective_deg = {6.0 + 0.06 * k:.2f}")
        path = folder / f"variant_{k:03d}.toml"
        path.write_text(variant, encoding="utf-8")
        paths.append(str(path))
    return paths


def run(args: list[str]) -> str:
    proc = subprocess.run(args, capture_output=True, text=True, check=False)
    if proc.returncode not in (0,):
        sys.exit(f"bench_batch: {' '.join(args[:3])} ... exit {proc.returncode}: {proc.stderr.strip()[:300]}")
    return proc.stdout


def one_by_one(exe: str, command: list[str], files: list[str]) -> tuple[float, list[str]]:
    start = time.perf_counter()
    rows = []
    for f in files:
        rows += run([exe, command[0], f, *command[1:], "--csv", "-"]).splitlines()[1:]
    return time.perf_counter() - start, rows


def batch(exe: str, command: list[str], files: list[str], jobs: list[str]) -> tuple[float, list[str]]:
    start = time.perf_counter()
    header, *lines = run([exe, command[0], *files, *command[1:], "--csv", "-", *jobs]).splitlines()
    elapsed = time.perf_counter() - start
    if header.startswith("source,"):  # the batch form (one file without batch options: the one-rotor form)
        lines = [line.split(",", 1)[1] for line in lines]
    return elapsed, lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--counts", default="1,10,100", help="numbers of rotor files (default 1,10,100)")
    parser.add_argument("--trim-counts", default="1,10", help="numbers of rotor files for trim (default 1,10)")
    parser.add_argument("--rounds", type=int, default=3, help="interleaved rounds, the median is shown")
    parser.add_argument("--smoke", action="store_true",
                        help="one file, one round (--counts 1 --trim-counts 1 --rounds 1): that it runs")
    options = parser.parse_args()
    if options.smoke:
        options.counts, options.trim_counts, options.rounds = "1", "1", 1
    exe = helicalc()
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    print(f"N rotor files (variants of the bundled default rotor); {cores} cores; "
          f"wall time, median of {options.rounds} interleaved rounds [s]")
    with tempfile.TemporaryDirectory(prefix="bench_batch.") as tmp:
        for command, counts in ((["hover"], options.counts),
                                (["trim", "--weight-kg", "1000:2000:100"], options.trim_counts)):
            print(f"helicalc {' '.join(command)}:")
            print(f"{'files':>6} {'one by one':>11} {'batch':>8} {'--jobs 1':>9} {'one by one / batch':>19} "
                  f"{'batch / one file':>17}")
            for count in [int(c) for c in counts.split(",")]:
                folder = Path(tmp) / f"{command[0]}-{count}"
                folder.mkdir()
                files = write_variants(folder, count)
                times = {"one": [], "batch": [], "jobs1": []}
                for _ in range(options.rounds):
                    t, expected = one_by_one(exe, command, files)
                    times["one"].append(t)
                    for name, jobs in (("batch", []), ("jobs1", ["--jobs", "1"])):
                        t, rows = batch(exe, command, files, jobs)
                        if rows != expected:
                            sys.exit(f"bench_batch: the {name} rows of {count} files differ from the one-by-one "
                                     "rows")
                        times[name].append(t)
                one, many, single = (statistics.median(times[k]) for k in ("one", "batch", "jobs1"))
                print(f"{count:>6} {one:>11.2f} {many:>8.2f} {single:>9.2f} {one / many:>18.1f}x "
                      f"{many / (one / count):>16.1f}x")


if __name__ == "__main__":
    main()
