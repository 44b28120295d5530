"""What a batch says about each rotor (RotorVerdict), and the reports CI systems read.

- verdict(): one rotor's run (helicalc.batch.RotorRun) judged: computed or why not, and
  each gate (helicalc.gates) passed or failed with the failing records.
- junit_xml(): JUnit XML, the test-report format GitHub Actions (through a test-report
  action), GitLab (artifacts:reports:junit) and Jenkins (the junit step) show: one test
  suite, one test case per rotor ("solve") and per rotor and gate; a failure's message
  says what failed and by how much.
- markdown(): a short summary table for a pull-request comment.

The texts are returned whole; the command line writes them atomically (output.files.write_output).
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

from helicalc import gates as gate_rules

OK = "ok"
BAD_INPUT = "bad input"
NOT_CONVERGED = "not converged"
NO_SOLUTION = "no solution"
NOT_RUN = "not run"
DESIGN_TABLE = "design table"  # the gate of `helicalc check --fail-on warning`


@dataclass
class GateResult:
    """A gate of one rotor: its name, the failing records (one line each, without the
    source), or checked=False when the rotor has no records to check."""

    name: str
    failures: list[str] = field(default_factory=list)
    checked: bool = True


@dataclass
class RotorVerdict:
    """One rotor of a batch: source; outcome (OK, BAD_INPUT, NOT_CONVERGED, NO_SOLUTION,
    NOT_RUN); detail: what went wrong, on one line ("" when ok); gates: GateResult each."""

    source: str
    outcome: str
    detail: str = ""
    gates: list[GateResult] = field(default_factory=list)
    failures: list[gate_rules.GateFailure] = field(default_factory=list)

    @property
    def gate_failed(self) -> bool:
        return any(g.failures for g in self.gates)


def verdict(run, gates, error_text: str = "", design_table: bool = False) -> RotorVerdict:
    """The RotorVerdict of a RotorRun: its outcome, and each of gates (helicalc.gates.Gate)
    checked on its rows; design_table: also the gate "design table" (`check --fail-on
    warning`: the design checks outside their typical ranges fail it). error_text: the one
    line of the run's input error, as the command line shows it."""
    total = len(run.rows)
    if run.error is not None:
        outcome, detail = BAD_INPUT, error_text or str(run.error)
    elif run.not_converged:
        outcome, detail = NOT_CONVERGED, f"{run.not_converged} of {max(total, 1)} point(s) did not converge"
    elif run.no_solution:
        outcome, detail = NO_SOLUTION, f"{run.no_solution} of {max(total, 1)} point(s) have no solution"
    else:
        outcome, detail = OK, ""
    result = RotorVerdict(run.source, outcome, detail)
    for gate in gates:
        found = gate_rules.check([gate], run.source, run.rows)
        result.failures += found
        result.gates.append(GateResult(gate.text, [f.detail() for f in found], checked=bool(run.rows)))
    if design_table:
        result.gates.append(GateResult(DESIGN_TABLE, list(run.outside), checked=bool(run.rows)))
    return result


def not_run(source: str, gates, design_table: bool = False) -> RotorVerdict:
    """The verdict of a rotor a stopped batch did not solve (--fail-fast)."""
    names = [g.text for g in gates] + ([DESIGN_TABLE] if design_table else [])
    return RotorVerdict(source, NOT_RUN, "not run: the batch stopped at an earlier failure (--fail-fast)",
                        [GateResult(name, checked=False) for name in names])


# ----------------------------------------------------------------------------- JUnit XML

_NOT_XML = re.compile("[^\t\n\r\u0020-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


def _xml_text(text: str) -> str:
    """text with the characters XML 1.0 cannot hold (control characters) as visible escapes."""
    return _NOT_XML.sub(lambda m: f"\\x{ord(m.group()):02x}", str(text))


def junit_xml(command: str, verdicts: list[RotorVerdict]) -> str:
    """JUnit XML of a batch: <testsuites> holding one <testsuite> named after the command,
    one <testcase> per rotor (name "solve": an <error> for bad input, a <failure> for points
    that did not converge or have no solution, <skipped> when not run) and per rotor and
    gate (a <failure> listing the records that fail it, <skipped> when there are none to
    check); classname is the rotor's source."""
    cases, counts = [], {"tests": 0, "failures": 0, "errors": 0, "skipped": 0}

    def case(source: str, name: str, kind: str | None = None, message: str = "", body: str = ""):
        element = ET.Element("testcase", classname=_xml_text(source), name=_xml_text(name))
        counts["tests"] += 1
        if kind is not None:
            counts[{"error": "errors", "failure": "failures", "skipped": "skipped"}[kind]] += 1
            child = ET.SubElement(element, kind, message=_xml_text(message))
            if kind != "skipped":
                child.set("type", name if kind == "failure" and name != "solve" else kind)
                child.text = _xml_text(body or message)
        cases.append(element)

    for v in verdicts:
        kind = {OK: None, BAD_INPUT: "error", NOT_RUN: "skipped"}.get(v.outcome, "failure")
        case(v.source, "solve", kind, v.detail)
        for g in v.gates:
            if not g.checked:
                case(v.source, g.name, "skipped", f"not checked: {v.detail or 'no records'}")
            elif g.failures:
                message = f"{len(g.failures)} record(s) fail {g.name}: {g.failures[0]}"
                case(v.source, g.name, "failure", message, "\n".join(g.failures))
            else:
                case(v.source, g.name)
    suites = ET.Element("testsuites", name=f"helicalc {command}",
                        **{k: str(counts[k]) for k in ("tests", "failures", "errors")})
    suite = ET.SubElement(suites, "testsuite", name=f"helicalc {command}", **{k: str(v) for k, v in counts.items()})
    suite.extend(cases)
    ET.indent(suites)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(suites, encoding="unicode") + "\n"


# ----------------------------------------------------------------------------- Markdown

def _cell(text: str) -> str:
    return _xml_text(text).replace("\\", "\\\\").replace("|", "\\|").replace("\n", " ")


def markdown(command: str, verdicts: list[RotorVerdict]) -> str:
    """A Markdown summary of a batch: a heading with the counts and a table, one row per
    rotor: its result and each gate (pass, FAIL with the first failing record, or not
    checked)."""
    names = []
    for v in verdicts:
        names += [g.name for g in v.gates if g.name not in names]
    failed = sum(1 for v in verdicts if v.outcome != OK or v.gate_failed)
    lines = [f"### helicalc {command}: {len(verdicts)} rotor(s), "
             + (f"{failed} failed" if failed else "all passed"), ""]
    lines.append("| rotor | result | " + " | ".join(_cell(n) for n in names) + " |" if names else "| rotor | result |")
    lines.append("|---|---|" + "---|" * len(names))
    for v in verdicts:
        by_name = {g.name: g for g in v.gates}
        cells = [f"`{_cell(v.source)}`", _cell(v.outcome if v.outcome == OK else f"{v.outcome}: {v.detail}")]
        for name in names:
            g = by_name.get(name)
            if g is None or not g.checked:
                cells.append("not checked")
            elif g.failures:
                more = f" (+{len(g.failures) - 1} more)" if len(g.failures) > 1 else ""
                cells.append(_cell(f"FAIL: {g.failures[0]}{more}"))
            else:
                cells.append("pass")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
