"""Batches of rotors: helicalc.batch.run_batch in process and in worker processes, and the
rotor commands given several rotor files, run as the installed console script.

Exit codes of a batch (helicalc/commands/common.py): the worst of its rotors', 1 bad input
before 3 not converged before 4 no solution before 6 a gate failed.
"""

from __future__ import annotations

import csv
import io
import json
import os
import time
from contextlib import closing
from functools import partial

import pytest

from helicalc.api.axial import point_run
from helicalc.batch import run_batch
from helicalc.config import ConfigError

EXIT_GATE_FAILED = 6

BROKEN = "[rotor]\nblades = 0\nradius_m = 1.0\nchord_m = 0.08\nrpm = 1500\n\n[flight]\ncollective_deg = 8.0\n"


def variants(folder, configs_dir, count=3):
    """Rotor variants of the bundled default rotor: collective, rotor speed and blade count
    changed, as a design team keeps them (one file each)."""
    text = (configs_dir / "default.toml").read_text(encoding="utf-8")
    assert "collective_deg = 8.0" in text and "blades = 3" in text
    paths = []
    for k in range(count):
        variant = text.replace("collective_deg = 8.0", f"collective_deg = {6.0 + 1.5 * k}")
        variant = variant.replace("blades = 3", f"blades = {3 + k % 3}")
        path = folder / f"variant_{k}.toml"
        path.write_text(variant, encoding="utf-8")
        paths.append(path)
    return paths


# ----------------------------------------------------------------------------- the runner

def test_worker_processes_give_the_runs_of_this_process_in_the_order_given(tmp_path, configs_dir):
    paths = variants(tmp_path, configs_dir, 4)
    broken = tmp_path / "broken.toml"
    broken.write_text(BROKEN, encoding="utf-8")
    sources = [str(paths[2]), "caradonna_tung", str(broken), str(paths[0]), str(paths[3])]
    work = partial(point_run, overrides={"rpm": 390.0})
    here = list(run_batch(work, sources, jobs=1))
    spawned = list(run_batch(work, sources, jobs=2, start_method="spawn"))
    assert [r.source for r in here] == [r.source for r in spawned] == sources
    for a, b in zip(here, spawned):
        assert a.rows == b.rows
        assert a.messages == b.messages
    assert here[2].rows == [] and isinstance(spawned[2].error, ConfigError)
    assert str(spawned[2].error) == str(here[2].error)
    assert "rotor.blades" in str(spawned[2].error)
    assert all(r.rows and r.error is None for k, r in enumerate(here) if k != 2)
    assert here[1].rows[0]["rpm"] == 390.0


def test_closing_a_batch_early_solves_no_more(tmp_path, configs_dir):
    paths = [str(p) for p in variants(tmp_path, configs_dir, 3)]
    solved_sources = []

    def work(source):
        solved_sources.append(source)
        return point_run(source)

    with closing(run_batch(work, paths, jobs=1)) as solved:
        for run in solved:
            break
    assert run.source == paths[0]
    assert solved_sources == paths[:1]


def test_a_batch_run_has_the_records_of_the_api(configs_dir):
    import helicalc

    study = helicalc.load("caradonna_tung", collective_deg=5.0)
    (run,) = run_batch(partial(point_run, overrides={"collective_deg": 5.0}), ["caradonna_tung"])
    assert run.rows == helicalc.solve(study).rows()
    assert run.keys == list(helicalc.solve(study).keys)


# ----------------------------------------------------------------------------- the command line

@pytest.fixture(scope="module")
def folder(tmp_path_factory, configs_dir):
    folder = tmp_path_factory.mktemp("batch")
    variants(folder, configs_dir, 4)
    (folder / "broken.toml").write_text(BROKEN, encoding="utf-8")
    return folder


@pytest.fixture(scope="module")
def cli(run_helicalc_many, folder):
    """The console-script runs of this module that are batches, a few at a time."""
    files = sorted(str(p) for p in folder.glob("variant_*.toml"))
    middle = files[:2] + [str(folder / "broken.toml")] + files[2:]
    jobs = {
        "json-1": (["hover", *files, "--json", "--jobs", "1"], folder),
        "json-2": (["hover", *files[::-1], "--json", "--jobs", "2"], folder),
        "csv-2": (["hover", *files, "--csv", "-", "--jobs", "2"], folder),
        "table": (["hover", *files[:2], "caradonna_tung"], folder),
        "sweep": (["sweep", *files[:2], "--vz", "0:6:3", "--csv", "-"], folder),
        "broken": (["hover", *middle, "--csv", "-", "--jobs", "2"], folder),
        "gate-fail": (["hover", *files, "--require", "figure_of_merit >= 0.72", "--csv", "-"], folder),
    }
    return run_helicalc_many(jobs), files


@pytest.fixture
def one_by_one(run_helicalc_inprocess, folder):
    """run(*args) -> CliResult: a single-rotor run through the console script's entry point
    in this process (helicalc.cli.main, which the console script runs)."""
    return lambda *args: run_helicalc_inprocess(*args, cwd=folder)


def _csv(text):
    return list(csv.reader(io.StringIO(text)))


def test_batch_records_equal_the_one_by_one_runs_bit_for_bit(cli, one_by_one):
    procs, files = cli
    batch = json.loads(procs["json-1"].stdout)
    assert procs["json-1"].returncode == 0, procs["json-1"].stderr
    assert [r["source"] for r in batch] == files
    for k, record in enumerate(batch):
        assert list(record)[0] == "source"
        one = json.loads(one_by_one("hover", files[k], "--json").stdout)
        assert {key: v for key, v in record.items() if key != "source"} == one
        assert list(record)[1:] == list(one)
    table = _csv(procs["csv-2"].stdout)
    assert table[0][0] == "source" and sum(row[0] == "source" for row in table) == 1  # one header
    for k, row in enumerate(table[1:]):
        one = _csv(one_by_one("hover", files[k], "--csv", "-").stdout)
        assert table[0][1:] == one[0]
        assert row == [files[k]] + one[1]  # the same text, cell for cell


def test_jobs_1_and_jobs_2_write_the_same_records_in_the_order_given(cli):
    procs, files = cli
    in_process, workers = json.loads(procs["json-1"].stdout), json.loads(procs["json-2"].stdout)
    assert [r["source"] for r in workers] == files[::-1]  # the order given, not the order solved
    assert workers == in_process[::-1]  # (csv-2, with workers, is checked cell by cell above)


def test_a_sweep_batch_is_the_sweeps_one_after_the_other(cli, one_by_one):
    procs, files = cli
    table = _csv(procs["sweep"].stdout)
    expected = []
    for k in range(2):
        one = _csv(one_by_one("sweep", files[k], "--vz", "0:6:3", "--csv", "-").stdout)
        assert table[0] == ["source"] + one[0]
        expected += [[files[k]] + row for row in one[1:]]
    assert table[1:] == expected


def test_the_table_groups_by_rotor(cli):
    procs, files = cli
    out = procs["table"].stdout
    assert procs["table"].returncode == 0
    assert out.startswith("hover: 3 rotor(s), 3 computed\n")
    lines = out.splitlines()
    places = [next(i for i, line in enumerate(lines) if name in line) for name in files[:2] + ["caradonna_tung"]]
    assert places == sorted(places)
    assert sum(line.startswith("├") for line in lines) == 2  # a rule between rotors


def test_a_broken_file_gets_its_line_and_no_row_the_others_are_written(cli, folder):
    procs, files = cli
    proc = procs["broken"]
    assert proc.returncode == 1
    errors = [line for line in proc.stderr.splitlines() if line.startswith("error:")]
    assert errors == [f"error: {folder / 'broken.toml'}: rotor.blades: must be >= 1 (got 0)"]
    assert [row[0] for row in _csv(proc.stdout)[1:]] == files
    assert "Traceback" not in proc.stderr


def test_fail_fast_stops_at_the_broken_file(cli, one_by_one, folder):
    _, files = cli
    middle = files[:2] + [str(folder / "broken.toml")] + files[2:]
    proc = one_by_one("hover", *middle, "--csv", "-", "--jobs", "1", "--fail-fast")
    assert proc.returncode == 1
    assert [row[0] for row in _csv(proc.stdout)[1:]] == files[:2]
    assert f"error: --fail-fast: stopped at {folder / 'broken.toml'}; 2 rotor(s) not run" in proc.stderr


def test_gates_that_pass(cli, one_by_one):
    _, files = cli
    proc = one_by_one("hover", *files, "--require", "thrust_n > 0", "--require", "figure_of_merit<=1", "--csv", "-")
    assert proc.returncode == 0, proc.stderr
    assert len(_csv(proc.stdout)) == 1 + len(files)


def test_gates_that_fail_exit_6_and_list_the_rows(cli):
    procs, files = cli
    proc = procs["gate-fail"]
    assert proc.returncode == EXIT_GATE_FAILED
    records = _csv(proc.stdout)
    merit = records[0].index("figure_of_merit")
    failing = [(row[0], float(row[merit])) for row in records[1:] if float(row[merit]) < 0.72]
    assert failing and len(failing) < len(files)  # the variants fall on both sides of the limit
    for source, value in failing:
        assert f"error: {source}: point 1: figure_of_merit = {value:.6g}, {0.72 - value:.4g} below the limit " \
               "(>= 0.72)" in proc.stderr
    assert f"error: {len(failing)} of {len(files)} rotor(s) fail a gate (figure_of_merit >= 0.72)" in proc.stderr


def test_a_gate_on_one_rotor_gives_the_batch_form(cli, one_by_one):
    _, files = cli
    proc = one_by_one("hover", files[0], "--require", "figure_of_merit >= 0.99", "--json")
    assert proc.returncode == EXIT_GATE_FAILED
    (record,) = json.loads(proc.stdout)
    assert record["source"] == files[0]


@pytest.mark.parametrize("gate, fragments", [
    ("figure_of_merit >> 0.7", ["--require", "is not a gate", "KEY OP NUMBER"]),
    ("fom >= 0.7", ["--require", "unknown key 'fom'", "allowed: collective_deg", "figure_of_merit"]),
    ("__import__('os').system('touch pwned')", ["--require", "cannot read", "KEY OP NUMBER"]),
])
def test_gates_that_are_not_gates_are_usage_errors(cli, one_by_one, folder, gate, fragments):
    _, files = cli
    proc = one_by_one("hover", *files, "--require", gate)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and proc.stdout == ""
    for fragment in fragments:
        assert fragment in lines[0]
    assert not (folder / "pwned").exists()


def test_check_fail_on_warning(cli, one_by_one):
    _, files = cli
    failing = one_by_one("check", "default", "caradonna_tung", "--fail-on", "warning", "--csv", "-")
    advice = one_by_one("check", "default", "caradonna_tung", "--csv", "-")
    assert advice.returncode == 0
    assert failing.returncode == EXIT_GATE_FAILED
    assert failing.stdout == advice.stdout
    rows = _csv(failing.stdout)
    assert rows[0][:2] == ["source", "key"] and "reference" in rows[0]
    outside = [r for r in rows[1:] if r[rows[0].index("status")] == "OUTSIDE"]
    assert outside and {r[0] for r in outside} == {"caradonna_tung"}
    assert sum(line.startswith("error: caradonna_tung: design check:") for line in failing.stderr.splitlines()) \
        == len(outside)
    assert "(design table)" in failing.stderr


def test_a_trim_batch_has_the_worst_code(cli, one_by_one):
    _, files = cli
    proc = one_by_one("trim", files[0], "caradonna_tung", "--weight-kg", "1200", "--json")
    assert proc.returncode == 4  # the model rotor cannot lift 1200 kg
    statuses = {r["source"]: r["status"] for r in json.loads(proc.stdout)}
    assert statuses == {files[0]: "trimmed", "caradonna_tung": "beyond stall"}


def test_spanwise_shows_one_rotor(cli, one_by_one):
    _, files = cli
    proc = one_by_one("hover", *files[:2], "--spanwise")
    assert proc.returncode == 2
    assert "--spanwise" in proc.stderr


def test_the_ci_examples_gates_pass_on_the_example_rotors(one_by_one, repo_root):
    """The workflow files of examples/ci run one command on the example rotors; it passes."""
    import re
    import shlex

    example = repo_root / "examples" / "ci"
    commands = []
    for workflow in ("github-actions.yml", "gitlab-ci.yml"):
        text = (example / workflow).read_text(encoding="utf-8")
        assert "python3 -m venv .venv && . .venv/bin/activate && pip install ." in text  # the README's install
        command = re.search(r"helicalc hover .*?--csv helicalc-hover\.csv", text, re.S).group(0)
        commands.append(shlex.split(command.replace("\\\n", " ")))
    assert commands[0] == commands[1]
    args = commands[0][1:]
    rotors = sorted(str(p) for p in (example / "rotors").glob("*.toml"))
    assert len(rotors) >= 3
    glob = args.index("examples/ci/rotors/*.toml")
    args = [a for a in args[:glob] + rotors + args[glob + 1:] if not a.startswith("helicalc-")]
    args = [a for k, a in enumerate(args) if a not in ("--junit", "--markdown", "--csv")]
    proc = one_by_one(*args, "--csv", "-")
    assert proc.returncode == 0, proc.stderr
    assert [row[0] for row in _csv(proc.stdout)[1:]] == rotors


def test_a_long_batch_to_a_csv_file_prints_a_summary(cli, one_by_one, tmp_path):
    _, files = cli
    target = tmp_path / "out.csv"
    proc = one_by_one("sweep", *files[:2], "--vz", "0:30", "--csv", target)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines()[1] == f"62 records; written to {target}"
    rows = _csv(target.read_text(encoding="utf-8"))
    assert len(rows) == 63 and rows[0][0] == "source" and [r[0] for r in rows[1:]] == [files[0]] * 31 + [files[1]] * 31


# ----------------------------------------------------------------------------- issue 22: workers end with their parent

def _children(pid: int) -> list[int]:
    """The child processes of pid (Linux /proc)."""
    try:
        with open(f"/proc/{pid}/task/{pid}/children", encoding="ascii") as f:
            return [int(x) for x in f.read().split()]
    except OSError:
        return []


def _running(pid: int) -> bool:
    """pid exists and is not a zombie waiting to be reaped."""
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _gone(pids, timeout: float = 3.0) -> bool:
    deadline = time.monotonic() + timeout
    while any(_running(p) for p in pids):
        if time.monotonic() > deadline:
            return False
        time.sleep(0.02)
    return True


@pytest.mark.skipif(not os.path.exists("/proc/self/task"), reason="reads the workers' pids from /proc (Linux)")
@pytest.mark.parametrize("signame", ["SIGTERM", "SIGINT"])
def test_a_signal_to_a_batch_ends_its_workers(helicalc_exe, cli_env, tmp_path, configs_dir, signame):
    """Real signals to the parent of a --jobs 2 batch, in a loop (at most 10 trials or 6 s):
    both workers end with it, no temporary file is left, the parent ends with the signal's
    status. a1e610f's parent died on SIGTERM and left both workers solving (3 of 3 trials)."""
    import signal
    import subprocess

    paths = variants(tmp_path, configs_dir, 2)
    signum = getattr(signal, signame)
    started, trials = time.monotonic(), 0
    while trials < 10 and time.monotonic() - started < 6:
        trials += 1
        proc = subprocess.Popen([helicalc_exe, "sweep", *map(str, paths), "--jobs", "2", "--vz", "0:10:0.001",
                                 "--stations", "20", "--csv", "out.csv"], cwd=tmp_path, env=cli_env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        try:
            deadline = time.monotonic() + 30
            while len(_children(proc.pid)) < 2:
                assert proc.poll() is None and time.monotonic() < deadline, "the workers did not start"
                time.sleep(0.01)
            workers = _children(proc.pid)
            time.sleep(0.05 * trials)  # a few moments into the solve
            proc.send_signal(signum)
            _, err = proc.communicate(timeout=30)
            assert proc.returncode == 128 + signum, err
            assert b"Traceback" not in err
            assert _gone(workers), f"workers {workers} outlived their parent"
            assert {p.name for p in tmp_path.iterdir()} == {p.name for p in paths}
        finally:
            if proc.poll() is None:
                proc.kill()
            for pid in _children(proc.pid):
                os.kill(pid, signal.SIGKILL)
    assert trials >= 3


def _slow_run(seconds: float, source):
    """A work function that takes its time (a rotor that is slow to solve)."""
    from helicalc.batch import RotorRun

    time.sleep(seconds if source != "first" else 0.0)
    return RotorRun(str(source))


@pytest.mark.skipif(not hasattr(os, "fork"), reason="forked workers run this module's work function")
@pytest.mark.parametrize("leave", ["exception", "close"])
def test_leaving_a_batch_early_ends_its_workers_at_once(leave):
    """A broken pipe (PipeClosed) or Ctrl-C raised in the loop over a batch, or the loop left
    (--fail-fast): the workers are ended, not waited for (a1e610f waited for each to finish
    its rotor)."""
    import multiprocessing

    from helicalc.output.files import PipeClosed

    batch = run_batch(partial(_slow_run, 60.0), ["first", "slow", "slower"], jobs=2, start_method="fork")
    assert next(batch).source == "first"
    workers = [p.pid for p in multiprocessing.active_children()]
    assert len(workers) == 2
    started = time.monotonic()
    if leave == "exception":
        with pytest.raises(PipeClosed):
            batch.throw(PipeClosed("stdout"))
    else:
        batch.close()
    assert time.monotonic() - started < 10
    assert _gone(workers)
