"""The README tells the truth: every `$ helicalc ...` example that shows output is run
from an empty folder through the installed console script and must print what the README
shows, character for character but for the last bits of a full-precision number; the
Python API example runs as a doctest.

Why the last bits: numpy picks its sin/cos/exp kernels by the processor's SIMD level
(AVX2 or AVX-512, ``numpy.show_runtime()``), and those kernels differ in the last unit
of the last place. A CSV of 17-significant-digit floats then differs in its last two or
three digits from one machine to the next (seen: 0.7731730281022549 against
0.773173028102255). Numbers are compared to a relative 1e-12, about 4500 units of the
last place and far below any digit a table shows; everything else must match exactly."""

from __future__ import annotations

import doctest
import os
import re
import subprocess
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"
FENCE = re.compile(r"^```([a-z]*)\n(.*?)^```", re.S | re.M)


def _blocks(language: str) -> list[str]:
    return [m.group(2) for m in FENCE.finditer(README.read_text(encoding="utf-8")) if m.group(1) == language]


def readme_examples() -> list[tuple[str, str]]:
    """(command, expected stdout) of every `$ helicalc` line in a plain fenced block that
    is followed by output."""
    examples = []
    for block in _blocks(""):
        command, output = None, []
        for line in block.splitlines():
            if line.startswith("$ "):
                if command is not None and "".join(output).strip():
                    examples.append((command, "\n".join(output).rstrip("\n") + "\n"))
                command, output = line[2:], []
            elif command is not None:
                output.append(line)
        if command is not None and "".join(output).strip():
            examples.append((command, "\n".join(output).rstrip("\n") + "\n"))
    return [(c, o) for c, o in examples if c.startswith("helicalc")]


EXAMPLES = readme_examples()

NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")
LAST_BITS = 1e-12  # relative: the SIMD kernels' last-place differences (module docstring)


def same_but_last_bits(printed: str, shown: str) -> bool:
    """printed equals shown once every number is compared to LAST_BITS."""
    if NUMBER.sub("#", printed) != NUMBER.sub("#", shown):
        return False
    for a, b in zip(NUMBER.findall(printed), NUMBER.findall(shown)):
        x, y = float(a), float(b)
        if abs(x - y) > LAST_BITS * max(abs(x), abs(y)):
            return False
    return True


def test_last_bits_rule_catches_a_real_difference():
    assert same_but_last_bits("0.7731730281022549,1\n", "0.773173028102255,1\n")
    assert not same_but_last_bits("0.7731730281,1\n", "0.7731730282,1\n")
    assert not same_but_last_bits("0.77,1\n", "0.77,2\n")
    assert not same_but_last_bits("0.77;1\n", "0.77,1\n")


def test_the_readme_has_examples_with_output():
    commands = [c for c, _ in EXAMPLES]
    assert any(c.startswith("helicalc hover") for c in commands)
    assert any("sweep" in c and "--csv -" in c for c in commands)
    assert len(EXAMPLES) >= 4


@pytest.mark.parametrize("command, expected", EXAMPLES, ids=[c for c, _ in EXAMPLES])
def test_readme_example_prints_what_the_readme_shows(command, expected, helicalc_exe, cli_env, tmp_path):
    env = dict(cli_env, PATH=os.path.dirname(helicalc_exe) + os.pathsep + cli_env.get("PATH", ""))
    proc = subprocess.run(["bash", "-c", f"set -o pipefail; {command}"], cwd=tmp_path, env=env,
                          capture_output=True, text=True, encoding="utf-8", timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == expected or same_but_last_bits(proc.stdout, expected), proc.stdout
    assert list(tmp_path.iterdir()) == []  # nothing written beside the user's files


def test_readme_python_example_runs_as_shown(tmp_path, monkeypatch):
    blocks = _blocks("python")
    assert blocks, "the README has a Python API example"
    monkeypatch.chdir(tmp_path)  # any folder: the rotor is a bundled name
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    for k, block in enumerate(blocks):
        test = parser.get_doctest(block, {}, f"README python block {k}", str(README), 0)
        assert test.examples
        runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, result
