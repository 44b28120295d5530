"""Rerun the bundled validation cases against their measurements.

``helicalc validate [CASE...]`` prints, per case and point, the measured
value, helicalc's prediction, the difference and the tolerance the case
argues for (helicalc/validation/cases/<case>/case.toml, docs/validation.md).

Exit codes: 0 every assessed point of every case inside its tolerance;
4 some point outside its tolerance or not converged; 1 bad input (unknown
case, unreadable case file, an output file that cannot be written);
2 usage error; 5 ``--plot`` given but matplotlib (the ``plot`` extra) is
not installed, checked before anything runs.
"""

from __future__ import annotations

import sys
from pathlib import Path

import typer

from helicalc.commands.common import (
    EXIT_NO_EXTRA,
    EXIT_NO_SOLUTION,
    PLOT_INSTALL_HINT,
    CsvOpt,
    JsonOpt,
    handles_input_errors,
)

EXIT_OUTSIDE_TOLERANCE = EXIT_NO_SOLUTION

validate_app = typer.Typer()

CasesArg = typer.Argument(None, help="Case names (default: all; see --list).", show_default=False)
PlotOpt = typer.Option(None, "--plot", metavar="DIR",
                       help="Write one PNG per case into DIR (needs the plot extra).")
MarkdownOpt = typer.Option(
    None, "--markdown", metavar="FILE",
    help="Write the tables as Markdown: into FILE between its generated-tables markers, "
         "a new FILE, or '-' for stdout.")
FastOpt = typer.Option(False, "--fast", help="Only the cases marked fast.")
ListOpt = typer.Option(False, "--list", help="List the bundled cases and exit.")


@validate_app.command("validate")
@handles_input_errors
def validate(
    cases: list[str] | None = CasesArg,
    json_out: bool = JsonOpt,
    csv_out: str | None = CsvOpt,
    plot: Path | None = PlotOpt,
    markdown: str | None = MarkdownOpt,
    fast: bool = FastOpt,
    list_cases: bool = ListOpt,
):
    """Compare helicalc with published rotor measurements (bundled cases)."""
    from helicalc.config import ConfigError
    from helicalc.output.columns import VALIDATION
    from helicalc.output.emit import to_csv, to_json
    from helicalc.output.files import OutputError, write_output
    from helicalc.output.streams import message
    from helicalc.output.table import print_row_table
    from helicalc.validation import case_names, load_case_spec, report, run_case

    names = case_names()
    if list_cases:
        for name in names:
            spec = load_case_spec(name)
            typer.echo(f"{name}\t{spec.title}")
        return
    selected = list(cases) if cases else names
    for name in selected:
        if name not in names:
            raise ConfigError(None, "validate", f"no validation case {name!r} (cases: {', '.join(names)})")
    if plot is not None:
        from helicalc.validation.plot import have_matplotlib

        if not have_matplotlib():
            message(f"error: {PLOT_INSTALL_HINT}")
            raise typer.Exit(EXIT_NO_EXTRA)
    if fast:
        selected = [n for n in selected if load_case_spec(n).fast]
    results = [run_case(name) for name in selected]

    images = {}
    if plot is not None:
        from helicalc.validation.plot import plot_cases

        try:
            paths = plot_cases(results, plot)
        except OSError as exc:
            raise OutputError(f"{plot}: cannot write plots: {exc.strerror or exc}") from None
        images = {name: path for name, path in paths.items()}
    rows = [row for r in results for row in report.point_rows(r)]
    if json_out:
        write_output(to_json([report.case_json(r) for r in results]), "-")
    if csv_out is not None:
        write_output(to_csv(rows, list(report.CSV_KEYS)), csv_out)
    if markdown is not None:
        _write_markdown(results, images, markdown)
    if not json_out and csv_out != "-" and markdown != "-":
        for r in results:
            a, f, s = r.counts
            verdict = "inside tolerance" if r.passed else f"{f} point(s) OUTSIDE tolerance"
            print_row_table(
                f"{r.spec.name}: {r.spec.title}\n{r.spec.citation}\n"
                f"{a} points assessed, {verdict}; {s} not assessed (tolerance not claimed)",
                report.point_rows(r), VALIDATION, sys.stdout,
            )
    failed = [r.spec.name for r in results if not r.passed]
    if failed:
        message(f"outside tolerance: {', '.join(failed)}")
        raise typer.Exit(EXIT_OUTSIDE_TOLERANCE)


def _write_markdown(results, images: dict, target: str) -> None:
    from helicalc.config import ConfigError
    from helicalc.output.files import write_output
    from helicalc.validation import report

    if target == "-":
        write_output(report.document_markdown(results), "-")
        return
    path = Path(target)
    relative = {}
    for name, image in images.items():
        try:
            relative[name] = Path(image).resolve().relative_to(path.resolve().parent).as_posix()
        except ValueError:
            relative[name] = Path(image).as_posix()
    generated = report.document_markdown(results, relative)
    if path.is_file():
        try:
            text = report.splice(path.read_text(encoding="utf-8"), generated)
        except ValueError as exc:
            raise ConfigError(path, None, str(exc)) from None
    else:
        text = f"{report.MARK_BEGIN}\n\n{generated}\n{report.MARK_END}\n"
    write_output(text, str(path))
