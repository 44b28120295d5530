"""One rotor's answer to a command as data (helicalc.batch.RotorRun), the form a batch and
the one-rotor command line both take.

Each question's run function (``point_run``, ``sweep_run`` in api/axial.py; ``trim_run``,
``ceiling_run``, ``autorotation_run``, ``check_run`` in api/performance.py;
``forward_run``, ``power_curve_run`` in api/forward.py) is module-level and takes the
source first and picklable keyword arguments (give them with functools.partial), so that
a batch's worker process can run it. Its records are those of the command on that rotor;
its messages are the command's stderr lines; study and result are kept for the one-rotor
form in this process. Here is what they share. Nothing here prints.
"""

from __future__ import annotations

from helicalc.batch import RotorRun, source_label
from helicalc.config.build import Study, load_study


def load_source(source, flight=None, overrides: dict | None = None) -> Study:
    """helicalc.load of a source (None: the bundled default) with a flight file and
    helicalc.load's overrides."""
    return load_study(None if source is None else str(source), flight, **(overrides or {}))


def warning_lines(notes) -> list[str]:
    """Notes as the stderr lines of warnings."""
    return [f"warning: {note}" for note in notes]


def performance_run(source, study: Study, result) -> RotorRun:
    """The run of a PerformanceResult (api/performance.py, api/forward.py): its rows, the
    study's warnings, the result's notes and explanations, the status counts."""
    messages = warning_lines(study.warnings) + list(result.notes) + [f"error: {e}" for e in result.explanations]
    return RotorRun(source_label(source), result.rows, list(result.keys), messages=messages,
                    not_converged=result.not_converged, no_solution=result.no_solution, study=study,
                    result=result)
