"""Long sweeps solved and written block by block: the same records as one solve, the same
text as the whole-output writers, a summary instead of a huge table, no stale files."""

from __future__ import annotations

import csv
import io
import json
import os
import signal
import subprocess
import time

import numpy as np
import pytest

import helicalc
from helicalc.api.result import flow_warnings
from helicalc.output.emit import CsvWriter, JsonListWriter, to_csv, to_json
from helicalc.output.files import open_output
from helicalc.theory.bemt import solve, solve_blocks


@pytest.fixture(scope="module")
def study():
    return helicalc.load("caradonna_tung", stations=30)


GRID = {"collective_deg": [6.0, 8.0], "climb_rate_m_s": np.linspace(-4.0, 6.0, 151).tolist()}


def test_blocks_give_the_records_of_one_solve(study):
    whole = helicalc.solve(study, **GRID)
    blocks = list(helicalc.solve_blocks(study, block_points=97, **GRID))
    assert [len(b) for b in blocks] == [97, 97, 97, 11]  # 2 x 151 points
    assert [r for b in blocks for r in b.rows()] == whole.rows()
    totals = helicalc.solve(study, spanwise=False, **GRID)
    assert totals.solution.spanwise is None
    assert totals.rows() == whole.rows()
    assert totals.warnings() == whole.warnings()


def test_kernel_blocks_match_one_solve(study):
    cond = study.conditions(climb_rate=np.linspace(-10.0, 10.0, 200))
    whole = solve(study.rotor, cond, study.options)
    parts = list(solve_blocks(study.rotor, cond, study.options, block_points=33))
    thrust = np.concatenate([p.performance.thrust for p in parts])
    assert np.array_equal(thrust, whole.performance.thrust, equal_nan=True)
    assert np.array_equal(np.concatenate([p.mach_max for p in parts]), whole.mach_max, equal_nan=True)


def test_columns_are_the_records(study):
    result = helicalc.solve(study, **GRID)
    columns = result.columns(5, 9)
    assert list(columns) == list(result.keys)
    assert [dict(zip(columns, v)) for v in zip(*columns.values())] == result.rows()[5:9]


def test_streamed_csv_and_json_are_the_whole_texts(study):
    rows = helicalc.solve(study, **GRID).rows()
    keys = list(rows[0])
    buffer = io.StringIO()
    writer = CsvWriter(buffer, keys)
    for block in helicalc.solve_blocks(study, block_points=50, **GRID):
        writer.write_columns(block.columns())
    assert buffer.getvalue() == to_csv(rows, keys)
    buffer = io.StringIO()
    stream = JsonListWriter(buffer)
    stream.write(rows[:3])
    stream.write(rows[3:])
    stream.close()
    assert buffer.getvalue() == to_json(rows)
    empty = io.StringIO()
    JsonListWriter(empty).close()
    assert json.loads(empty.getvalue()) == []


def test_flow_warnings_from_the_extremes_only(study):
    result = helicalc.solve(study, **GRID)
    re = result.section_reynolds
    assert flow_warnings(study, [re.min(), re.max()], result.solution.mach_min, result.solution.mach_max) == \
        result.warnings()


def test_long_sweep_to_a_file_prints_a_summary(run_helicalc_inprocess, tmp_path):
    proc = run_helicalc_inprocess("sweep", "caradonna_tung", "--stations", "20", "--vz", "0:10:0.1",
                                  "--csv", "out.csv", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "101 points, 101 converged; written to out.csv" in proc.stdout
    assert "climb_rate_m_s: 0 to 10" in proc.stdout
    assert "┃" not in proc.stdout  # no table
    with open(tmp_path / "out.csv") as handle:
        assert len(list(csv.DictReader(handle))) == 101
    short = run_helicalc_inprocess("sweep", "caradonna_tung", "--stations", "20", "--vz", "0:10:1",
                                   "--csv", "short.csv", cwd=tmp_path)
    assert "┃" in short.stdout  # a screenful: the table as before


def test_long_sweep_table_is_printed_in_pages(run_helicalc_inprocess, monkeypatch):
    """A sweep's table on stdout longer than a page (output.table.TABLE_PAGE_ROWS) is printed page
    by page as the blocks are solved, each page with its header: memory does not grow."""
    from helicalc.output import table

    monkeypatch.setattr(table, "TABLE_PAGE_ROWS", 40)
    proc = run_helicalc_inprocess("sweep", "caradonna_tung", "--stations", "20", "--vz", "0:10:0.1")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.count("sweep: ") == 1 and proc.stdout.count("┃ climb rate") == 3
    assert proc.stdout.count("\n│") == 101


def test_sigterm_while_writing_leaves_no_temporary_file(helicalc_exe, cli_env, tmp_path):
    """A SIGTERM in the middle of a long sweep to a file: no partial file, no stale
    temporary file, the signal's exit status."""
    proc = subprocess.Popen([helicalc_exe, "sweep", "caradonna_tung", "--stations", "20", "--vz",
                             "0:10:0.0002", "--csv", "out.csv"], cwd=tmp_path, env=cli_env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 30
        while not any(p.name.endswith(".tmp") for p in tmp_path.iterdir()):
            assert proc.poll() is None, "the sweep ended before its temporary file appeared"
            assert time.monotonic() < deadline, "no temporary file appeared"
            time.sleep(0.02)
        proc.send_signal(signal.SIGTERM)
        code = proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert code == 128 + signal.SIGTERM
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="POSIX FIFOs")
def test_devices_are_written_directly(tmp_path):
    with open_output(os.devnull) as out:
        out.write("x\n")
    assert list(tmp_path.iterdir()) == []
