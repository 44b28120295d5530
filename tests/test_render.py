"""render: NaN never reaches CSV or JSON as a number; files are written atomically."""

from __future__ import annotations

import csv
import io
import json
import math
import os
import sys
from pathlib import Path

import numpy as np
import pytest

import helicalc
from helicalc import render
from helicalc.api.result import spanwise_records

REPO_ROOT = Path(__file__).resolve().parents[1]
CONFIGS = REPO_ROOT / "configs"

TOTALS_KEYS = [c.key for c in render.TOTALS]


# ----------------------------------------------------------------------------- NaN -> empty / null

@pytest.mark.parametrize("value, expected", [
    (float("nan"), None), (np.float64("nan"), None), (float("inf"), None), (-np.inf, None),
    (np.float32(1.5), 1.5), (np.int64(3), 3), (np.bool_(True), True), (np.str_("x"), "x"), (2.0, 2.0),
])
def test_value_is_plain_python_and_nan_becomes_none(value, expected):
    out = render._value(value)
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
    text = render.to_json(rows)
    assert "NaN" not in text and "Infinity" not in text
    back = json.loads(text)
    assert back[1]["thrust_n"] is None and back[1]["power_w"] is None
    assert back[0]["thrust_n"] == pytest.approx(rows[0]["thrust_n"], rel=0, abs=0)


def test_to_csv_writes_empty_cells_for_nan(mixed_result):
    rows = mixed_result.rows()
    keys = ["collective_deg", "converged", "flow_state", *TOTALS_KEYS]
    text = render.to_csv(rows, keys)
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
    text = render.to_json(rows)
    assert "NaN" not in text
    csv_text = render.to_csv(rows, [c.key for c in render.SPANWISE] + ["converged"])
    assert "nan" not in csv_text.lower()


def test_to_json_refuses_raw_nan_rather_than_writing_invalid_json():
    # NaN is turned into None before rendering (render._value); a NaN that
    # slipped through must not become the non-JSON token NaN.
    with pytest.raises(ValueError):
        render.to_json({"thrust_n": float("nan")})


def test_to_csv_cells():
    rows = [{"a": None, "b": True, "c": False, "d": 0.1, "e": [1, 2, 3], "f": "x,y", "g": 7}]
    text = render.to_csv(rows, ["a", "b", "c", "d", "e", "f", "g", "missing"])
    header, line = list(csv.reader(io.StringIO(text)))
    assert header == ["a", "b", "c", "d", "e", "f", "g", "missing"]
    assert line == ["", "true", "false", "0.1", "1 2 3", "x,y", "7", ""]
    assert text.endswith("\n") and "\r" not in text


# ----------------------------------------------------------------------------- write_output

def _leftovers(folder: Path, name: str) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name != name)


def test_write_output_to_stdout(capsys):
    render.write_output("a,b\n1,2\n", "-")
    assert capsys.readouterr().out == "a,b\n1,2\n"


def test_write_output_writes_the_file_and_nothing_else(tmp_path):
    target = tmp_path / "out.csv"
    render.write_output("a,b\n1,2\n", str(target))
    assert target.read_bytes() == b"a,b\n1,2\n"  # newline="": no translation
    assert _leftovers(tmp_path, "out.csv") == []
    render.write_output("c\n", str(target))  # replacing an existing file
    assert target.read_text() == "c\n"
    assert _leftovers(tmp_path, "out.csv") == []


def test_write_output_relative_path(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    render.write_output("x\n", "plain.csv")
    assert (tmp_path / "plain.csv").read_text() == "x\n"
    assert _leftovers(tmp_path, "plain.csv") == []


def test_failed_rename_keeps_the_old_file_and_leaves_no_temp(tmp_path, monkeypatch):
    target = tmp_path / "out.csv"
    target.write_text("old contents\n")

    def broken_replace(src, dst):
        assert Path(src).exists()  # the new text was complete in the temporary file
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(render.os, "replace", broken_replace)
    with pytest.raises(OSError, match="No space left"):
        render.write_output("new contents\n" * 1000, str(target))
    assert target.read_text() == "old contents\n"  # not truncated, not half-written
    assert _leftovers(tmp_path, "out.csv") == []


def test_failed_write_keeps_the_old_file_and_leaves_no_temp(tmp_path):
    target = tmp_path / "out.csv"
    target.write_text("old contents\n")
    # a lone surrogate cannot be encoded as UTF-8: the write itself fails part way
    with pytest.raises(UnicodeEncodeError):
        render.write_output("header\n" * 1000 + "\ud800\n", str(target))
    assert target.read_text() == "old contents\n"
    assert _leftovers(tmp_path, "out.csv") == []


def test_interrupted_write_leaves_no_temp(tmp_path, monkeypatch):
    """KeyboardInterrupt (Ctrl-C during a long write) cleans up too, and no file appears."""
    target = tmp_path / "new.csv"

    def interrupted(src, dst):
        raise KeyboardInterrupt

    monkeypatch.setattr(render.os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        render.write_output("x\n", str(target))
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(os.name != "posix", reason="POSIX file modes")
def test_written_file_has_the_usual_permissions(tmp_path):
    umask = os.umask(0o022)
    os.umask(umask)
    target = tmp_path / "out.csv"
    render.write_output("x\n", str(target))
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask


# ----------------------------------------------------------------------------- what a target is

def test_write_output_writes_into_a_device_without_replacing_it():
    # /dev/null stands for any device or pipe: it is written, never renamed over
    render.write_output("a,b\n1,2\n", "/dev/null")
    assert Path("/dev/null").is_char_device()


def test_write_output_follows_a_symbolic_link(tmp_path):
    real = tmp_path / "real.csv"
    real.write_text("old\n")
    link = tmp_path / "link.csv"
    link.symlink_to(real)
    render.write_output("new\n", str(link))
    assert link.is_symlink() and real.read_text() == "new\n"


def test_write_output_refuses_a_read_only_file(tmp_path, monkeypatch):
    target = tmp_path / "kept.csv"
    target.write_text("precious\n")
    # root may write anything, so the permission check is simulated
    monkeypatch.setattr(os, "access", lambda path, mode: False)
    with pytest.raises(render.OutputError, match="read-only"):
        render.write_output("new\n", str(target))
    assert target.read_text() == "precious\n"


def test_write_output_to_a_full_stdout_is_an_output_error(monkeypatch):
    class Full(io.StringIO):
        def write(self, text):
            raise OSError(28, "No space left on device")

    monkeypatch.setattr("sys.stdout", Full())
    with pytest.raises(render.OutputError, match="No space left"):
        render.write_output("x\n", "-")


# ----------------------------------------------------------------------------- echoing input safely

@pytest.mark.parametrize("raw, shown", [
    ("plain name", "plain name"),
    ("\x1b[31mred\x1b[0m", "\\x1b[31mred\\x1b[0m"),
    ("bell\x07 cr\r nl\n", "bell\\x07 cr\\r nl\\n"),
    ("c1\x9b2J del\x7f", "c1\\x9b2J del\\x7f"),
    ("bidi \u202egnp.exe line\u2028sep", "bidi \\u202egnp.exe line\\u2028sep"),
    ("é Ω 🚁", "é Ω 🚁"),  # printable unicode stays as it is
])
def test_printable_escapes_what_a_terminal_would_obey(raw, shown):
    assert render.printable(raw) == shown
    assert render.printable(shown) == shown  # escaping twice changes nothing


def test_tables_escape_titles_and_cells():
    out = io.StringIO()
    row = {"name": "\x1b[2Jwiped", "value": 1.0}
    render.print_row_table("rotor \x1b]0;title\x07\nsecond line", [row],
                           [render.Column("name", "name", "", ""), render.Column("value", "v\x1b", "", ".3g")], out)
    text = out.getvalue()
    assert "\x1b" not in text and "\x07" not in text
    assert "\\x1b[2Jwiped" in text and "rotor \\x1b]0;title\\x07" in text
    assert "second line" in text.splitlines()[1]  # the title's own line breaks are kept


def test_messages_escape_and_survive_a_missing_stderr(monkeypatch, capsys):
    render.message("error: \x1b[31mname")
    assert capsys.readouterr().err == "error: \\x1b[31mname\n"
    monkeypatch.setattr(sys, "stderr", None)
    render.message("dropped")  # a closed stderr: no exception


def test_a_closed_stdout_is_an_output_error(monkeypatch):
    monkeypatch.setattr(sys, "stdout", None)
    with pytest.raises(render.OutputError, match="stdout is closed"):
        render.write_output("x\n", "-")
    with pytest.raises(render.OutputError, match="stdout is closed"):
        render.print_row_table("t", [], [], None)


def test_row_table_writer_is_the_table_or_its_pages():
    """RowTableWriter: rows given block by block up to a page are print_row_table's table to
    the character; more are pages of page_rows rows, each a table with its header, the title
    once, every row once and in order."""
    from helicalc.results import Column

    columns = [Column("climb_rate_m_s", "climb rate", "m/s", ".4g"), Column("converged", "converged", "", "")]
    rows = [{"climb_rate_m_s": 0.5 * k, "converged": k % 3 != 0} for k in range(25)]
    whole = io.StringIO()
    render.print_row_table("sweep: title", rows[:10], columns, whole)
    streamed = io.StringIO()
    writer = render.RowTableWriter("sweep: title", columns, streamed, page_rows=10)
    writer.write(rows[:4])
    writer.write(rows[4:10])
    writer.close()
    assert streamed.getvalue() == whole.getvalue()

    paged = io.StringIO()
    writer = render.RowTableWriter("sweep: title", columns, paged, page_rows=10)
    for start in range(0, 25, 7):
        writer.write(rows[start:start + 7])
    writer.close()
    text = paged.getvalue()
    assert text.count("sweep: title") == 1 and text.count("climb rate") == 3
    values = [line.split("│")[1].strip() for line in text.splitlines() if line.startswith("│")]
    assert [v for v in values if v and v != "[m/s]"] == [format(r["climb_rate_m_s"], ".4g") for r in rows]
