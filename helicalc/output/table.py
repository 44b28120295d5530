"""Rich tables of records: one operating point as (quantity, value, unit), or one row a record.

rich is imported inside the functions, so that JSON and CSV output and the
start-up never load it. Headers and cells come from the columns
(helicalc.output.columns): label and unit, the value formatted by the column's
format; a record that did not converge is shown in red, a blank value as an
empty cell.
"""

from __future__ import annotations

import sys
from collections.abc import Iterable

from helicalc.output.columns import Column
from helicalc.output.files import stdout_closed
from helicalc.output.streams import printable, printable_lines


def _cell(value, fmt: str) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "yes" if value else "NO"
    if isinstance(value, float):
        return format(value, fmt) if fmt else repr(value)
    return printable(value)


def _console(stream=None):
    """A rich console; off a terminal it is wide enough that no column is cut. A closed
    stdout (None) is an OutputError, not a table written nowhere."""
    from rich.console import Console

    stream = stream or sys.stdout
    if stream is None:
        raise stdout_closed()
    is_tty = hasattr(stream, "isatty") and stream.isatty()
    return Console(file=stream, highlight=False, soft_wrap=False, width=None if is_tty else 250)


def _titled_console(title: str, stream=None):
    """_console(stream), the title printed on it (its control characters escaped): the start of
    every table helicalc prints."""
    from rich.text import Text

    console = _console(stream)
    console.print(Text(printable_lines(title)))
    return console


def print_quantity_table(title: str, row: dict, columns: Iterable[Column], stream=None) -> None:
    """A two-column (quantity, value, unit) table for one operating point."""
    from rich.table import Table
    from rich.text import Text

    console = _titled_console(title, stream)
    table = Table()
    table.add_column("quantity")
    table.add_column("value", justify="right")
    table.add_column("unit")
    for col in columns:
        table.add_row(Text(col.label), Text(_cell(row.get(col.key), col.fmt)), Text(col.unit))
    console.print(table)


def _row_table(rows: list[dict], columns: list[Column], group: str | None = None):
    """The rich Table of print_row_table."""
    from rich.table import Table
    from rich.text import Text

    table = Table()
    for col in columns:
        header = Text(f"{printable(col.label)}\n[{printable(col.unit)}]" if col.unit else printable(col.label))
        table.add_column(header, justify="right" if col.fmt else "left", no_wrap=True)
    for k, row in enumerate(rows):
        if group is not None and k and row.get(group) != rows[k - 1].get(group):
            table.add_section()
        style = None if row.get("converged", True) else "red"
        table.add_row(*(Text(_cell(row.get(c.key), c.fmt)) for c in columns), style=style)
    return table


def print_row_table(title: str, rows: list[dict], columns: Iterable[Column], stream=None,
                    group: str | None = None) -> None:
    """A table with one row per entry of rows; headers show label and unit. group: a key
    whose runs of equal values (a batch's rotors, by source) are set apart by a rule."""
    _titled_console(title, stream).print(_row_table(rows, list(columns), group))


TABLE_PAGE_ROWS = 1000  # [-] rows of one page of a long row table (RowTableWriter)


class RowTableWriter:
    """print_row_table for rows that arrive block by block (a sweep): up to page_rows rows
    it is the same single table, printed by close(); a longer table is printed in pages of
    page_rows rows as they fill, each a whole table with its own header and column widths,
    so that memory does not grow with the number of rows."""

    def __init__(self, title: str, columns: Iterable[Column], stream=None, page_rows: int | None = None):
        self._title, self._columns, self._stream = title, list(columns), stream
        self._page_rows = page_rows or TABLE_PAGE_ROWS
        self._rows: list[dict] = []
        self._console = None

    def _print_page(self, rows: list[dict]) -> None:
        if self._console is None:
            self._console = _titled_console(self._title, self._stream)
        self._console.print(_row_table(rows, self._columns))

    def write(self, rows: list[dict]) -> None:
        self._rows.extend(rows)
        while len(self._rows) > self._page_rows:
            page, self._rows = self._rows[:self._page_rows], self._rows[self._page_rows:]
            self._print_page(page)

    def close(self) -> None:
        """Print what is held: the whole table, or the last page of a long one."""
        if self._rows or self._console is None:
            self._print_page(self._rows)
        self._rows = []
