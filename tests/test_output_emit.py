"""helicalc.output.emit: JSON and CSV of records (NaN never reaches them as a number) and the
one output switch."""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest

import helicalc
from helicalc.api.result import spanwise_records
from helicalc.output.columns import SPANWISE, TOTALS
from helicalc.output.emit import emit, to_csv, to_json
from helicalc.results import plain

TOTALS_KEYS = [c.key for c in TOTALS]


# ----------------------------------------------------------------------------- NaN -> empty / null

@pytest.mark.parametrize("value, expected", [
    (float("nan"), None), (np.float64("nan"), None), (float("inf"), None), (-np.inf, None),
    (np.float32(1.5), 1.5), (np.int64(3), 3), (np.bool_(True), True), (np.str_("x"), "x"), (2.0, 2.0),
])
def test_value_is_plain_python_and_nan_becomes_none(value, expected):
    out = plain(value)
    assert out == expected
    assert type(out) is type(expected)


@pytest.fixture(scope="module")
def mixed_result(unconverging_rotor):
    """Two Caradonna-Tung points in a 200 m/s descent: 8 deg converges, 40 deg does not."""
    result = helicalc.solve(helicalc.load(unconverging_rotor), collective_deg=[8.0, 40.0], climb_rate_m_s=-200.0)
    assert list(result.converged) == [True, False], "test premise: one converged and one unconverged point"
    assert np.isnan(result.thrust_n[1])
    return result


@pytest.fixture(scope="module")
def mixed_solution(mixed_result):
    return mixed_result.solution


def test_records_blank_unconverged_points(mixed_result):
    rows = mixed_result.rows()
    ok, bad = rows
    assert ok["converged"] is True and bad["converged"] is False
    # figure of merit and ideal power are undefined in the windmill-brake state (None);
    # the blade-element totals are numbers
    for key in ("thrust_n", "torque_nm", "power_w", "ct", "cq", "cp", "tip_mach"):
        assert isinstance(ok[key], float) and math.isfinite(ok[key]), key
    assert all(bad[k] is None for k in TOTALS_KEYS)
    assert bad["collective_deg"] == 40.0
    assert bad["failed_stations"] and all(isinstance(j, int) for j in bad["failed_stations"])


def test_to_json_writes_null_for_nan(mixed_result):
    rows = mixed_result.rows()
    text = to_json(rows)
    assert "NaN" not in text and "Infinity" not in text
    back = json.loads(text)
    assert back[1]["thrust_n"] is None and back[1]["power_w"] is None
    assert back[0]["thrust_n"] == pytest.approx(rows[0]["thrust_n"], rel=0, abs=0)


def test_to_csv_writes_empty_cells_for_nan(mixed_result):
    rows = mixed_result.rows()
    keys = ["collective_deg", "converged", "flow_state", *TOTALS_KEYS]
    text = to_csv(rows, keys)
    assert "nan" not in text.lower() and "inf" not in text.lower()
    parsed = list(csv.DictReader(io.StringIO(text)))
    assert parsed[1]["converged"] == "false"
    assert all(parsed[1][k] == "" for k in TOTALS_KEYS)
    assert float(parsed[0]["thrust_n"]) == rows[0]["thrust_n"]  # repr round-trips exactly


def test_spanwise_rows_blank_unconverged_stations(mixed_solution):
    rows = spanwise_records(mixed_solution, 1)
    failed = set(mixed_solution.failed_stations[1])
    assert failed
    for j, row in enumerate(rows):
        assert isinstance(row["r_over_R"], float)
        if j in failed:
            assert row["converged"] is False
            assert row["alpha_deg"] is None and row["thrust_per_length_n_m"] is None
    text = to_json(rows)
    assert "NaN" not in text
    csv_text = to_csv(rows, [c.key for c in SPANWISE] + ["converged"])
    assert "nan" not in csv_text.lower()


def test_to_json_refuses_raw_nan_rather_than_writing_invalid_json():
    # NaN is turned into None before rendering (helicalc.results.plain); a NaN that
    # slipped through must not become the non-JSON token NaN.
    with pytest.raises(ValueError):
        to_json({"thrust_n": float("nan")})


def test_to_csv_cells():
    rows = [{"a": None, "b": True, "c": False, "d": 0.1, "e": [1, 2, 3], "f": "x,y", "g": 7}]
    text = to_csv(rows, ["a", "b", "c", "d", "e", "f", "g", "missing"])
    header, line = list(csv.reader(io.StringIO(text)))
    assert header == ["a", "b", "c", "d", "e", "f", "g", "missing"]
    assert line == ["", "true", "false", "0.1", "1 2 3", "x,y", "7", ""]
    assert text.endswith("\n") and "\r" not in text


# ----------------------------------------------------------------------------- the switch

ROWS = [{"a": 1.5, "b": None}, {"a": 2.0, "b": "x"}]


def test_emit_json_to_stdout_and_no_table(capsys):
    assert emit({"points": ROWS}, ROWS, ["a", "b"], True, None) is False
    assert json.loads(capsys.readouterr().out) == {"points": ROWS}


def test_emit_csv_to_a_file_leaves_stdout_to_the_table(tmp_path, capsys):
    target = tmp_path / "out.csv"
    assert emit(ROWS, ROWS, ["a", "b"], False, str(target)) is True
    assert target.read_text() == "a,b\n1.5,\n2.0,x\n"
    assert capsys.readouterr().out == ""


def test_emit_csv_to_stdout_and_no_table(capsys):
    assert emit(ROWS, ROWS, ["b"], False, "-") is False
    assert capsys.readouterr().out == "b\n\"\"\nx\n"  # a lone empty cell is quoted (csv)


def test_emit_nothing_asked_is_the_table(capsys):
    assert emit(ROWS, ROWS, ["a"], False, None) is True
    assert capsys.readouterr().out == ""


def test_json_and_csv_never_load_rich(tmp_path):
    """rich is the tables' alone (helicalc.output.table imports it when a table is drawn): the
    command line's start and its JSON and CSV output run without it."""
    import subprocess
    import sys

    script = (
        "import contextlib, io, sys\n"
        "from helicalc import cli\n"
        "assert 'rich' not in sys.modules, 'start-up'\n"
        "for args in (['hover', 'caradonna_tung', '--json'], ['sweep', 'caradonna_tung', '--vz', '0:2:1', '--csv', '-']):\n"
        "    sys.argv = ['helicalc', *args]\n"
        "    with contextlib.redirect_stdout(io.StringIO()) as out:\n"
        "        try:\n"
        "            cli.main()\n"
        "        except SystemExit as exc:\n"
        "            assert not exc.code, exc.code\n"
        "    assert out.getvalue(), args\n"
        "    assert not [m for m in sys.modules if m.split('.')[0] == 'rich'], args\n"
    )
    proc = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
