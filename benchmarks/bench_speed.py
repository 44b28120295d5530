"""helicalc's speed side by side with the peer BEMT code dynbem, in one interleaved run.

Run from the repository root in an environment with helicalc installed and, for the
peer columns, dynbem (the `peer` extra):

    python3 -m venv /tmp/peer && /tmp/peer/bin/pip install '.[peer]'   # not editable: see below
    /tmp/peer/bin/python benchmarks/bench_speed.py            # about 5 minutes
    /tmp/peer/bin/python benchmarks/bench_speed.py --quick    # no 10^6-point sweep, fewer rounds
    python benchmarks/bench_speed.py --smoke                  # every part at its smallest: that it runs
    python benchmarks/bench_speed.py --cold /tmp/a/bin/helicalc /tmp/b/bin/helicalc   # two versions' starts

Both codes get the Caradonna-Tung rotor (2 blades, R = 1.143 m, root cutout 0.19 m,
chord 0.1905 m, untwisted, 1250 rpm), 100 stations, the same linear section
(C_L = 6.07 alpha up to 1.2, C_D = 0.0081), no compressibility, Prandtl tip loss,
sea level; helicalc with its defaults otherwise (swirl on). dynbem is its
quasi-static BEM, called once per operating point (it has no array interface).

Printed: per-point time of a 1000-point climb sweep (0 to 10 m/s) and of one
hover solve, each the median of interleaved rounds with the ratio computed per
round; the wall time and peak resident memory of `helicalc sweep --csv FILE`
at 10^5 (and 10^6) points; the cold start of `helicalc hover` against
`python -c "import numpy"` and against importing the four runtime dependencies
alone (medians of interleaved runs; an editable install compiles helicalc's
modules on every start when bytecode is not written, so install it normally); how the in-process
cost grows with points and stations. Nothing here is asserted by a test: the
figures go into docs/performance.md.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

BLADES, RADIUS, CUTOUT, CHORD, RPM = 2, 1.143, 0.19, 0.1905, 1250.0
SLOPE, CL_MAX, CD0 = 6.07, 1.2, 0.0081
COLLECTIVE_DEG = 8.0
STATIONS = 100
RHO = 1.225


def helicalc_case(stations=STATIONS):
    from helicalc.airfoil.polar import LinearPolar
    from helicalc.atmosphere import isa
    from helicalc.results import OperatingConditions
    from helicalc.rotor import Rotor
    from helicalc.theory.bemt import BemtOptions, solve

    rotor = Rotor.linear(BLADES, RADIUS, CUTOUT, CHORD, 0.0, LinearPolar(lift_slope=SLOPE, cl_max=CL_MAX, cd0=CD0))
    options = BemtOptions(stations=stations)
    atm = isa(0.0)
    omega = RPM * math.pi / 30.0

    def conditions(climb_rates):
        return OperatingConditions.broadcast(math.radians(COLLECTIVE_DEG), climb_rates, omega, atm.density,
                                             atm.speed_of_sound)

    return rotor, options, conditions, solve


def dynbem_case():
    try:
        import dynbem
        from dynbem.rotor_definition import BladeGeometry, LinearPolarParameters, RotorDefinition
    except ImportError:
        return None
    blade = BladeGeometry(n_blades=BLADES, radius_m=RADIUS, root_cutout_m=CUTOUT, chord_m=CHORD, twist_deg=0.0,
                          n_elements=STATIONS, tip_loss=True)
    airfoil = LinearPolarParameters(CL0=0.0, CL_alpha_per_rad=SLOPE, CD0=CD0,
                                    alpha_stall_deg=math.degrees(CL_MAX / SLOPE))
    model = dynbem.create_aero(RotorDefinition(blade=blade, airfoil=airfoil), "quasi_static")
    state = model.initial_rotor_state()
    omega = RPM * math.pi / 30.0

    def point(climb_rate):
        inputs = dynbem.RotorInputs(collective_rad=math.radians(COLLECTIVE_DEG), tilt_lon=0.0, tilt_lat=0.0,
                                    R_hub=np.eye(3), v_hub_world=np.array([0.0, 0.0, -climb_rate]),
                                    wind_world=np.zeros(3), omega_rad_s=omega, rho_kg_m3=RHO)
        result, _ = model.compute_forces(inputs, state)
        return -result.F_world[2]  # thrust [N] (dynbem's z points down)

    return point


def timed(fn, number=1) -> float:
    """Mean time of one call [s] over number calls (CPU time of this process)."""
    start = time.process_time()
    for _ in range(number):
        fn()
    return (time.process_time() - start) / number


def in_process(rounds: int, points: int = 1000) -> dict:
    rotor, options, conditions, solve = helicalc_case()
    peer = dynbem_case()
    climb = np.linspace(0.0, 10.0, points)
    sweep, hover = conditions(climb), conditions(0.0)
    solve(rotor, sweep, options), solve(rotor, hover, options)  # warm-up
    if peer is not None:
        peer(0.0)
    ours_sweep, ours_hover, peer_sweep, peer_hover, ratio_sweep, ratio_hover = [], [], [], [], [], []
    for _ in range(rounds):
        s = timed(lambda: solve(rotor, sweep, options)) / climb.size
        h = timed(lambda: solve(rotor, hover, options), number=50)
        ours_sweep.append(s)
        ours_hover.append(h)
        if peer is not None:
            ps = timed(lambda: [peer(v) for v in climb]) / climb.size
            ph = timed(lambda: peer(0.0), number=200)
            peer_sweep.append(ps)
            peer_hover.append(ph)
            ratio_sweep.append(ps / s)
            ratio_hover.append(ph / h)
    check = solve(rotor, hover, options).performance.thrust[0]
    return {
        "sweep": statistics.median(ours_sweep), "hover": statistics.median(ours_hover),
        "peer_sweep": statistics.median(peer_sweep) if peer_sweep else None,
        "peer_hover": statistics.median(peer_hover) if peer_hover else None,
        "ratio_sweep": statistics.median(ratio_sweep) if ratio_sweep else None,
        "ratio_hover": statistics.median(ratio_hover) if ratio_hover else None,
        "thrust": check, "peer_thrust": peer(0.0) if peer is not None else None,
    }


def cli_sweep(exe: str, points: int) -> tuple[float, float, int]:
    """Wall time [s] and peak resident memory [MB] of `helicalc sweep --csv FILE` with that
    many climb rates; the rows written."""
    step = 10.0 / (points - 1)
    with tempfile.TemporaryDirectory() as folder:
        target = Path(folder) / "sweep.csv"
        code = ("import resource, subprocess, sys, time; t = time.perf_counter(); "
                "p = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL); "
                "print(time.perf_counter() - t, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, p.returncode)")
        out = subprocess.run([sys.executable, "-c", code, exe, "sweep", "caradonna_tung", "--vz", f"0:10:{step!r}",
                              "--csv", str(target)], capture_output=True, text=True, check=True).stdout.split()
        with open(target, "rb") as handle:
            rows = sum(1 for _ in handle) - 1
    return float(out[0]), float(out[1]) / 1024.0, rows


DEPENDENCIES_IMPORT = "import numpy, typer, rich.console, rich.table; from pydantic import BaseModel, Field"


def cold_start(exes: list[str], runs: int) -> tuple[list[float], float, float]:
    """Medians [s] of `helicalc hover` for each executable, of `python -c "import numpy"` and
    of the import of the four runtime dependencies a table-printing command needs
    (DEPENDENCIES_IMPORT: the floor of any such start), all interleaved."""
    ours, numpy_import, dependencies = [[] for _ in exes], [], []
    commands = [(t, [exe, "hover"]) for t, exe in zip(ours, exes)] + [
        (numpy_import, [sys.executable, "-c", "import numpy"]), (dependencies, [sys.executable, "-c", DEPENDENCIES_IMPORT])]
    for _ in range(runs):
        for times, command in commands:
            start = time.perf_counter()
            subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True,
                           cwd=tempfile.gettempdir())
            times.append(time.perf_counter() - start)
    return [statistics.median(t) for t in ours], statistics.median(numpy_import), statistics.median(dependencies)


def print_cold_start(exes: list[str], runs: int) -> None:
    medians, numpy_import, dependencies = cold_start(exes, runs)
    for exe, ours in zip(exes, medians):
        print(f"  cold `{exe if len(exes) > 1 else 'helicalc'} hover` {ours:.3f} s: {ours / numpy_import:.2f}x "
              f"`python -c 'import numpy'` ({numpy_import:.3f} s; medians of {runs}, interleaved)")
    print(f"  importing numpy, typer, rich and pydantic alone {dependencies:.3f} s: {dependencies / numpy_import:.2f}x")


OWN_START = (DEPENDENCIES_IMPORT + "\nimport contextlib, io, sys, time\nstart = time.perf_counter()\n"
             "import helicalc.cli\nsys.argv = ['helicalc', 'hover']\n"
             "with contextlib.redirect_stdout(io.StringIO()):\n"
             "    try:\n        helicalc.cli.main()\n    except SystemExit:\n        pass\n"
             "print(time.perf_counter() - start)")


def own_start(runs: int) -> float:
    """Median [s] of helicalc's own share of a cold `helicalc hover`: importing helicalc.cli
    and running the command in a process that has already imported the four dependencies (run
    outside the repository, whose helicalc/ folder would shadow the installed package)."""
    return statistics.median(
        float(subprocess.run([sys.executable, "-c", OWN_START], capture_output=True, text=True, check=True,
                             cwd=tempfile.gettempdir()).stdout)
        for _ in range(runs))


def growth(points_list, stations_list) -> list[tuple[int, int, float]]:
    """(points, stations, seconds) of one in-process totals-only solve of a climb sweep."""
    out = []
    for stations in stations_list:
        rotor, options, conditions, solve = helicalc_case(stations)
        for points in points_list:
            cond = conditions(np.linspace(0.0, 10.0, points))
            solve(rotor, conditions(np.array([0.0])), options)
            out.append((points, stations, timed(lambda: solve(rotor, cond, options, spanwise=False))))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="no 10^6-point sweep, fewer rounds")
    parser.add_argument("--smoke", action="store_true",
                        help="one round, 10-point sweeps, a 1000-point CLI sweep, one cold start: that it runs")
    parser.add_argument("--cold", nargs="+", metavar="EXE",
                        help="only the cold start of these helicalc executables (versions in their own venvs), interleaved")
    args = parser.parse_args()
    if args.cold:
        print_cold_start(args.cold, 21)
        return
    rounds = 1 if args.smoke else 3 if args.quick else 7
    starts = 1 if args.smoke else 7 if args.quick else 15
    points = 10 if args.smoke else 1000
    exe = shutil.which("helicalc", path=str(Path(sys.executable).parent)) or shutil.which("helicalc")

    r = in_process(rounds, points)
    print(f"in process, Caradonna-Tung rotor, {STATIONS} stations, linear section (median of {rounds} "
          "interleaved rounds):")
    print(f"  {points}-point climb sweep, per point: helicalc {r['sweep'] * 1e3:.4f} ms", end="")
    if r["peer_sweep"]:
        print(f", dynbem {r['peer_sweep'] * 1e3:.4f} ms: helicalc {r['ratio_sweep']:.2f}x faster")
    else:
        print(" (dynbem not installed)")
    print(f"  hover solve: helicalc {r['hover'] * 1e3:.3f} ms", end="")
    if r["peer_hover"]:
        print(f", dynbem {r['peer_hover'] * 1e3:.3f} ms (dynbem/helicalc {r['ratio_hover']:.2f})")
        print(f"  hover thrust: helicalc {r['thrust']:.2f} N, dynbem {r['peer_thrust']:.2f} N "
              "(helicalc with swirl, dynbem without)")
    else:
        print()
    if exe:
        sizes = (1000,) if args.smoke else (10**5,) + (() if args.quick else (10**6,))
        for size in sizes:
            wall, rss, rows = cli_sweep(exe, size)
            print(f"  helicalc sweep --csv FILE, {size} points: {wall:.1f} s wall "
                  f"({wall / size * 1e3:.3f} ms per point), peak resident {rss:.0f} MB, {rows} rows")
        print_cold_start([exe], starts)
        print(f"  helicalc's own share of that start (import and run after the four): "
              f"{own_start(starts) * 1e3:.1f} ms (median)")
    print("in-process totals-only solve [s] by points (rows) and stations (columns):")
    points_list = (1, 10) if args.smoke else (1, 10, 100, 1000, 10**4, 10**5)
    stations_list = (20,) if args.smoke else (20, 100, 400)
    table = growth(points_list, stations_list)
    print("  points " + "".join(f"{s:>12d}" for s in stations_list))
    for p in points_list:
        print(f"  {p:>6d} " + "".join(f"{t:12.4g}" for (pp, s, t) in table if pp == p))


if __name__ == "__main__":
    os.environ.setdefault("PYTHONHASHSEED", "0")
    main()
