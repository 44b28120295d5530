"""helicalc.output.reports: verdicts of a batch's rotors, JUnit XML and the Markdown summary; and
`--junit` / `--markdown` written by the console script."""

from __future__ import annotations

import xml.etree.ElementTree as ET

from helicalc.batch import RotorRun
from helicalc.config import ConfigError
from helicalc.gates import parse_gate
from helicalc.output import reports

KEYS = ["figure_of_merit", "thrust_n"]
GATES = [parse_gate("figure_of_merit >= 0.7", KEYS), parse_gate("thrust_n > 1000", KEYS)]


def batch_verdicts():
    good = RotorRun("good.toml", [{"figure_of_merit": 0.75, "thrust_n": 5000.0}])
    weak = RotorRun("weak.toml", [{"figure_of_merit": 0.62, "thrust_n": 5000.0},
                                  {"figure_of_merit": 0.65, "thrust_n": 900.0}])
    broken = RotorRun("broken.toml", error=ConfigError("broken.toml", "rotor.blades", "must be >= 1 (got 0)"))
    stuck = RotorRun("stuck.toml", [{"figure_of_merit": None, "thrust_n": None}], not_converged=1)
    verdicts = [reports.verdict(run, GATES) for run in (good, weak, broken, stuck)]
    return verdicts + [reports.not_run("late.toml", GATES)]


def check_junit_schema(root):
    """The structure the JUnit schema (the one GitLab, Jenkins and the GitHub test-report
    actions read) asks for: testsuites > testsuite > testcase, the counts agreeing with the
    cases, every case with classname and name, at most one result element each, a message
    on every failure and error."""
    assert root.tag == "testsuites"
    suites = root.findall("testsuite")
    assert len(suites) == 1
    suite = suites[0]
    cases = suite.findall("testcase")
    assert set(suite.attrib) >= {"name", "tests", "failures", "errors", "skipped"}
    assert all(child.tag == "testcase" for child in suite)
    kinds = {"failure": 0, "error": 0, "skipped": 0}
    for case in cases:
        assert case.get("classname") and case.get("name")
        results = [child for child in case if child.tag in kinds]
        assert len(results) == len(list(case)) <= 1
        for child in results:
            kinds[child.tag] += 1
            if child.tag != "skipped":
                assert child.get("message") and child.get("type")
    assert int(suite.get("tests")) == len(cases) == int(root.get("tests"))
    assert int(suite.get("failures")) == kinds["failure"] == int(root.get("failures"))
    assert int(suite.get("errors")) == kinds["error"] == int(root.get("errors"))
    assert int(suite.get("skipped")) == kinds["skipped"]
    return cases


def test_verdicts_say_what_happened_to_each_rotor():
    good, weak, broken, stuck, late = batch_verdicts()
    assert (good.outcome, good.gate_failed) == (reports.OK, False)
    assert (weak.outcome, weak.gate_failed) == (reports.OK, True)
    assert weak.gates[0].failures == [
        "point 1: figure_of_merit = 0.62, 0.08 below the limit (>= 0.7)",
        "point 2: figure_of_merit = 0.65, 0.05 below the limit (>= 0.7)"]
    assert weak.gates[1].failures == ["point 2: thrust_n = 900, 100 below the limit (> 1000)"]
    assert broken.outcome == reports.BAD_INPUT and "rotor.blades" in broken.detail
    assert not any(g.checked for g in broken.gates)
    assert stuck.outcome == reports.NOT_CONVERGED and stuck.gate_failed  # a blank value fails
    assert late.outcome == reports.NOT_RUN


def test_junit_has_a_case_per_rotor_and_gate_and_says_by_how_much():
    text = reports.junit_xml("hover", batch_verdicts())
    assert text.startswith('<?xml version="1.0" encoding="UTF-8"?>\n')
    root = ET.fromstring(text)
    cases = check_junit_schema(root)
    assert len(cases) == 5 * (1 + len(GATES))
    by = {(c.get("classname"), c.get("name")): c for c in cases}
    assert list(by["good.toml", "solve"]) == [] and list(by["good.toml", "figure_of_merit >= 0.7"]) == []
    failure = by["weak.toml", "figure_of_merit >= 0.7"].find("failure")
    assert failure.get("message") == ("2 record(s) fail figure_of_merit >= 0.7: point 1: figure_of_merit = 0.62, "
                                      "0.08 below the limit (>= 0.7)")
    assert failure.text.splitlines()[1] == "point 2: figure_of_merit = 0.65, 0.05 below the limit (>= 0.7)"
    error = by["broken.toml", "solve"].find("error")
    assert error.get("message") == "broken.toml: rotor.blades: must be >= 1 (got 0)"
    assert by["broken.toml", "thrust_n > 1000"].find("skipped") is not None
    assert "did not converge" in by["stuck.toml", "solve"].find("failure").get("message")
    assert by["late.toml", "solve"].find("skipped") is not None
    assert root.get("failures") == "5" and root.get("errors") == "1"


def test_junit_holds_no_control_characters():
    run = RotorRun("odd\x1b[31m.toml", [{"figure_of_merit": 0.1, "thrust_n": 1.0}])
    root = ET.fromstring(reports.junit_xml("hover", [reports.verdict(run, GATES)]))
    assert root.find("testsuite/testcase").get("classname") == "odd\\x1b[31m.toml"


def test_markdown_summary_has_a_row_per_rotor():
    text = reports.markdown("hover", batch_verdicts())
    lines = text.splitlines()
    assert lines[0] == "### helicalc hover: 5 rotor(s), 4 failed"
    assert lines[2] == "| rotor | result | figure_of_merit >= 0.7 | thrust_n > 1000 |"
    assert lines[3] == "|---|---|---|---|"
    assert lines[4] == "| `good.toml` | ok | pass | pass |"
    assert lines[5].startswith("| `weak.toml` | ok | FAIL: point 1: figure_of_merit = 0.62") and "(+1 more)" in lines[5]
    assert lines[6].startswith("| `broken.toml` | bad input: broken.toml: rotor.blades") and \
        lines[6].endswith("| not checked | not checked |")
    assert len(lines) == 9


def test_the_command_line_writes_both_reports(run_helicalc, tmp_path):
    junit, summary = tmp_path / "report.xml", tmp_path / "summary.md"
    proc = run_helicalc("hover", "default", "caradonna_tung", "--require", "figure_of_merit >= 0.7",
                        "--junit", junit, "--markdown", summary, "--jobs", "1", cwd=tmp_path)
    assert proc.returncode == 6, proc.stderr
    cases = check_junit_schema(ET.parse(junit).getroot())
    assert [(c.get("classname"), c.get("name"), [x.tag for x in c]) for c in cases] == [
        ("default", "solve", []), ("default", "figure_of_merit >= 0.7", []),
        ("caradonna_tung", "solve", []), ("caradonna_tung", "figure_of_merit >= 0.7", ["failure"])]
    assert "figure_of_merit = 0.650475, 0.04953 below the limit (>= 0.7)" in cases[3].find("failure").get("message")
    assert "| `caradonna_tung` | ok | FAIL: point 1: figure_of_merit = 0.650475" in summary.read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.xml", "summary.md"]  # no temporary left
