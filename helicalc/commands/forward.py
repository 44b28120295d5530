"""Forward flight on the command line: `helicalc forward`, `helicalc power-curve`, `helicalc disc`.

Parse, call helicalc.api.forward, emit with helicalc.render; the physics is
helicalc/theory/forward/ and helicalc/performance/forward.py. Exit codes as for
every command (helicalc/commands/common.py): 3 some point did not converge,
4 no trim (with the reason on stderr), 1 bad input, 2 usage error.
"""

from __future__ import annotations

import json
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
    EXIT_NO_EXTRA,
    FORWARD_PROGRESS_MIN_POINTS,
    PLOT_INSTALL_HINT,
    CollectiveOpt,
    CsvOpt,
    FlightOpt,
    IsaOffsetOpt,
    JsonOpt,
    Progress,
    RotorArg,
    RpmOpt,
    StationsOpt,
    TipLossOpt,
    _choice_of,
    error,
    handles_input_errors,
    header,
    load,
    parse_range,
    summarised_instead_of_table,
)
from helicalc.commands.performance import _finish, _message

forward_app = typer.Typer()

SpeedOpt = typer.Option(None, "--speed", help="Flight speed V [m/s]: a value or a:b[:step].")
ShaftOpt = typer.Option(None, "--shaft-angle",
                        help="Shaft angle alpha_s [deg]: forward tilt from the vertical, positive nose down; "
                             "a value or a:b[:step].")
InflowOpt = typer.Option(None, "--inflow", help="Forward-flight inflow model: uniform, linear or annulus.",
                         callback=_choice_of("forward_inflow"))
FlappingOpt = typer.Option(None, "--flapping", help="Flapping: hinged or none (a rigid, non-flapping blade).",
                           callback=_choice_of("flapping"))
AzimuthsOpt = typer.Option(None, "--azimuths", help="Azimuth stations.")
CyclicLonOpt = typer.Option(None, "--cyclic-lon", help="Longitudinal cyclic theta1s [deg].")
CyclicLatOpt = typer.Option(None, "--cyclic-lat", help="Lateral cyclic theta1c [deg].")
AltitudeOpt = typer.Option(None, "--altitude", help="Pressure altitude [m] (ISA).")

FORWARD_TABLE_KEYS = ("speed_m_s", "advance_ratio", "shaft_angle_deg", "collective_deg", "cyclic_lon_deg",
                      "cyclic_lat_deg", "beta0_deg", "beta1c_deg", "beta1s_deg", "thrust_n", "h_force_n",
                      "power_w", "converged")
GATE_KEYS = ("speed_m_s", "advance_ratio", "inflow_ratio", "shaft_angle_deg", "collective_deg", "cyclic_lon_deg",
             "cyclic_lat_deg", "beta0_deg", "beta1c_deg", "beta1s_deg", "thrust_n", "h_force_n", "y_force_n",
             "torque_nm", "power_w", "ct", "cp", "induced_power_w", "profile_power_w", "advancing_tip_mach",
             "max_retreating_incidence_deg", "parasite_power_w", "tail_rotor_power_w", "power_required_w")
CURVE_TABLE_KEYS = ("speed_m_s", "collective_deg", "cyclic_lon_deg", "shaft_angle_deg", "power_w",
                    "induced_power_w", "profile_power_w", "parasite_power_w", "tail_rotor_power_w",
                    "power_required_w", "advancing_tip_mach", "max_retreating_incidence_deg", "trimmed")


def _columns(keys):
    from helicalc.output.columns import Column
    from helicalc.results import output_columns
    from helicalc.theory.forward import ForwardSolution

    known = {col.key: col for _, col in output_columns(ForwardSolution)}
    extra = {"parasite_power_w": Column("parasite_power_w", "parasite power", "W", ".5g"),
             "tail_rotor_power_w": Column("tail_rotor_power_w", "tail rotor power", "W", ".5g"),
             "power_required_w": Column("power_required_w", "power required", "W", ".5g"),
             "trimmed": Column("trimmed", "trimmed", "", "")}
    return [known.get(k) or extra[k] for k in keys]


def _overrides(rpm, isa_offset, stations, tip_loss, inflow, flapping, azimuths) -> dict:
    """The forward commands' options as helicalc.load's override keywords."""
    from helicalc.commands.common import overrides

    return dict(overrides(None, None, rpm, None, isa_offset, stations, tip_loss, None), forward_inflow=inflow,
                flapping=flapping, azimuths=azimuths)


def _study(rotor, flight, rpm, isa_offset, stations, tip_loss, inflow, flapping, azimuths):
    return load(rotor, flight, rpm=rpm, isa_offset=isa_offset, stations=stations, tip_loss=tip_loss,
                forward_inflow=inflow, flapping=flapping, azimuths=azimuths)


def _batch(name, rotors, work, batch, json_out, csv_out, table_keys) -> None:
    """A forward command's batch: its table and gate keys from the forward-flight columns."""
    run_batch_command(name, rotors, work, batch, json_out, csv_out, _columns(table_keys),
                      gate_keys(_columns(GATE_KEYS)))


def _emit(rows, keys, columns, title, json_out, csv_out) -> None:
    """JSON, CSV or the table, as every command; with --csv FILE and more rows than fit on a
    screen, a short summary on stdout instead of the table (as a long sweep)."""
    from helicalc.output.emit import emit
    from helicalc.output.table import print_row_table

    if emit(rows, rows, keys, json_out, csv_out) and not summarised_instead_of_table(title, len(rows),
                                                                                   csv_out):
        print_row_table(title, rows, columns, sys.stdout)


def _grid_size(grid: dict) -> int:
    """Points of a forward grid: the product of its swept axes' lengths."""
    size = 1
    for key in ("speed_m_s", "shaft_angle_deg", "collective_deg"):
        if grid.get(key) is not None:
            size *= len(grid[key])
    return size


def _title(study, what):
    f = study.forward
    return f"{header(study)}: {what} ({f.inflow.name} inflow, flapping {f.flapping.name}, {f.azimuths} azimuths)"


@forward_app.command()
@handles_input_errors
def forward(
    rotors: list[Path] | None = RotorsArg,
    speed: str | None = SpeedOpt,
    shaft_angle: str | None = ShaftOpt,
    collective: str | None = typer.Option(None, "--collective", help="Collective theta_75 [deg]: a value or "
                                          "a:b[:step] (not with --trim wind-tunnel)."),
    cyclic_lon: float | None = CyclicLonOpt,
    cyclic_lat: float | None = CyclicLatOpt,
    trim: str = typer.Option("none", "--trim", help="none: the controls given; wind-tunnel: collective and "
                             "cyclic for --thrust with zero first-harmonic flapping (hinged) or the collective "
                             "alone (flapping none)."),
    thrust: float | None = typer.Option(None, "--thrust", help="Thrust target [N] of --trim wind-tunnel."),
    inflow: str | None = InflowOpt,
    flapping: str | None = FlappingOpt,
    azimuths: int | None = AzimuthsOpt,
    altitude: float | None = AltitudeOpt,
    flight: Path | None = FlightOpt,
    rpm: float | None = RpmOpt,
    isa_offset: float | None = IsaOffsetOpt,
    stations: int | None = StationsOpt,
    tip_loss: str | None = TipLossOpt,
    json_out: bool = JsonOpt,
    csv_out: str | None = CsvOpt,
    jobs: int | None = JobsOpt,
    fail_fast: bool = FailFastOpt,
    require: list[str] | None = RequireOpt,
    junit: str | None = JunitOpt,
    markdown: str | None = MarkdownOpt,
):
    """The rotor in forward flight: inflow, flapping, forces and power, one row per point.

    Speed, shaft angle and collective take a value or a range a:b[:step] (a grid,
    speed outermost). Conventions: README, "Conventions".
    """
    from helicalc.api.forward import TRIM_CHOICES
    from helicalc.api.forward import forward as solve_forward

    if trim not in TRIM_CHOICES:
        raise typer.BadParameter(f"must be one of {', '.join(TRIM_CHOICES)} (got {trim!r})", param_hint="--trim")
    if trim == "wind-tunnel" and thrust is None:
        raise typer.BadParameter("--trim wind-tunnel needs --thrust N", param_hint="--thrust")
    if trim == "wind-tunnel" and collective is not None:
        raise typer.BadParameter("--trim wind-tunnel finds the collective: leave out --collective",
                                 param_hint="--collective")
    grid = dict(speed_m_s=parse_range(speed, "--speed") if speed is not None else None,
                shaft_angle_deg=parse_range(shaft_angle, "--shaft-angle") if shaft_angle is not None else None,
                collective_deg=parse_range(collective, "--collective") if collective is not None else None,
                cyclic_lon_deg=cyclic_lon, cyclic_lat_deg=cyclic_lat, altitude_m=altitude, trim=trim,
                thrust_n=thrust)
    batch = BatchOptions(jobs, fail_fast, require, junit, markdown)
    if batch.wanted(rotors):
        from helicalc.api import runs

        work = partial(runs.forward, **grid, flight=flight,
                       overrides=_overrides(rpm, isa_offset, stations, tip_loss, inflow, flapping, azimuths))
        _batch("forward", rotors, work, batch, json_out, csv_out, FORWARD_TABLE_KEYS)
        return
    study = _study(single(rotors), flight, rpm, isa_offset, stations, tip_loss, inflow, flapping, azimuths)
    with Progress(_grid_size(grid), FORWARD_PROGRESS_MIN_POINTS) as progress:
        result = solve_forward(study, **grid, progress=progress)
    _emit(result.rows, result.keys, _columns(FORWARD_TABLE_KEYS), _title(study, "forward flight"), json_out,
          csv_out)
    _finish(result, "no wind-tunnel trim")


@forward_app.command("power-curve")
@handles_input_errors
def power_curve(
    rotors: list[Path] | None = RotorsArg,
    speed: str = typer.Option("0:80:5", "--speed", help="Flight speeds V [m/s]: a value or a:b[:step]."),
    weight_kg: float | None = typer.Option(None, "--weight-kg", help="Gross weight [kg] (default: "
                                           "[helicopter] mass_kg)."),
    altitude: float | None = AltitudeOpt,
    vz: float | None = typer.Option(None, "--climb-rate", help="Climb rate [m/s], positive up."),
    inflow: str | None = InflowOpt,
    flapping: str | None = FlappingOpt,
    azimuths: int | None = AzimuthsOpt,
    flight: Path | None = FlightOpt,
    rpm: float | None = RpmOpt,
    isa_offset: float | None = IsaOffsetOpt,
    stations: int | None = StationsOpt,
    tip_loss: str | None = TipLossOpt,
    json_out: bool = JsonOpt,
    csv_out: str | None = CsvOpt,
    jobs: int | None = JobsOpt,
    fail_fast: bool = FailFastOpt,
    require: list[str] | None = RequireOpt,
    junit: str | None = JunitOpt,
    markdown: str | None = MarkdownOpt,
):
    """Power required of the trimmed helicopter against speed, and its characteristic speeds.

    Needs a [helicopter] table (mass_kg, flat_plate_area_m2); with [tail_rotor] and
    [engine] the tail rotor's power, the losses and the power available are added.
    JSON: {"points": [...], "summary": {...}}.
    """
    from helicalc.api.forward import power_curve as solve_curve
    from helicalc.output.files import write_output

    speeds = parse_range(speed, "--speed")
    batch = BatchOptions(jobs, fail_fast, require, junit, markdown)
    if batch.wanted(rotors):
        from helicalc.api import runs

        work = partial(runs.power_curve, speed_m_s=speeds, weight_kg=weight_kg, altitude_m=altitude,
                       climb_rate_m_s=vz, flight=flight,
                       overrides=_overrides(rpm, isa_offset, stations, tip_loss, inflow, flapping, azimuths))
        _batch("power-curve", rotors, work, batch, json_out, csv_out, CURVE_TABLE_KEYS)
        return
    study = _study(single(rotors), flight, rpm, isa_offset, stations, tip_loss, inflow, flapping, azimuths)
    with Progress(len(speeds), FORWARD_PROGRESS_MIN_POINTS) as progress:
        result, summary = solve_curve(study, speeds, weight_kg, altitude, vz, progress=progress)
    if json_out:
        write_output(json.dumps({"points": result.rows, "summary": summary}, indent=2) + "\n", "-")
    else:
        _emit(result.rows, result.keys, _columns(CURVE_TABLE_KEYS), _title(study, "power curve (trimmed)"),
              False, csv_out)
    from helicalc.api.runs import power_curve_summary_line

    _message(power_curve_summary_line(summary))
    _finish(result, "no trim")


@forward_app.command()
@handles_input_errors
def disc(
    rotor: Path | None = RotorArg,
    speed: str = typer.Option(..., "--speed", help="Flight speed V [m/s] (a value or a short range)."),
    trim: str = typer.Option("helicopter", "--trim", help="helicopter: the propulsive trim of [helicopter]; "
                             "wind-tunnel: --thrust; none: the controls given."),
    thrust: float | None = typer.Option(None, "--thrust", help="Thrust target [N] of --trim wind-tunnel."),
    weight_kg: float | None = typer.Option(None, "--weight-kg", help="Gross weight [kg] of --trim helicopter."),
    shaft_angle: float | None = typer.Option(None, "--shaft-angle", help="Shaft angle [deg] (--trim none, "
                                             "wind-tunnel)."),
    collective: float | None = CollectiveOpt,
    cyclic_lon: float | None = CyclicLonOpt,
    cyclic_lat: float | None = CyclicLatOpt,
    altitude: float | None = AltitudeOpt,
    inflow: str | None = InflowOpt,
    flapping: str | None = FlappingOpt,
    azimuths: int | None = AzimuthsOpt,
    flight: Path | None = FlightOpt,
    rpm: float | None = RpmOpt,
    stations: int | None = StationsOpt,
    tip_loss: str | None = TipLossOpt,
    plot: Path | None = typer.Option(None, "--plot", help="Draw the map as a polar contour plot to FILE.png "
                                     "(needs the plot extra)."),
    json_out: bool = JsonOpt,
    csv_out: str | None = CsvOpt,
):
    """The disc map over (azimuth, r/R): incidence, Mach number, C_L, reversed flow and stall.

    The picture of the lecture notes' Fig. 9: retreating-blade stall starts near the
    tip at 270-300 deg azimuth and spreads with speed. One row per element; a table
    on a terminal summarises each speed instead.
    """
    from helicalc.api.forward import DISC_COLUMNS
    from helicalc.api.forward import disc as disc_map
    from helicalc.output.columns import Column
    from helicalc.output.emit import emit
    from helicalc.output.table import print_row_table

    if trim not in ("none", "wind-tunnel", "helicopter"):
        raise typer.BadParameter(f"must be one of none, wind-tunnel, helicopter (got {trim!r})", param_hint="--trim")
    if trim == "wind-tunnel" and thrust is None:
        raise typer.BadParameter("--trim wind-tunnel needs --thrust N", param_hint="--thrust")
    if plot is not None:
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            error(PLOT_INSTALL_HINT)
            raise typer.Exit(EXIT_NO_EXTRA) from None
    study = _study(rotor, flight, rpm, None, stations, tip_loss, inflow, flapping, azimuths)
    rows, points, solution = disc_map(study, parse_range(speed, "--speed"), trim=trim, thrust_n=thrust,
                                      weight_kg=weight_kg, shaft_angle_deg=shaft_angle, collective_deg=collective,
                                      cyclic_lon_deg=cyclic_lon, cyclic_lat_deg=cyclic_lat, altitude_m=altitude)
    keys = [k for k, _ in DISC_COLUMNS]
    if plot is not None:
        from helicalc.commands.disc_plot import plot_disc

        plot_disc(solution, plot)
    if json_out or csv_out is not None:
        emit(rows, rows, keys, json_out, csv_out)
    if not json_out and csv_out != "-":
        columns = [Column("speed_m_s", "speed", "m/s", ".4g"),
                   Column("advance_ratio", "mu", "-", ".4f"),
                   Column("stalled_share", "stalled share of disc", "-", ".3f"),
                   Column("reversed_share", "reversed-flow share", "-", ".3f"),
                   Column("max_retreating_incidence_deg", "max retreating alpha", "deg", ".4g"),
                   Column("advancing_tip_mach", "advancing tip Mach", "-", ".4f"),
                   Column("converged", "converged", "", "")]
        shown = []
        for point in points:
            mine = [r for r in rows if r["speed_m_s"] == point["speed_m_s"]]
            n = max(len(mine), 1)
            shown.append(dict(point, stalled_share=sum(r["stalled"] for r in mine) / n if mine else None,
                              reversed_share=sum(r["reversed_flow"] for r in mine) / n if mine else None))
        print_row_table(_title(study, "disc map"), shown, columns, sys.stdout)
    bad = sum(not p["converged"] for p in points)
    if bad:
        from helicalc.commands.common import EXIT_NO_SOLUTION, EXIT_NOT_CONVERGED

        what = "have no trim" if trim != "none" else "did not converge"
        _message(f"{'error' if trim != 'none' else 'warning'}: {bad} of {len(points)} speed(s) {what}; "
                 "no map for them")
        raise typer.Exit(EXIT_NO_SOLUTION if trim != "none" else EXIT_NOT_CONVERGED)
