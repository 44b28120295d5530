"""Speed of the BEMT solver and of the command line.

Run from the repository root with the package installed:

    python benchmarks/bench_bemt.py
    python benchmarks/bench_bemt.py --smoke   # a 10-point sweep, one run of each: that it runs

Measures (best of several repeats, after a warm-up):
1. one hover solve of the bundled default rotor, 100 stations;
2. a 1000-point climb-rate sweep, 100 stations each, solved as one array problem;
3. the same two through the Python API (helicalc.solve), with the output records;
4. `helicalc hover` from a cold shell (a new interpreter each run), wall time.
The figures go into docs/performance.md. Nothing here is asserted by a test.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np


def best_of(fn, repeats: int, number: int) -> float:
    """Best mean time of one call [s] over `repeats` runs of `number` calls."""
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - start) / number)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="a 10-point sweep and one run of each: that it runs")
    smoke = parser.parse_args().smoke
    points = 10 if smoke else 1000
    runs, hovers, sweeps = (1, 1, 1) if smoke else (7, 50, 5)  # repeats of the cold start and hover; of the sweep

    from helicalc.config import load_study
    from helicalc.resources import bundled_config
    from helicalc.theory.bemt import solve

    case = load_study(bundled_config("default"))
    hover = case.conditions()
    sweep = case.conditions(climb_rate=np.linspace(0.0, 10.0, points))
    solve(case.rotor, hover, case.options)  # warm-up
    t_hover = best_of(lambda: solve(case.rotor, hover, case.options), repeats=runs, number=hovers)
    result = solve(case.rotor, sweep, case.options)
    assert result.all_converged
    t_sweep = best_of(lambda: solve(case.rotor, sweep, case.options), repeats=sweeps, number=1)

    api = None
    try:  # the Python API (helicalc.load / helicalc.solve), with the output records
        import helicalc

        study = helicalc.load("default")
        helicalc.solve(study).rows()
        t_api_hover = best_of(lambda: helicalc.solve(study).rows(), repeats=runs, number=hovers)
        climb = np.linspace(0.0, 10.0, points).tolist()
        t_api_sweep = best_of(lambda: helicalc.solve(study, climb_rate_m_s=climb).rows(), repeats=sweeps, number=1)
        api = (t_api_hover, t_api_sweep)
    except AttributeError:  # a version without the API
        pass

    exe = shutil.which("helicalc", path=str(Path(sys.executable).parent)) or shutil.which("helicalc")
    cold = []
    if exe:
        for _ in range(runs):
            start = time.perf_counter()
            subprocess.run([exe, "hover"], check=True, stdout=subprocess.DEVNULL)
            cold.append(time.perf_counter() - start)

    print(f"hover solve, 100 stations:           {t_hover * 1e3:8.3f} ms")
    print(f"{points:>4}-point sweep, 100 stations each: {t_sweep:8.3f} s")
    if api:
        print(f"helicalc.solve hover + rows():       {api[0] * 1e3:8.3f} ms")
        print(f"helicalc.solve {points:>4} points + rows(): {api[1]:8.3f} s")
    if cold:
        print(f"helicalc hover from a cold shell:    {min(cold):8.3f} s (best of {runs}; median "
              f"{np.median(cold):.3f} s)")
    else:
        print("helicalc hover from a cold shell:    console script not found")


if __name__ == "__main__":
    main()
