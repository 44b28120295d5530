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

from helicalc.commands.common import (
    CsvOpt,
    JsonOpt,
    check_option,
    error,
    handles_input_errors,
    parse_range,
)

polar_app = typer.Typer(help="Section polars: list the bundled ones, show one, convert between formats.",
                        no_args_is_help=True)

PolarArg = typer.Argument(..., help="A bundled polar's name (see 'helicalc polar list') or a polar file "
                          "(C81, XFOIL, CSV or TOML).", metavar="NAME|PATH", show_default=False)
ReynoldsOpt = typer.Option(None, "--reynolds", help="Reynolds number, for a polar with several "
                           "(default: the file's default one).")
ConvertInArg = typer.Argument(..., help="Polar to convert: a bundled name or a file (C81, XFOIL, CSV, TOML).",
                              metavar="IN", show_default=False)
ConvertOutArg = typer.Argument(..., help="File to write: .c81 (C81 table) or .csv (native CSV).",
                               metavar="OUT", show_default=False)
ConvertReynoldsOpt = typer.Option(None, "--reynolds", help="For a polar with several Reynolds numbers: "
                                  "which one to write (C81 has no Reynolds dimension: default the file's "
                                  "default one; CSV: default all of them).")
MachOpt = typer.Option(None, "--mach", help="Mach number [-] (default: the table's own, or its lowest "
                       "for a multi-Mach table).")
AlphaOpt = typer.Option("-20:20:1", "--alpha", help="Incidences [deg]: a:b[:step] or a value.")

SOURCE_WIDTH = 70  # characters of the source shown in the list table (all of it in JSON/CSV)
CONVERT_FORMATS = {".c81": "c81", ".csv": "csv"}


def _re_text(values) -> str:
    return ", ".join(f"{v:.3g}" for v in values) if values else "not given"


def _mach_text(lo: float, hi: float) -> str:
    return f"{lo:g}" if lo == hi else f"{lo:g} to {hi:g}"


def _load_set(reference: str):
    from helicalc.airfoil.library import load_polar_set

    return load_polar_set(reference, Path.cwd())


def _table_at(polar_set, reynolds: float | None):
    """The TablePolar at reynolds, warnings printed for Re outside or ignored."""
    from helicalc.airfoil.reynolds import polar_for_reynolds, reynolds_warning
    from helicalc.output.streams import message

    if reynolds is not None:
        warning = reynolds_warning(polar_set, reynolds)
        if warning:
            message(f"warning: {warning}")
    return polar_for_reynolds(polar_set, reynolds)


@polar_app.command("list")
@handles_input_errors
def list_polars(json_out: bool = JsonOpt, csv_out: str | None = CsvOpt):
    """List the bundled polars: name, section, Reynolds numbers, Mach range, source."""
    from helicalc.airfoil.library import bundled_polars
    from helicalc.output.columns import POLAR_LIST
    from helicalc.output.emit import to_csv, to_json
    from helicalc.output.files import write_output
    from helicalc.output.table import print_row_table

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
        print_row_table("bundled polars (use the name as airfoil = \"...\" in a rotor file)",
                        rows, POLAR_LIST, sys.stdout)


@polar_app.command("show")
@handles_input_errors
def show(
    polar: str = PolarArg,
    mach: float | None = MachOpt,
    alpha: str = AlphaOpt,
    reynolds: float | None = ReynoldsOpt,
    json_out: bool = JsonOpt,
    csv_out: str | None = CsvOpt,
):
    """C_L, C_D and C_L/C_D against incidence at one Mach number."""
    import numpy as np

    from helicalc.airfoil.polar import mach_warning
    from helicalc.output.columns import POLAR_TABLE
    from helicalc.output.emit import to_csv, to_json
    from helicalc.output.files import write_output
    from helicalc.output.streams import message
    from helicalc.output.table import print_row_table

    alphas = check_option(parse_range(alpha, "--alpha"), "--alpha", ge=-180, le=180)
    check_option(mach, "--mach", ge=0, lt=1)
    check_option(reynolds, "--reynolds", gt=0)
    polar_set = _load_set(polar)
    table = _table_at(polar_set, reynolds)
    if mach is None:
        mach = table.reference_mach if table.mach.size == 1 else float(table.mach[0])
    warning = mach_warning(table, mach)
    if warning:
        message(f"warning: {warning}")
    a = np.radians(np.asarray(alphas, dtype=float))
    cl, cd = table.coefficients(a, np.full(a.shape, mach))
    rows = []
    for alpha_deg, cl_i, cd_i in zip(alphas, cl, cd):
        ratio = float(cl_i) / float(cd_i) if cd_i != 0 else None
        rows.append({"alpha_deg": alpha_deg, "cl": float(cl_i), "cd": float(cd_i), "cl_over_cd": ratio})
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
def convert(
    source: str = ConvertInArg,
    target: Path = ConvertOutArg,
    reynolds: float | None = ConvertReynoldsOpt,
):
    """Convert a polar to C81 or native CSV, chosen by OUT's suffix."""
    import numpy as np

    from helicalc.airfoil.c81 import MAX_COUNT, c81_table_from, c81_to_polar, format_c81
    from helicalc.airfoil.readers import format_csv_polar
    from helicalc.output.files import write_output
    from helicalc.output.streams import message

    kind = CONVERT_FORMATS.get(target.suffix.lower())
    if kind is None:
        raise typer.BadParameter(f"OUT must end in .c81 or .csv, got {target.name!r}", param_hint="OUT")
    check_option(reynolds, "--reynolds", gt=0)
    polar_set = _load_set(source)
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
        back = c81_to_polar(c81)
        worst = [0.0, 0.0]
        for m in table.mach:
            m_arr = np.full(table.alpha.shape, m)
            for k, (orig, new) in enumerate(zip(table.coefficients(table.alpha, m_arr),
                                                back.coefficients(table.alpha, m_arr))):
                worst[k] = max(worst[k], float(np.max(np.abs(orig - new))))
        message(f"note: C81 allows {MAX_COUNT} incidences; the table's {table.alpha.size} were "
                f"subsampled (largest change at the table's incidences: C_L {worst[0]:.2g}, "
                f"C_D {worst[1]:.2g})")
