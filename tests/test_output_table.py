"""helicalc.output.table: tables escape what they echo, a closed stdout is an error, long
tables come in pages."""

from __future__ import annotations

import io
import sys

import pytest

from helicalc.output.columns import Column
from helicalc.output.files import OutputError
from helicalc.output.table import RowTableWriter, print_row_table


def test_tables_escape_titles_and_cells():
    out = io.StringIO()
    row = {"name": "\x1b[2Jwiped", "value": 1.0}
    print_row_table("rotor \x1b]0;title\x07\nsecond line", [row],
                    [Column("name", "name", "", ""), Column("value", "v\x1b", "", ".3g")], out)
    text = out.getvalue()
    assert "\x1b" not in text and "\x07" not in text
    assert "\\x1b[2Jwiped" in text and "rotor \\x1b]0;title\\x07" in text
    assert "second line" in text.splitlines()[1]  # the title's own line breaks are kept


def test_a_closed_stdout_is_an_output_error(monkeypatch):
    monkeypatch.setattr(sys, "stdout", None)
    with pytest.raises(OutputError, match="stdout is closed"):
        print_row_table("t", [], [], None)


def test_row_table_writer_is_the_table_or_its_pages():
    """RowTableWriter: rows given block by block up to a page are print_row_table's table to
    the character; more are pages of page_rows rows, each a table with its header, the title
    once, every row once and in order."""
    columns = [Column("climb_rate_m_s", "climb rate", "m/s", ".4g"), Column("converged", "converged", "", "")]
    rows = [{"climb_rate_m_s": 0.5 * k, "converged": k % 3 != 0} for k in range(25)]
    whole = io.StringIO()
    print_row_table("sweep: title", rows[:10], columns, whole)
    streamed = io.StringIO()
    writer = RowTableWriter("sweep: title", columns, streamed, page_rows=10)
    writer.write(rows[:4])
    writer.write(rows[4:10])
    writer.close()
    assert streamed.getvalue() == whole.getvalue()

    paged = io.StringIO()
    writer = RowTableWriter("sweep: title", columns, paged, page_rows=10)
    for start in range(0, 25, 7):
        writer.write(rows[start:start + 7])
    writer.close()
    text = paged.getvalue()
    assert text.count("sweep: title") == 1 and text.count("climb rate") == 3
    values = [line.split("│")[1].strip() for line in text.splitlines() if line.startswith("│")]
    assert [v for v in values if v and v != "[m/s]"] == [format(r["climb_rate_m_s"], ".4g") for r in rows]
