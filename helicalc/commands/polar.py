"""`helicalc polar ...`: list, show and convert section polars.

- ``polar list``: the bundled polars, with their source, Reynolds numbers and
  Mach range (``--json`` for everything, including what is measured, computed
  and extrapolated);
- ``polar show NAME|PATH``: C_L, C_D and C_L/C_D against incidence at one
  Mach number (and, for a polar with several Reynolds numbers, one Reynolds
  number); a Mach number outside a multi-Mach table's range, or a Reynolds
  number outside the tabulated ones, is held at the end table with a warning
  on stderr;
- ``polar convert IN OUT``: C81 (OUT ending .c81) or native CSV (.csv). C81
  has 99 incidences at most: a longer table is thinned losslessly, else
  subsampled by greedy max-error selection (helicalc.airfoil.c81), and the
  largest change is reported.

Bad polar files give one line on stderr naming the file and line, exit code 1.
"""

from __future__ import annotations

import sys
from pathlib import Path

import typer

from helicalc.commands.common import error, handles_input_errors, warn_all
from helicalc.commands.options import (
    ALPHA,
    INPUT,
    MACH,
    OUTPUT,
    OUTPUT_FILE,
    REYNOLDS,
    Opt,
    check_option,
    command,
)

polar_app = typer.Typer(help="Section polars: list the bundled ones, show one, convert between formats.",
                        no_args_is_help=True)

POLAR = Opt("polar", None, "A bundled polar's name (see 'helicalc polar list') or a polar file (C81, XFOIL, CSV or "
            "TOML).", str, ..., settings=dict(metavar="NAME|PATH", show_default=False), file=INPUT)
CONVERT_IN = Opt("source", None, "Polar to convert: a bundled name or a file (C81, XFOIL, CSV, TOML).", str, ...,
                 settings=dict(metavar="IN", show_default=False), file=INPUT)
CONVERT_OUT = Opt("target", None, "File to write: .c81 (C81 table) or .csv (native CSV).", Path, ...,
                  settings=dict(metavar="OUT", show_default=False), file=OUTPUT_FILE)
CONVERT_REYNOLDS = REYNOLDS.variant(help="For a polar with several Reynolds numbers: which one to write (C81 has no "
                                         "Reynolds dimension: default the file's default one; CSV: default all of "
                                         "them).")

SOURCE_WIDTH = 70  # characters of the source shown in the list table (all of it in JSON/CSV)
CONVERT_FORMATS = {".c81": "c81", ".csv": "csv"}


def _re_text(values) -> str:
    return ", ".join(f"{v:.3g}" for v in values) if values else "not given"


def _mach_text(lo: float, hi: float) -> str:
    return f"{lo:g}" if lo == hi else f"{lo:g} to {hi:g}"


def _table_at(polar_set, reynolds: float | None):
    """The TablePolar at reynolds, warnings printed for Re outside or ignored."""
    from helicalc.api.polar import table_at

    table, warnings = table_at(polar_set, reynolds)
    warn_all(warnings)
    return table


@polar_app.command("list")
@handles_input_errors
@command(*OUTPUT)
def list_polars(options):
    """List the bundled polars: name, section, Reynolds numbers, Mach range, source."""
    from helicalc.output.emit import to_csv, to_json
    from helicalc.output.files import write_output
    from helicalc.output.table import print_row_table
    from helicalc.airfoil.library import bundled_polars

    json_out, csv_out = options.json_out, options.csv_out
    entries = bundled_polars()
    rows = []
    for entry in entries:
        source = entry["source"]
        short = source if len(source) <= SOURCE_WIDTH else source[: SOURCE_WIDTH - 3].rstrip() + "..."
        rows.append(dict(entry, reynolds_text=_re_text(entry["reynolds"]),
                         mach_text=_mach_text(entry["mach_min"], entry["mach_max"]), source_short=short))
    if json_out:
        write_output(to_json(entries), "-")
    if csv_out is not None:
        keys = ["name", "title", "reynolds", "default_reynolds", "mach_min", "mach_max",
                "compressibility", "file", "source"]
        write_output(to_csv(entries, keys), csv_out)
    if not json_out and csv_out != "-":
        from helicalc.output.columns import POLAR_LIST

        print_row_table("bundled polars (use the name as airfoil = \"...\" in a rotor file)",
                        rows, POLAR_LIST, sys.stdout)


@polar_app.command("show")
@handles_input_errors
@command(POLAR, MACH, ALPHA, REYNOLDS, *OUTPUT)
def show(options):
    """C_L, C_D and C_L/C_D against incidence at one Mach number."""
    from helicalc.output.emit import to_csv, to_json
    from helicalc.output.files import write_output
    from helicalc.output.table import print_row_table
    from helicalc.api.polar import polar_curve
    from helicalc.output.columns import POLAR_TABLE

    json_out, csv_out = options.json_out, options.csv_out
    alphas = check_option(options.parsed("alpha"), options.name("alpha"), ge=-180, le=180)
    options.check("mach", ge=0, lt=1)
    options.check("reynolds", gt=0)
    curve = polar_curve(options.polar, alphas, options.mach, options.reynolds, Path.cwd())
    warn_all(curve.warnings)
    polar_set, table, mach, rows = curve.polar_set, curve.table, curve.mach, curve.rows
    keys = [c.key for c in POLAR_TABLE]
    if json_out:
        data = {
            "name": table.name, "source": table.source, "notes": list(table.notes),
            "reynolds": table.reynolds, "tabulated_reynolds": [r for r in polar_set.reynolds_numbers if r],
            "mach": mach, "mach_range": list(table.mach_range()),
            "compressibility": table.compressibility if table.mach.size == 1 else "none",
            "rows": rows,
        }
        write_output(to_json(data), "-")
    if csv_out is not None:
        write_output(to_csv(rows, keys), csv_out)
    if not json_out and csv_out != "-":
        if table.mach.size == 1:
            comp = (f"tabulated at M = {table.reference_mach:g}, {table.compressibility} to M = {mach:g}"
                    if table.compressibility != "none" else f"M = {table.reference_mach:g}, no compressibility rule")
        else:
            comp = f"table over M = {_mach_text(*table.mach_range())}, at M = {mach:g}"
        re_text = f"Re = {table.reynolds:.4g}" if table.reynolds else "Re not given"
        title = f"{table.name}: {re_text}; {comp}"
        if table.source:
            title += f"\nsource: {table.source}"
        print_row_table(title, rows, POLAR_TABLE, sys.stdout)


@polar_app.command("convert")
@handles_input_errors
@command(CONVERT_IN, CONVERT_OUT, CONVERT_REYNOLDS)
def convert(options):
    """Convert a polar to C81 or native CSV, chosen by OUT's suffix."""
    from helicalc.output.files import write_output
    from helicalc.output.streams import message
    from helicalc.airfoil.c81 import MAX_COUNT, c81_table_from, format_c81
    from helicalc.airfoil.readers import format_csv_polar
    from helicalc.api.polar import c81_change, load_polar

    source, target, reynolds = options.source, options.target, options.reynolds
    kind = CONVERT_FORMATS.get(target.suffix.lower())
    if kind is None:
        raise typer.BadParameter(f"OUT must end in .c81 or .csv, got {target.name!r}", param_hint="OUT")
    options.check("reynolds", gt=0)
    polar_set = load_polar(source, Path.cwd())
    if kind == "csv":
        if reynolds is not None:
            polar_set = type(polar_set).of(_table_at(polar_set, reynolds))
        write_output(format_csv_polar(polar_set), str(target))
        n = len(polar_set.polars)
        message(f"wrote {target} (native CSV, {n} Reynolds number{'s' if n > 1 else ''})")
        return
    table = _table_at(polar_set, reynolds)
    if len(polar_set.polars) > 1 and reynolds is None:
        message(f"note: C81 has no Reynolds dimension: writing the table at Re = {table.reynolds:.4g} "
                       f"(of {_re_text(polar_set.reynolds_numbers)}; choose with --reynolds)")
    try:
        c81 = c81_table_from(table, resample=True)
        text = format_c81(c81)
    except ValueError as exc:
        error(f"{target}: cannot write C81: {exc}")
        raise typer.Exit(1) from None
    write_output(text, str(target))
    counts = c81.counts()
    message(f"wrote {target} (C81: {counts[0]} Mach number(s), {counts[1]} incidences)")
    if table.alpha.size > counts[1] or table.alpha.size > counts[3]:
        worst = c81_change(table, c81)
        message(f"note: C81 allows {MAX_COUNT} incidences; the table's {table.alpha.size} were "
                       f"subsampled (largest change at the table's incidences: C_L {worst[0]:.2g}, "
                       f"C_D {worst[1]:.2g})")
