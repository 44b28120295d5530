"""Trim, hover ceiling, autorotation and design checks: the command-line side.

Commands (merged at the top level: `helicalc trim`, `helicalc ceiling`,
`helicalc autorotation`, `helicalc check`): parse, call helicalc.api.performance,
emit with helicalc.render. The physics is in helicalc/performance/.

Exit codes, as for every command (helicalc/commands/common.py): 0 success;
1 bad input; 2 usage error; 3 some point did not converge; 4 no solution: the
rotor cannot do what was asked at some point (no collective up to stall
lifts the weight, the tail rotor cannot balance the torque, no hover at the
lowest altitude, no ceiling in the altitude range, no autorotation down to
the deepest descent searched). Every point is still written (blank cells,
null in JSON, with its status); 3 wins over 4 when both occur.
"""

from __future__ import annotations

import math
import sys
from functools import partial
from pathlib import Path

import typer

from helicalc.commands.batch import (
    BatchOptions,
    FailFastOpt,
    JobsOpt,
    JunitOpt,
    MarkdownOpt,
    RequireOpt,
    RotorsArg,
    gate_keys,
    run_batch_command,
    single,
)
from helicalc.commands.common import (
    EXIT_NO_SOLUTION,
    EXIT_NOT_CONVERGED,
    CollectiveOpt,
    CsvOpt,
    FlightOpt,
    IsaOffsetOpt,
    JsonOpt,
    RpmOpt,
    StationsOpt,
    SwirlOpt,
    TipLossOpt,
    handles_input_errors,
    header,
    load,
    overrides,
    parse_range,
)

performance_app = typer.Typer()

WeightOpt = typer.Option(..., "--weight-kg", help="Gross weight [kg]: a value or a:b[:step].", show_default=False)
DownloadOpt = typer.Option(
    0.0, "--download",
    help="Download fraction f: the rotor lifts the weight times (1 + f), e.g. 0.03 for the fuselage "
         "download in hover.",
)


# ----------------------------------------------------------------------------- helpers

def _message(text: str) -> None:
    from helicalc.output.streams import message

    message(text)


def _ranges(**texts) -> dict:
    """Parsed ranges of the options given (None: not given), keyed by grid key."""
    names = {"weight_kg": "--weight-kg", "altitude_m": "--altitude", "climb_rate_m_s": "--vz",
             "collective_deg": "--collective"}
    return {key: parse_range(text, names[key]) if text is not None else None for key, text in texts.items()}


def _rpm(omega):
    return float(omega) * 30.0 / math.pi


def _write(rows, keys, columns, title, json_out, csv_out, single_ok=None):
    """JSON (a list of rows) or CSV as asked; the table unless stdout carries data.
    single_ok: for one point, print the quantity table only when True."""
    from helicalc.output.emit import emit
    from helicalc.output.table import print_quantity_table, print_row_table

    # the empirical flag only matters when some point used the vortex-ring curve
    columns = [c for c in columns if c.key != "empirical" or any(r.get("empirical") for r in rows)]
    if not emit(rows, rows, keys, json_out, csv_out):
        return
    if len(rows) == 1 and single_ok is not None:
        if single_ok:
            print_quantity_table(title, rows[0], columns, sys.stdout)
        return
    print_row_table(title, rows, columns, sys.stdout)


def _finish(result, what: str) -> None:
    """The explanations, summary messages and the exit code (3 wins over 4)."""
    for line in result.explanations:
        _message(f"error: {line}")
    total = len(result.rows)
    if result.not_converged:
        _message(f"warning: {result.not_converged} of {total} point(s) did not converge; "
                 "their values are left blank (null in JSON)")
        raise typer.Exit(EXIT_NOT_CONVERGED)
    if result.no_solution:
        if total > 1:
            _message(f"error: {result.no_solution} of {total} point(s) have no solution ({what}); "
                     "their values are left blank (null in JSON), their status says why")
        raise typer.Exit(EXIT_NO_SOLUTION)


def _batch(name: str, rotors, work, batch, json_out, csv_out, table_keys) -> None:
    """A performance command's batch: its table columns and gate keys from the performance
    columns (render.PERFORMANCE_COLUMNS)."""
    from helicalc.output.columns import PERFORMANCE_COLUMNS, performance_columns

    run_batch_command(name, rotors, work, batch, json_out, csv_out, performance_columns(table_keys),
                      gate_keys(PERFORMANCE_COLUMNS.values()))


# ----------------------------------------------------------------------------- trim

TRIM_TABLE_KEYS = ("status", "collective_deg", "power_w", "figure_of_merit", "tail_rotor_collective_deg",
                   "tail_rotor_power_w", "power_required_w", "power_margin_w")


@performance_app.command()
@handles_input_errors
def trim(
    rotors: list[Path] | None = RotorsArg,
    weight_kg: str = WeightOpt,
    altitude: str | None = typer.Option(None, "--altitude", help="Altitudes [m] (ISA): a value or a:b[:step]."),
    vz: str | None = typer.Option(None, "--vz", help="Climb rates [m/s], positive up: a value or a:b[:step]."),
    download: float = DownloadOpt,
    flight: Path | None = FlightOpt,
    rpm: float | None = RpmOpt,
    isa_offset: float | None = IsaOffsetOpt,
    stations: int | None = StationsOpt,
    tip_loss: str | None = TipLossOpt,
    swirl: bool | None = SwirlOpt,
    json_out: bool = JsonOpt,
    csv_out: str | None = CsvOpt,
    jobs: int | None = JobsOpt,
    fail_fast: bool = FailFastOpt,
    require: list[str] | None = RequireOpt,
    junit: str | None = JunitOpt,
    markdown: str | None = MarkdownOpt,
):
    """Collective, power, torque and figure of merit at which thrust = weight x (1 + download).

    Weight, altitude and climb rate take a value or a range a:b[:step] (a grid,
    weight outermost). With a [tail_rotor] table the tail rotor is trimmed to
    balance the main-rotor torque and its power added; with an [engine] table
    the power required at the engine is compared with the power available.
    Exit code 4 when no collective up to stall lifts the weight (or the tail
    rotor cannot balance the torque); the point's status says which.
    """
    from helicalc.api import performance, runs
    from helicalc.output.columns import performance_columns

    axes = _ranges(weight_kg=weight_kg, altitude_m=altitude, climb_rate_m_s=vz)
    swept = [k for k in ("weight_kg", "altitude_m", "climb_rate_m_s") if axes[k] is not None and len(axes[k]) > 1]
    batch = BatchOptions(jobs, fail_fast, require, junit, markdown)
    if batch.wanted(rotors):
        work = partial(runs.trim, weight_kg=axes["weight_kg"], altitude_m=axes["altitude_m"],
                       climb_rate_m_s=axes["climb_rate_m_s"], download_fraction=download, flight=flight,
                       overrides=overrides(None, None, rpm, None, isa_offset, stations, tip_loss, swirl))
        table = ["weight_kg"] + [k for k in swept if k != "weight_kg"] + list(TRIM_TABLE_KEYS)
        _batch("trim", rotors, work, batch, json_out, csv_out, table)
        return
    study = load(single(rotors), flight, None, None, rpm, None, isa_offset, stations, tip_loss, swirl)
    result = performance.trim(study, axes["weight_kg"], axes["altitude_m"], axes["climb_rate_m_s"], download)
    rows, keys = result.rows, result.keys
    if len(rows) == 1:
        columns = [c for c in performance_columns(keys) if c.key not in ("converged",)]
        r = rows[0]
        title = (f"trim: {header(study)}\nweight {r['weight_kg']:g} kg (download {r['download_fraction']:g}), "
                 f"altitude {r['altitude_m']:g} m, climb rate {r['climb_rate_m_s']:g} m/s, {r['rpm']:.6g} rpm")
    else:
        table = ["weight_kg"] + [k for k in swept if k != "weight_kg"] + [k for k in TRIM_TABLE_KEYS if k in keys]
        columns = performance_columns(table)
        title = f"trim: {header(study)}"
    _write(rows, keys, columns, title, json_out, csv_out,
           single_ok=rows[0]["status"] == "trimmed" if len(rows) == 1 else None)
    _finish(result, "no trim below stall, main or tail rotor")


# ----------------------------------------------------------------------------- ceiling

CEILING_TABLE_KEYS = ("weight_kg", "status", "ceiling_m", "collective_deg", "power_w", "tail_rotor_power_w",
                      "power_required_w", "power_available_w")

@performance_app.command()
@handles_input_errors
def ceiling(
    rotors: list[Path] | None = RotorsArg,
    weight_kg: str = WeightOpt,
    vz: float = typer.Option(0.0, "--vz", help="Climb rate [m/s]: 0 for the hover ceiling, > 0 for the "
                                               "altitude where that vertical climb is just possible."),
    download: float = DownloadOpt,
    flight: Path | None = FlightOpt,
    rpm: float | None = RpmOpt,
    isa_offset: float | None = IsaOffsetOpt,
    stations: int | None = StationsOpt,
    tip_loss: str | None = TipLossOpt,
    swirl: bool | None = SwirlOpt,
    json_out: bool = JsonOpt,
    csv_out: str | None = CsvOpt,
    jobs: int | None = JobsOpt,
    fail_fast: bool = FailFastOpt,
    require: list[str] | None = RequireOpt,
    junit: str | None = JunitOpt,
    markdown: str | None = MarkdownOpt,
):
    """Hover ceiling out of ground effect: the altitude where power required meets power available.

    Needs an [engine] table; a [tail_rotor] table adds the tail rotor's power.
    In-ground-effect hover is left out. The weight takes a value or a range.
    Exit code 4 when there is no ceiling in 0 to 20000 m (no hover at sea
    level, or power to spare at 20000 m).
    """
    from helicalc.api import performance, runs
    from helicalc.output.columns import performance_columns

    weights = _ranges(weight_kg=weight_kg)["weight_kg"]
    batch = BatchOptions(jobs, fail_fast, require, junit, markdown)
    if batch.wanted(rotors):
        work = partial(runs.ceiling, weight_kg=weights, download_fraction=download, flight=flight,
                       overrides=overrides(None, vz, rpm, None, isa_offset, stations, tip_loss, swirl))
        _batch("ceiling", rotors, work, batch, json_out, csv_out, CEILING_TABLE_KEYS)
        return
    study = load(single(rotors), flight, None, vz, rpm, None, isa_offset, stations, tip_loss, swirl)
    result = performance.ceiling(study, weights, download)
    rows, keys = result.rows, result.keys
    f, engine = study.flight, study.engine
    title = (f"hover ceiling, out of ground effect: {header(study)}\n"
             f"climb rate {f.climb_rate:g} m/s, {_rpm(f.omega):.6g} rpm, ISA{f.isa_offset:+g} K, "
             f"engine {engine.name} ({engine.sea_level_power / 1000:g} kW at sea level)")
    if len(rows) == 1:
        columns = [c for c in performance_columns(keys) if c.key not in ("converged", "climb_rate_m_s")]
    else:
        columns = performance_columns(k for k in CEILING_TABLE_KEYS if k != "tail_rotor_power_w" or k in keys)
    _write(rows, keys, columns, title, json_out, csv_out,
           single_ok=rows[0]["ceiling_m"] is not None if len(rows) == 1 else None)
    _finish(result, "no ceiling in 0 to 20000 m")


# ----------------------------------------------------------------------------- autorotation

@performance_app.command()
@handles_input_errors
def autorotation(
    rotors: list[Path] | None = RotorsArg,
    collective: str | None = typer.Option(
        None, "--collective",
        help="Collectives theta_75 [deg]: a value or a:b[:step] (default: the file's [flight] collective; "
             "autorotation is flown at 0 to 3 deg, notes' design table)."),
    altitude: str | None = typer.Option(None, "--altitude", help="Altitudes [m] (ISA): a value or a:b[:step]."),
    flight: Path | None = FlightOpt,
    rpm: float | None = RpmOpt,
    isa_offset: float | None = IsaOffsetOpt,
    stations: int | None = StationsOpt,
    tip_loss: str | None = TipLossOpt,
    swirl: bool | None = SwirlOpt,
    json_out: bool = JsonOpt,
    csv_out: str | None = CsvOpt,
    jobs: int | None = JobsOpt,
    fail_fast: bool = FailFastOpt,
    require: list[str] | None = RequireOpt,
    junit: str | None = JunitOpt,
    markdown: str | None = MarkdownOpt,
):
    """Steady vertical autorotation: the descent rate at which the rotor needs no power.

    For each collective (and altitude) the climb rate V_z < 0 where the rotor
    power is zero, and the thrust there (the weight it carries). Exit code 4
    when the power stays positive down to V_z = -0.35 Omega R.
    """
    from helicalc.api import performance, runs
    from helicalc.output.columns import performance_columns

    axes = _ranges(collective_deg=collective, altitude_m=altitude)
    several_altitudes = axes["altitude_m"] is not None and len(axes["altitude_m"]) > 1
    table = (["collective_deg"] + (["altitude_m"] if several_altitudes else [])
             + ["status", "descent_rate_m_s", "vz_over_vh", "supported_weight_kg", "power_w", "flow_state",
                "empirical"])
    batch = BatchOptions(jobs, fail_fast, require, junit, markdown)
    if batch.wanted(rotors):
        work = partial(runs.autorotation, collective_deg=axes["collective_deg"], altitude_m=axes["altitude_m"],
                       flight=flight, overrides=overrides(None, None, rpm, None, isa_offset, stations, tip_loss,
                                                          swirl))
        _batch("autorotation", rotors, work, batch, json_out, csv_out, table)
        return
    study = load(single(rotors), flight, None, None, rpm, None, isa_offset, stations, tip_loss, swirl)
    result = performance.autorotation(study, axes["collective_deg"], axes["altitude_m"])
    rows, keys = result.rows, result.keys
    title = (f"vertical autorotation: {header(study)}\n{_rpm(study.flight.omega):.6g} rpm, "
             f"ISA{study.flight.isa_offset:+g} K")
    if len(rows) == 1:
        columns = [c for c in performance_columns(keys) if c.key not in ("converged",)]
    else:
        columns = performance_columns(table)
    _write(rows, keys, columns, title, json_out, csv_out,
           single_ok=rows[0]["climb_rate_m_s"] is not None if len(rows) == 1 else None)
    for note in result.notes:
        _message(note)
    _finish(result, "power positive down to V_z = -0.35 Omega R")


# ----------------------------------------------------------------------------- design checks

@performance_app.command()
@handles_input_errors
def check(
    rotors: list[Path] | None = RotorsArg,
    weight_kg: float | None = typer.Option(
        None, "--weight-kg", help="Gross weight [kg]: check at the hover trim for it (default: hover at the "
                                  "file's collective)."),
    flight: Path | None = FlightOpt,
    collective: float | None = CollectiveOpt,
    rpm: float | None = RpmOpt,
    altitude: float | None = typer.Option(None, "--altitude", help="Pressure altitude [m] (ISA)."),
    isa_offset: float | None = IsaOffsetOpt,
    stations: int | None = StationsOpt,
    tip_loss: str | None = TipLossOpt,
    swirl: bool | None = SwirlOpt,
    json_out: bool = JsonOpt,
    csv_out: str | None = CsvOpt,
    fail_on: str | None = typer.Option(None, "--fail-on", metavar="warning",
                                       help="warning: exit 6 when a design check is outside its typical range "
                                            "(a batch gate)."),
    jobs: int | None = JobsOpt,
    fail_fast: bool = FailFastOpt,
    junit: str | None = JunitOpt,
    markdown: str | None = MarkdownOpt,
):
    """Compare the rotor and its hover condition with the notes' design-features table.

    Disc loading, blades, planform, twist, collective, tip speed, tip Mach
    number, operating C_L, power loading and solidity; the values outside the
    typical ranges are also printed on stderr. Exit code 0 whatever the
    checks say (they are advice), unless --fail-on warning: then 6 when one is
    outside; 3 if the hover did not converge, 4 if no collective up to stall
    lifts --weight-kg. Several rotors: a batch.
    """
    from helicalc.api import performance, runs
    from helicalc.output.columns import DESIGN_CHECK_COLUMNS, Column
    from helicalc.output.emit import emit
    from helicalc.output.table import print_row_table

    if fail_on not in (None, "warning"):
        raise typer.BadParameter(f"must be warning (got {fail_on!r})", param_hint="--fail-on")
    batch = BatchOptions(jobs, fail_fast, None, junit, markdown, fail_on_warning=fail_on == "warning")
    if batch.wanted(rotors):
        work = partial(runs.check, weight_kg=weight_kg, flight=flight,
                       overrides=overrides(None if weight_kg is not None else collective, 0.0, rpm, altitude,
                                           isa_offset, stations, tip_loss, swirl))
        columns = [Column("reference", "reference", "", "") if c.key == "source" else c
                   for c in DESIGN_CHECK_COLUMNS]
        run_batch_command("check", rotors, work, batch, json_out, csv_out, columns, [])
        return
    study = load(single(rotors), flight, None if weight_kg is not None else collective, 0.0, rpm, altitude, isa_offset,
                 stations, tip_loss, swirl)
    result = performance.check(study, weight_kg)
    if result.status != "ok":
        if result.status == "not converged" and weight_kg is None:
            _message(f"warning: {result.reason}; nothing to check")
        else:
            _message(f"error: {result.reason}; nothing to check")
        raise typer.Exit(EXIT_NOT_CONVERGED if result.status == "not converged" else EXIT_NO_SOLUTION)
    rows, keys = result.rows, performance.CHECK_KEYS
    f = study.flight
    if emit(runs.check_document(study, result), rows, keys, json_out, csv_out):
        title = (f"design check: {header(study)}\n{result.condition}, altitude {f.altitude:g} m, "
                 f"{_rpm(f.omega):.6g} rpm; {result.outside} of {len(rows)} outside the typical ranges")
        print_row_table(title, rows, DESIGN_CHECK_COLUMNS, sys.stdout)
    for line in result.warnings:
        _message(f"warning: {line}")
