"""What every command shares: exit codes, error handling, common options, loading, ranges, progress.

The exit codes and the rules of the command line (the README's exit-code paragraph):

- 2, usage error: the command line cannot be read as written: an unknown option, a missing
  or conflicting one, text that is not of the option's type (not a number, not a range
  a:b[:step] with step > 0, end >= start and at most MAX_GRID_POINTS points, not one of the
  option's names). One line on stderr naming the option.
- 1, bad input: a value that reads as its type but is not allowed (not finite, outside its
  limits: check_option, or the files' limits in helicalc.config), a file that cannot be
  read or used, output that cannot be written (a full disk, a closed stdout). One line on
  stderr naming the file or the option, the limits and the value.
- 6, a gate failed: a record breaks a --require gate (or `check --fail-on warning` finds a
  design check outside its typical range); the records failing are listed on stderr.
- A batch (several rotors, helicalc/commands/batch.py) ends with the worst code of its
  rotors, in the order of EXIT_SEVERITY: bad input, not converged, no solution, a gate.
- EXIT_BROKEN_PIPE: stdout's reader went away (``helicalc ... | head``): the command ends
  quietly, in every output mode (table, JSON, CSV), as a Unix tool killed by SIGPIPE.
- EXIT_INTERRUPTED: Ctrl-C (SIGINT), quietly; a file being written is removed.
- A closed or failing stderr is not an error: its messages are dropped.
"""

from __future__ import annotations

import functools
import math
import sys

import typer

EXIT_BAD_INPUT = 1  # bad input: one line on stderr naming the file (or option), the key and what is allowed
EXIT_USAGE = 2  # usage error (typer raises it; named here for the list)
EXIT_NOT_CONVERGED = 3  # some operating points did not converge (all still written, flagged)
EXIT_NO_SOLUTION = 4  # trim/ceiling/autorotation: no solution; validate: a case outside its tolerance
EXIT_NO_EXTRA = 5  # an optional extra is missing (--plot without matplotlib)
EXIT_GATE_FAILED = 6  # a --require gate (or check --fail-on warning) failed for some record
EXIT_INTERRUPTED = 130  # 128 + SIGINT: Ctrl-C, quietly (the shell's status of an interrupted tool)
EXIT_BROKEN_PIPE = 141  # 128 + SIGPIPE: stdout's reader went away, quietly (as cat or grep end there)
EXIT_SEVERITY = (EXIT_BAD_INPUT, EXIT_NOT_CONVERGED, EXIT_NO_SOLUTION, EXIT_GATE_FAILED)
"""The exit codes of a batch's rotors, worst first: the code of the batch is the first of these
that some rotor has (0 when none)."""
PLOT_INSTALL_HINT = "--plot needs matplotlib: pip install 'helicalc[plot]'"
PROGRESS_MIN_POINTS = 500  # sweeps at least this long show a progress bar on a terminal
FORWARD_PROGRESS_MIN_POINTS = 50  # forward-flight points cost about a hundred axial ones


def error(text: str) -> None:
    """An error for people, one line on stderr (control characters escaped; see render.message)."""
    from helicalc.output.streams import message

    message(f"error: {text}")


def handles_input_errors(fn):
    """Turn bad-input exceptions into one line on stderr and exit code 1."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        from helicalc.airfoil.readers import PolarFileError
        from helicalc.config import ConfigError
        from helicalc.output.files import OutputError

        if kwargs.get("json_out") and kwargs.get("csv_out") == "-":
            raise typer.BadParameter("--json and --csv - both write to stdout: choose one", param_hint="--csv")
        try:
            return fn(*args, **kwargs)
        except (ConfigError, PolarFileError, OutputError) as exc:
            error(input_error_text(exc))
            raise typer.Exit(EXIT_BAD_INPUT) from None

    return wrapper


def input_error_text(exc: Exception) -> str:
    """The one line of a bad-input exception: the file (or, for an override or a grid value,
    the option that gave it), the key and what is allowed."""
    from helicalc.config import ConfigError

    if isinstance(exc, ConfigError) and exc.path is None:
        return f"command line: {option_name(exc.key)}: {exc.message}"
    return str(exc)


def worst_exit(codes) -> int:
    """The exit code of a batch: the worst of its rotors' codes (EXIT_SEVERITY), else 0."""
    codes = set(codes)
    return next((code for code in EXIT_SEVERITY if code in codes), 0)


# ----------------------------------------------------------------------------- shared options

OPTION_NAMES = {
    "collective_deg": "--collective", "climb_rate_m_s": "--vz", "altitude_m": "--altitude",
    "isa_offset_c": "--isa-offset", "rpm": "--rpm", "stations": "--stations", "tip_loss": "--tip-loss",
    "swirl": "--swirl", "weight_kg": "--weight-kg", "download_fraction": "--download",
    "speed_m_s": "--speed", "shaft_angle_deg": "--shaft-angle", "cyclic_lon_deg": "--cyclic-lon",
    "cyclic_lat_deg": "--cyclic-lat", "thrust_n": "--thrust", "forward_inflow": "--inflow",
    "flapping": "--flapping", "azimuths": "--azimuths", "trim": "--trim",
}
"""The command-line option of each override and grid key (error messages name the option)."""


def option_name(key: str | None) -> str | None:
    """The option that gives an override or grid key (the key itself if none does)."""
    return OPTION_NAMES.get(key, key) if key else key


def _choice_of(kind: str):
    """A typer callback accepting only the registry's names of a kind of model (usage error); the
    registry is read when a value is given, not when the command line is built."""

    def check(value):
        if value is None:
            return value
        from helicalc import models

        names = models.choices(kind)
        if value not in names:
            raise typer.BadParameter(f"must be one of {', '.join(names)} (got {value!r})")
        return value

    return check


def _tip_loss_help() -> str:
    from helicalc import models

    return f"Tip loss model: {' or '.join(models.choices('tip_loss'))}."


RotorArg = typer.Argument(None, help="Rotor TOML file, or the name of a bundled rotor (helicalc configs); "
                          "default: the bundled generic light-helicopter rotor.",
                          show_default=False, readable=False)
FlightOpt = typer.Option(None, "--flight", help="Flight TOML file overriding the rotor file's [flight].",
                         readable=False)
CollectiveOpt = typer.Option(None, "--collective", help="Collective pitch theta_75 [deg].")
RpmOpt = typer.Option(None, "--rpm", help="Rotor speed [rpm].")
AltitudeOpt = typer.Option(None, "--altitude", help="Pressure altitude [m] (ISA).")
IsaOffsetOpt = typer.Option(None, "--isa-offset", help="ISA temperature offset [K], e.g. 20 for ISA+20.")
StationsOpt = typer.Option(None, "--stations", help="Blade stations (equal annuli).")
TipLossOpt = typer.Option(None, "--tip-loss", help=_tip_loss_help(), callback=_choice_of("tip_loss"))
SwirlOpt = typer.Option(None, "--swirl/--no-swirl", help="Include swirl (rotational induced velocity).", show_default=False)
JsonOpt = typer.Option(False, "--json", help="Write JSON to stdout instead of a table.")
CsvOpt = typer.Option(None, "--csv", help="Write CSV to PATH ('-' for stdout).", metavar="PATH")


def overrides(collective=None, vz=None, rpm=None, altitude=None, isa_offset=None, stations=None,
              tip_loss=None, swirl=None) -> dict:
    """The command line's options (None: not given) as helicalc.load's override keywords."""
    return dict(collective_deg=collective, climb_rate_m_s=vz, altitude_m=altitude, isa_offset_c=isa_offset,
                rpm=rpm, stations=stations, tip_loss=tip_loss, swirl=swirl)


def load(rotor, flight, collective=None, vz=None, rpm=None, altitude=None, isa_offset=None,
         stations=None, tip_loss=None, swirl=None, **more):
    """helicalc.load with the command line's options (None: not given; more: other override
    keys of helicalc.load); warnings to stderr."""
    from helicalc.api import load as load_study

    study = load_study(None if rotor is None else str(rotor), flight,
                       **overrides(collective, vz, rpm, altitude, isa_offset, stations, tip_loss, swirl), **more)
    for note in study.warnings:
        warn(note)
    return study


def bad_value(option: str, message: str) -> Exception:
    """The exception for a command-line value that reads as its type but is not allowed: bad
    input (exit 1), one line "command line: OPTION: MESSAGE" (handles_input_errors). Raise it."""
    from helicalc.config import ConfigError

    return ConfigError(None, option, message)


def _limits_text(gt, ge, lt, le) -> str:
    words = [f"{sign} {float(bound)!r}" for sign, bound in ((">", gt), (">=", ge), ("<", lt), ("<=", le))
             if bound is not None]
    return " and ".join(words)


def check_option(value, option: str, *, gt=None, ge=None, lt=None, le=None):
    """value (a number, a list of numbers, or None for not given) against the option's
    limits: a number that is not finite or lies outside them is bad input (bad_value, exit 1)
    naming the option, the limits and the value, in the words of the files' limits
    ("must be > 0 (got 0.0)"). Returns value. The one check of every command-line number
    that has no key in the files (those are checked by helicalc.config, with the same words)."""
    if value is None:
        return value
    for x in value if isinstance(value, (list, tuple)) else (value,):
        if not math.isfinite(x):
            raise bad_value(option, f"must be a finite number (got {x!r})")
        if ((gt is not None and not x > gt) or (ge is not None and not x >= ge)
                or (lt is not None and not x < lt) or (le is not None and not x <= le)):
            raise bad_value(option, f"must be {_limits_text(gt, ge, lt, le)} (got {x!r})")
    return value


def check_limits(**values) -> None:
    """Command-line values of keys the files also have (the grid keys, weight_kg,
    download_fraction; a number or a list, None for not given) against the files' limits
    (helicalc.config.schema.PerformanceGrid), for the commands that do not pass them to
    helicalc.api: bad input naming the option, in the same words."""
    from pydantic import ValidationError

    from helicalc.config import first_error
    from helicalc.config.schema import PerformanceGrid

    given = {key: [float(x) for x in (v if isinstance(v, (list, tuple)) else [v])]
             for key, v in values.items() if v is not None}
    try:
        PerformanceGrid.model_validate(given)
    except ValidationError as exc:
        key, message = first_error(exc, PerformanceGrid)
        raise bad_value(option_name(key.split("[")[0]), message) from None


def parse_range(text: str, name: str) -> list[float]:
    """'a:b[:step]' (inclusive, default step 1) or a single value (helicalc.config.parse_range).
    Text that is not a range (not numbers, more parts, step <= 0, end below start, too many
    points) is a usage error naming the option; numbers that are not finite are bad input,
    as they are in every option that takes one number (check_option)."""
    from helicalc.config.schema import RangeSyntaxError
    from helicalc.config.schema import parse_range as parse

    parts = text.split(":")
    try:
        numbers = [float(p) for p in parts]
    except ValueError:
        numbers = None
    if numbers is not None and len(numbers) <= 3:
        check_option(numbers, name)
    try:
        return parse(text)
    except RangeSyntaxError as exc:
        raise typer.BadParameter(str(exc), param_hint=name) from None


def check_grid_size(axes: dict, what: str = "sweep") -> int:
    """The number of grid points; a usage error above helicalc.config.MAX_GRID_POINTS."""
    from helicalc.config.schema import MAX_GRID_POINTS

    total = math.prod(len(v) for v in axes.values())
    if total > MAX_GRID_POINTS:
        raise typer.BadParameter(f"the grid has {total} points, more than {MAX_GRID_POINTS}", param_hint=what)
    return total


def warn(text: str) -> None:
    """A warning for people, on stderr (render.message)."""
    from helicalc.output.streams import message

    message(f"warning: {text}")


def header(case) -> str:
    """The rotor on one line, its name and airfoil as echoed safely (render.printable)."""
    from helicalc.output.streams import printable

    r = case.rotor
    return f"{printable(r.name)} ({r.blades} blades, R = {r.radius:g} m, airfoil {printable(case.airfoil_label)})"


def flight_summary(case, climb_rate=None) -> str:
    f = case.flight
    vz = f.climb_rate if climb_rate is None else climb_rate
    collective = "" if f.collective is None else f"collective {math.degrees(f.collective):g} deg, "
    return (f"{collective}{f.omega * 30 / math.pi:.6g} rpm, "
            f"climb rate {vz:g} m/s, altitude {f.altitude:g} m")


def method_summary(result) -> str:
    """How a result was computed, on one line (the model keys of its rows)."""
    swirl = "on" if result.swirl else "off"
    re = result.section_reynolds
    polar_re = result.polar_reynolds
    text = (f"BEMT: {result.stations} stations, tip loss {result.tip_loss}, root loss {result.root_loss}, "
            f"swirl {swirl}, contraction ratio {result.contraction_ratio:.4g}, inflow {result.inflow}; "
            f"polar {result.airfoil}, compressibility {result.compressibility}")
    if len(re) == 1:
        text += f", Re {re[0]:.3g} at 0.75 R"
        if math.isfinite(polar_re[0]) and polar_re[0] != re[0]:
            text += f" (table at {polar_re[0]:.3g})"
    return text


def warn_all(notes) -> None:
    """Each note as a warning on stderr."""
    for note in notes:
        warn(note)


def report_unconverged(rows=None, bad: int | None = None, total: int | None = None) -> int:
    """Say how many points did not converge (from rows, or the counts bad of total); the exit
    code (EXIT_NOT_CONVERGED when some did not, else 0)."""
    if rows is not None:
        bad, total = sum(1 for r in rows if not r["converged"]), len(rows)
    if not bad:
        return 0
    from helicalc.output.streams import message

    message(f"warning: {bad} of {total} operating point(s) did not converge; "
            "their values are left blank (null in JSON)")
    return EXIT_NOT_CONVERGED


SCREENFUL_POINTS = 50  # rows of a table off a terminal; at a terminal, its height


def screenful() -> int:
    """How many table rows fit on the screen: the terminal's height less the table's frame,
    or SCREENFUL_POINTS when stdout is not a terminal. With --csv FILE, a sweep or a batch
    with more rows prints a summary instead of the table."""
    import os

    try:
        if sys.stdout.isatty():
            return max(10, os.get_terminal_size(sys.stdout.fileno()).lines - 8)
    except (OSError, ValueError):
        pass
    return SCREENFUL_POINTS


def summarised_instead_of_table(title: str, records: int, csv_out: str | None) -> bool:
    """With --csv FILE and more records than fit on a screen (screenful), the title, the count
    and where the data went on stdout instead of the table; True when it was printed."""
    if csv_out in (None, "-") or records <= screenful():
        return False
    from helicalc.output.streams import message_out

    message_out(f"{title}\n{records} records; written to {csv_out}")
    return True


class Progress:
    """A rich progress bar on stderr, only at a terminal and only for long sweeps."""

    def __init__(self, total: int, min_points: int = PROGRESS_MIN_POINTS):
        self.bar = None
        if total >= min_points and sys.stderr is not None and sys.stderr.isatty():
            from rich.console import Console
            from rich.progress import Progress

            # the data goes to stdout while the bar runs (streamed sweeps): rich must not
            # redirect stdout into its console on stderr
            self.bar = Progress(console=Console(file=sys.stderr), transient=True, redirect_stdout=False,
                                redirect_stderr=False)
            self.task = self.bar.add_task("solving", total=total)

    def __enter__(self):
        if self.bar:
            self.bar.start()
        return self

    def __call__(self, done: int, total: int):
        if self.bar:
            self.bar.update(self.task, completed=done)

    def __exit__(self, *exc):
        if self.bar:
            self.bar.stop()
