"""Rendering of results, shared by every command: rich tables, CSV and JSON.

Rows are plain dicts keyed by column key (units in the key, as in
``thrust_n``); values of unconverged points are None and show as blank cells,
``null`` in JSON, and the table marks the row. Files are written atomically
(a temporary file in the same folder, then renamed), so a reader never sees
half a file.
"""

from __future__ import annotations

import csv
import io
import json
import os
import sys
import tempfile
from collections.abc import Iterable
from pathlib import Path

from helicalc.airfoil.table import printable as _escape_controls
from helicalc.results import (  # noqa: E402  (the columns live with the result fields)
    CONDITION_COLUMNS as _CONDITIONS,
)
from helicalc.results import (  # noqa: E402
    SECTION_COLUMNS,
    STATUS_COLUMNS,
    Column,
    RotorPerformance,
    SpanwiseDistribution,
    output_columns,
)

from helicalc.results import plain as _value  # noqa: E402,F401  (render._value: a plain Python value)

TOTALS = tuple(col for _, col in output_columns(RotorPerformance))
"""The rotor totals, from RotorPerformance's own fields (key, label, unit)."""

CONDITION_COLUMNS = {c.key: c for c in _CONDITIONS}
STATUS = STATUS_COLUMNS
SPANWISE = tuple(col for _, col in output_columns(SpanwiseDistribution))
"""The blade-station columns, from SpanwiseDistribution's own fields."""


_INVISIBLE = {c: f"\\u{ord(c):04x}" for c in "\u2028\u2029\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069"}


def printable(text) -> str:
    """str(text) safe to echo to a terminal: control characters (C0, DEL, C1: escape codes,
    bells, carriage returns, newlines; helicalc.airfoil.table.printable, as the input errors
    do) and the characters that reorder or break a line (bidirectional overrides, the
    Unicode line and paragraph separators) written as visible escapes. Everything the
    command line echoes from input goes through it: rotor and polar names in table titles,
    headers and cells, option values and file names in messages."""
    text = _escape_controls(text)
    if any(c in _INVISIBLE for c in text):
        text = "".join(_INVISIBLE.get(c, c) for c in text)
    return text


def _printable_lines(text: str) -> str:
    """printable of each line of a text of several lines (a table title, a message)."""
    return "\n".join(printable(line) for line in str(text).split("\n"))


def model_columns(options) -> tuple[Column, ...]:
    """How a row was computed: SECTION_COLUMNS and the solver options' own columns."""
    return SECTION_COLUMNS + tuple(col for _, col in output_columns(type(options)))




def emit(json_data, rows: list[dict], keys: list[str], json_out: bool, csv_out: str | None) -> bool:
    """The one output switch: JSON (json_data) to stdout with json_out, CSV of rows (columns
    keys) to csv_out ("-": stdout); True when a table should go to stdout as well (stdout
    carries no data)."""
    if json_out:
        write_output(to_json(json_data), "-")
    if csv_out is not None:
        write_output(to_csv(rows, keys), csv_out)
    return not json_out and csv_out != "-"


# ----------------------------------------------------------------------------- formats

def to_json(data) -> str:
    """JSON text (NaN never appears: it was turned into null)."""
    return json.dumps(data, indent=2, allow_nan=False) + "\n"


def _csv_cell(value) -> str:
    """One CSV cell: None empty, booleans true/false, floats by repr, lists space-separated."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, list):
        return " ".join(str(v) for v in value)
    return str(value)


def _csv_cells(row: dict, columns: list[str]) -> list[str]:
    return [_csv_cell(row.get(key)) for key in columns]


def _csv_column(values: list) -> list[str]:
    """_csv_cells of one column, formatted by kind at once (floats by repr, as _csv_cells)."""
    kinds = {type(v) for v in values}
    if kinds <= {float}:
        return list(map(repr, values))
    if kinds <= {float, type(None)}:
        return ["" if v is None else repr(v) for v in values]
    if kinds <= {str}:
        return values
    return [_csv_cell(v) for v in values]


def to_csv(rows: list[dict], columns: list[str]) -> str:
    """CSV text: a header of column keys (units in the keys), then the rows; None is empty."""
    buffer = io.StringIO()
    writer = CsvWriter(buffer, columns)
    writer.write(rows)
    return buffer.getvalue()


class CsvWriter:
    """CSV rows written as they come: the header once (on the first write), then the rows
    (the text of to_csv, in pieces)."""

    def __init__(self, handle, columns: list[str]):
        self.writer = csv.writer(handle, lineterminator="\n")
        self.columns = list(columns)
        self.started = False

    def write(self, rows: list[dict]) -> None:
        if not self.started:
            self.writer.writerow(self.columns)
            self.started = True
        self.writer.writerows(_csv_cells(row, self.columns) for row in rows)

    def write_columns(self, columns: dict[str, list]) -> None:
        """The same text as write(rows) for records given as columns {key: values} (a block of
        a sweep: formatted a column at a time, which is several times faster)."""
        if not self.started:
            self.writer.writerow(self.columns)
            self.started = True
        self.writer.writerows(zip(*(_csv_column(columns[key]) for key in self.columns)))


class JsonListWriter:
    """A JSON list written record by record, the same text as to_json(list_of_records)."""

    def __init__(self, handle):
        self.handle = handle
        self.count = 0

    def write(self, rows: list[dict]) -> None:
        for row in rows:
            text = json.dumps(row, indent=2, allow_nan=False).replace("\n", "\n  ")
            self.handle.write(("[\n  " if self.count == 0 else ",\n  ") + text)
            self.count += 1

    def close(self) -> None:
        self.handle.write("[]\n" if self.count == 0 else "\n]\n")


class OutputError(OSError):
    """An output file that cannot be written: the path and the reason, on one line."""


class PipeClosed(Exception):
    """The reader of a pipe went away (``helicalc sweep ... | head -1``): the command ends
    quietly (helicalc.cli.main, EXIT_BROKEN_PIPE). Not an OSError, so that no handler of
    write errors mistakes it for one."""


def _write_failed(label: str, exc: OSError) -> Exception:
    """The exception for a failed write to label: PipeClosed for a broken pipe, else OutputError."""
    if isinstance(exc, BrokenPipeError):
        return PipeClosed(label)
    if isinstance(exc, OutputError):  # already says where (the checked stdout)
        return exc
    return OutputError(f"{label}: cannot write output: {exc.strerror or exc}")


# ----------------------------------------------------------------------------- the standard streams

class _CheckedStdout:
    """sys.stdout while the command line runs (standard_streams): writing to a stdout that was
    closed when helicalc started raises OutputError, a broken pipe PipeClosed, any other
    failed write OutputError; everything else is the stream's own."""

    def __init__(self, stream):
        self._stream = stream

    def __getattr__(self, name):  # buffer, line_buffering, ...: the stream's
        if self._stream is None:
            raise AttributeError(name)
        return getattr(self._stream, name)

    @property
    def encoding(self) -> str:
        return getattr(self._stream, "encoding", None) or "utf-8"

    @property
    def errors(self) -> str:
        return getattr(self._stream, "errors", None) or "strict"

    def _call(self, name: str, *args):
        if self._stream is None:
            raise OutputError("stdout: cannot write output: stdout is closed")
        try:
            return getattr(self._stream, name)(*args)
        except OSError as exc:
            raise _write_failed("stdout", exc) from None

    def write(self, text):
        return self._call("write", text)

    def flush(self) -> None:
        if self._stream is not None:
            self._call("flush")

    def isatty(self) -> bool:
        return self._stream is not None and self._stream.isatty()

    def fileno(self) -> int:
        if self._stream is None:
            raise io.UnsupportedOperation("stdout is closed")
        return self._stream.fileno()


class _Discard:
    """A stream that takes everything and keeps nothing (a closed or failed stderr)."""

    encoding = "utf-8"
    errors = "strict"

    def write(self, text) -> int:
        return len(text)

    def flush(self) -> None:
        pass

    def isatty(self) -> bool:
        return False


class standard_streams:  # used as a function: `with standard_streams():`
    """The output rules of the command line for the block (helicalc.cli.main):

    - a standard stream closed when helicalc started (``>&-``, ``2>&-``) has /dev/null
      opened on its descriptor, so that no file helicalc opens takes its place;
    - stdout: writing to a closed stdout is an OutputError, a broken pipe is PipeClosed
      (_CheckedStdout);
    - stderr: a closed stderr takes messages and drops them; a failed write to stderr is
      ignored (message). Messages are never a reason to fail.

    On leaving, sys.stdout and sys.stderr are what they were, unless writing to them failed:
    then /dev/null is put on their descriptor, so the interpreter's final flush cannot fail
    again (its status would be 120)."""

    def __enter__(self):
        for fd, stream in ((0, sys.stdin), (1, sys.stdout), (2, sys.stderr)):
            if stream is None:
                try:
                    os.fstat(fd)
                except OSError:
                    os.open(os.devnull, os.O_RDWR)  # the lowest free descriptor: fd itself
        self.stdout, self.stderr = sys.stdout, sys.stderr
        sys.stdout = _CheckedStdout(self.stdout)
        sys.stderr = self.stderr if self.stderr is not None else _Discard()
        return self

    def __exit__(self, *exc):
        sys.stdout, sys.stderr = self.stdout, self.stderr
        for stream in (self.stdout, self.stderr):
            try:
                if stream is not None:
                    stream.flush()
            except OSError:
                _to_devnull(stream)
        return False


def _to_devnull(stream) -> None:
    """/dev/null on stream's descriptor (a real file only: not a test's captured stream)."""
    try:
        fd = stream.fileno()
    except (AttributeError, OSError, ValueError):
        return
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, fd)
        os.close(null)
    except OSError:
        pass


def _file_mode(path: Path) -> int:
    """Mode for a new output file: the existing file's, else 0666 less the umask."""
    try:
        return path.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


class _Stdout:
    """stdout as an output target: write failures become OutputError."""

    def write(self, text: str) -> None:
        if sys.stdout is None:
            raise OutputError("stdout: cannot write output: stdout is closed")
        try:
            sys.stdout.write(text)
        except OSError as exc:
            raise _write_failed("stdout", exc) from None

    def finish(self) -> None:
        try:
            if sys.stdout is not None:
                sys.stdout.flush()
        except OSError as exc:
            raise _write_failed("stdout", exc) from None

    def abandon(self) -> None:
        pass


class _Direct:
    """An existing device or pipe (/dev/stdout, a FIFO): opened and written directly."""

    def __init__(self, path: Path, label: str):
        self.label = label
        try:
            self.handle = open(path, "w", encoding="utf-8", newline="")
        except OSError as exc:
            raise OutputError(f"{label}: cannot write output: {exc.strerror or exc}") from None

    def write(self, text: str) -> None:
        try:
            self.handle.write(text)
        except OSError as exc:
            raise _write_failed(self.label, exc) from None

    def finish(self) -> None:
        try:
            self.handle.close()
        except OSError as exc:
            raise _write_failed(self.label, exc) from None

    def abandon(self) -> None:
        try:
            self.handle.close()
        except OSError:
            pass


class _Atomic:
    """A regular file written whole or not at all: a temporary file in its folder, renamed
    over it when finished, removed when abandoned (an error, an interrupt, SIGTERM)."""

    def __init__(self, path: Path):
        self.path = path
        folder = path.parent if str(path.parent) else Path(".")
        try:
            fd, self.tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
        except OSError as exc:
            raise OutputError(f"{path}: cannot write output: {exc.strerror or exc}") from None
        self.handle = os.fdopen(fd, "w", encoding="utf-8", newline="")
        self._previous_sigterm = _on_sigterm_remove(self.tmp)

    def write(self, text: str) -> None:
        try:
            self.handle.write(text)
        except OSError as exc:
            self.abandon()
            raise OutputError(f"{self.path}: cannot write output: {exc.strerror or exc}") from None

    def finish(self) -> None:
        try:
            self.handle.close()
            os.chmod(self.tmp, _file_mode(self.path))
            os.replace(self.tmp, self.path)
        except BaseException as exc:
            self.abandon()
            if isinstance(exc, OSError):
                raise OutputError(f"{self.path}: cannot write output: {exc.strerror or exc}") from None
            raise
        _restore_sigterm(self._previous_sigterm)

    def abandon(self) -> None:
        try:
            self.handle.close()
        except OSError:
            pass
        try:
            os.unlink(self.tmp)
        except OSError:
            pass
        _restore_sigterm(self._previous_sigterm)


_NO_HANDLER = object()


def _on_sigterm_remove(tmp: str):
    """While a temporary output file exists, SIGTERM removes it and ends the process with the
    signal's usual exit status (128 + 15); returns the previous handler (main thread only)."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return _NO_HANDLER

    def handler(signum, frame):
        try:
            os.unlink(tmp)
        except OSError:
            pass
        os._exit(128 + signum)

    try:
        return signal.signal(signal.SIGTERM, handler)
    except (ValueError, OSError):
        return _NO_HANDLER


def _restore_sigterm(previous) -> None:
    import signal

    if previous is not _NO_HANDLER and previous is not None:
        try:
            signal.signal(signal.SIGTERM, previous)
        except (ValueError, OSError):
            pass


class open_output:  # noqa: N801 - used as a function: `with open_output(target) as out:`
    """An output target for text written in pieces: stdout ("-"), or a file written whole
    or not at all.

    A regular file (new or existing) is written through a temporary file in its folder,
    renamed over it when the block ends without an error: the file keeps its mode and
    a reader never sees half of it; on an error, an interrupt or SIGTERM the temporary
    file is removed. A symbolic link is followed and its target replaced the same way.
    Anything else that exists (a device such as /dev/stdout, a pipe) is opened and
    written directly, never replaced. An existing file that is not writable, a folder
    and an empty name are refused. Raises OutputError naming the file.
    """

    def __init__(self, target: str):
        if target == "-":
            self.sink = _Stdout()
            return
        if not target:
            raise OutputError("cannot write output: the file name is empty")
        path = Path(target)
        if path.is_dir():
            raise OutputError(f"{target}: cannot write output: is a folder")
        if path.exists() and not path.is_file():  # through links: /dev/stdout to a pipe has no name
            self.sink = _Direct(path, target)
            return
        if path.is_symlink():
            path = Path(os.path.realpath(path))
        if path.exists() and not os.access(path, os.W_OK):
            raise OutputError(f"{target}: cannot write output: the file is read-only")
        self.sink = _Atomic(path)

    def __enter__(self):
        return self.sink

    def __exit__(self, kind, exc, tb):
        if kind is None:
            self.sink.finish()
        else:
            self.sink.abandon()
        return False


def write_output(text: str, target: str) -> None:
    """Write text to stdout (target "-") or to the file target, whole or not at all
    (open_output). Raises OutputError naming the file when it cannot be written."""
    with open_output(target) as out:
        out.write(text)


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
        raise OutputError("stdout: cannot write output: stdout is closed")
    is_tty = hasattr(stream, "isatty") and stream.isatty()
    return Console(file=stream, highlight=False, soft_wrap=False, width=None if is_tty else 250)


def _titled_console(title: str, stream=None):
    """_console(stream), the title printed on it (its control characters escaped): the start of
    every table helicalc prints."""
    from rich.text import Text

    console = _console(stream)
    console.print(Text(_printable_lines(title)))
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


def message(text: str) -> None:
    """A message for people: to stderr, each line printable. A closed or failing stderr is
    not an error: the message is dropped (the command's exit code says what happened)."""
    try:
        sys.stderr.write(_printable_lines(str(text).rstrip("\n")) + "\n")
        sys.stderr.flush()
    except (AttributeError, OSError, ValueError):  # None, a broken pipe, a closed file
        pass


def message_out(text: str) -> None:
    """A short text for people on stdout (a summary where the data went to a file)."""
    write_output(_printable_lines(text.rstrip("\n")) + "\n", "-")



# ----------------------------------------------------------------------------- validation (helicalc validate)

VALIDATION = (
    Column("series", "series", "", ""),
    Column("x", "point", "", ".4g"),
    Column("measured", "measured", "", ".4g"),
    Column("predicted", "helicalc", "", ".4g"),
    Column("difference", "difference", "", ".3g"),
    Column("relative_difference_pct", "difference", "%", "+.1f"),
    Column("tolerance", "tolerance", "", ""),
    Column("status", "status", "", ""),
)


# ----------------------------------------------------------------------------- performance commands
# Columns of trim, ceiling, autorotation and check (helicalc/commands/performance.py).

PERFORMANCE_COLUMNS = {c.key: c for c in (
    Column("weight_kg", "weight", "kg", ".5g"),
    Column("download_fraction", "download", "-", ".4g"),
    Column("altitude_m", "altitude", "m", ".5g"),
    Column("climb_rate_m_s", "climb rate", "m/s", ".4g"),
    Column("rpm", "rotor speed", "rpm", ".5g"),
    Column("density_kg_m3", "density", "kg/m^3", ".5g"),
    Column("status", "status", "", ""),
    Column("converged", "converged", "", ""),
    Column("flow_state", "flow state", "", ""),
    Column("empirical", "empirical (vortex-ring curve)", "", ""),
    Column("required_thrust_n", "required thrust", "N", ".5g"),
    Column("collective_deg", "collective", "deg", ".4f"),
    Column("thrust_n", "thrust", "N", ".5g"),
    Column("torque_nm", "torque", "N m", ".5g"),
    Column("power_w", "main-rotor power", "W", ".5g"),
    Column("figure_of_merit", "figure of merit", "-", ".4f"),
    Column("ct_over_sigma", "C_T/sigma", "-", ".4g"),
    Column("cp", "C_P", "-", ".4g"),
    Column("tip_mach", "tip Mach", "-", ".4f"),
    Column("max_thrust_n", "max thrust below stall", "N", ".5g"),
    Column("max_thrust_collective_deg", "collective of max thrust", "deg", ".4g"),
    Column("tail_rotor_status", "tail rotor", "", ""),
    Column("tail_rotor_required_thrust_n", "tail-rotor thrust required", "N", ".5g"),
    Column("tail_rotor_collective_deg", "tail-rotor collective", "deg", ".4f"),
    Column("tail_rotor_thrust_n", "tail-rotor thrust", "N", ".5g"),
    Column("tail_rotor_power_w", "tail-rotor power", "W", ".5g"),
    Column("tail_rotor_rpm", "tail-rotor speed", "rpm", ".5g"),
    Column("accessory_power_w", "accessories", "W", ".5g"),
    Column("transmission_loss_w", "transmission loss", "W", ".5g"),
    Column("power_required_w", "power required (engine)", "W", ".5g"),
    Column("power_available_w", "power available", "W", ".5g"),
    Column("power_margin_w", "power margin", "W", ".5g"),
    Column("ceiling_m", "ceiling", "m", ".5g"),
    Column("descent_rate_m_s", "descent rate", "m/s", ".5g"),
    Column("vz_over_vh", "V_z / v_h", "-", ".4g"),
    Column("supported_weight_kg", "weight carried (T/g)", "kg", ".5g"),
    Column("hover_power_w", "power at V_z = 0", "W", ".5g"),
)}

def _with_model_columns(columns: dict) -> dict:
    """columns and the keys that say how a row was computed (model_columns)."""
    from helicalc.theory.bemt.options import BemtOptions

    return {**columns, **{c.key: c for c in model_columns(BemtOptions())}}


PERFORMANCE_COLUMNS = _with_model_columns(PERFORMANCE_COLUMNS)

DESIGN_CHECK_COLUMNS = (
    Column("label", "quantity", "", ""),
    Column("value_text", "value", "", ""),
    Column("unit", "unit", "", ""),
    Column("typical", "typical", "", ""),
    Column("status", "status", "", ""),
    Column("source", "source", "", ""),
)


def performance_columns(keys: Iterable[str]) -> list[Column]:
    """The PERFORMANCE_COLUMNS of keys, in that order."""
    return [PERFORMANCE_COLUMNS[k] for k in keys]


# ----------------------------------------------------------------------------- theory commands (momentum, bet, states)


MOMENTUM_SUMMARY = (
    Column("thrust_n", "thrust", "N", ".5g"),
    Column("mass_kg", "mass (thrust / g)", "kg", ".5g"),
    Column("density_kg_m3", "density", "kg/m^3", ".5g"),
    Column("disc_area_m2", "disc area", "m^2", ".5g"),
    Column("disc_loading_n_m2", "disc loading", "N/m^2", ".4g"),
    Column("disc_loading_kg_m2", "disc loading", "kg/m^2", ".4g"),
    Column("hover_induced_velocity_m_s", "v_h", "m/s", ".4g"),
    Column("ideal_hover_power_w", "ideal hover power T v_h", "W", ".5g"),
    Column("power_w", "power (given)", "W", ".5g"),
    Column("figure_of_merit", "figure of merit T v_h / P", "-", ".4f"),
    Column("power_loading_n_w", "power loading", "N/W", ".4g"),
    Column("power_loading_kg_hp", "power loading", "kg/hp", ".4g"),
)

MOMENTUM_POINTS = (
    Column("climb_rate_m_s", "V_z", "m/s", ".4g"),
    Column("climb_ratio", "V_z/v_h", "-", ".4g"),
    Column("induced_velocity_m_s", "V_i", "m/s", ".4g"),
    Column("induced_ratio", "V_i/v_h", "-", ".4g"),
    Column("axial_velocity_m_s", "V_z+V_i", "m/s", ".4g"),
    Column("ideal_power_w", "ideal power T(V_z+V_i)", "W", ".5g"),
    Column("branch", "relation", "", ""),
    Column("momentum_valid", "momentum theory", "", ""),
    Column("flow_state", "flow state", "", ""),
)

STATES = (
    Column("climb_ratio", "V_z/v_h", "-", ".4g"),
    Column("induced_ratio", "V_i/v_h", "-", ".4g"),
    Column("axial_ratio", "(V_z+V_i)/v_h", "-", ".4g"),
    Column("climb_rate_m_s", "V_z", "m/s", ".4g"),
    Column("induced_velocity_m_s", "V_i", "m/s", ".4g"),
    Column("branch", "relation", "", ""),
    Column("momentum_valid", "momentum theory", "", ""),
    Column("flow_state", "flow state", "", ""),
)

CASTLES_GRAY = (
    Column("descent_ratio", "V/v_h (descent)", "-", ".3g"),
    Column("measured_thrust", "V_i/v_h measured (T)", "-", ".3g"),
    Column("measured_torque", "V_i/v_h measured (Q)", "-", ".3g"),
    Column("curve", "helicalc curve", "-", ".3f"),
    Column("published_fit", "fit, kappa 1.15", "-", ".3f"),
    Column("momentum", "momentum theory", "-", ".3f"),
    Column("difference", "measured (T) - curve", "-", "+.3f"),
    Column("flow_state", "flow state", "", ""),
)

BET = (
    Column("quantity", "quantity", "", ""),
    Column("unit", "unit", "", ""),
    Column("simple_bet", "simple BET (notes ch. 3)", "", ".5g"),
    Column("bemt", "combined theory (BEMT)", "", ".5g"),
    Column("difference_pct", "BEMT - simple", "%", "+.2f"),
)


def save_figure(fig, target, dpi: int = 120) -> Path:
    """Save a matplotlib figure to target atomically (temporary file, then rename).

    The format comes from the suffix and must be one matplotlib writes (.png,
    .pdf, .svg, ...); a folder, an empty name or an unknown suffix raise
    OutputError naming the file. Returns the path written.
    """
    path = Path(target)
    if not str(target) or path.is_dir():
        raise OutputError(f"{target or '(empty)'}: cannot write plot: give a file name such as states.png")
    suffix = path.suffix.lower().lstrip(".")
    supported = fig.canvas.get_supported_filetypes()
    if suffix not in supported:
        allowed = ", ".join(f".{k}" for k in sorted(supported))
        raise OutputError(f"{target}: cannot write plot: unknown format {path.suffix or '(none)'!r} (allowed: {allowed})")
    folder = path.parent if str(path.parent) else Path(".")
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=f".{suffix}", dir=folder)
        os.close(fd)
    except OSError as exc:
        raise OutputError(f"{target}: cannot write plot: {exc.strerror or exc}") from None
    try:
        fig.savefig(tmp, dpi=dpi, format=suffix)
        os.chmod(tmp, _file_mode(path))
        os.replace(tmp, path)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(exc, OSError):
            raise OutputError(f"{target}: cannot write plot: {exc.strerror or exc}") from None
        raise
    return path
