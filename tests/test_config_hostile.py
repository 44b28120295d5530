"""Hostile input to the config layer (issue 9 items 5 and 7): each gives one line and exit 1
or 2, never a traceback; what is echoed from input has its control characters escaped."""

from __future__ import annotations

import time

import pytest

from helicalc.airfoil.table import PolarFileError, printable
from helicalc.config import ConfigError, RangeSyntaxError, load_study, parse_range
from helicalc.config.errors import MAX_KEY_PARTS, deep_dotted_key
from helicalc.resources import data_dir

DEFAULT = (data_dir("configs") / "default.toml").read_text(encoding="utf-8")


def _one_line(proc, code, *needles):
    assert proc.returncode == code, (proc.returncode, proc.stderr)
    assert "Traceback" not in proc.stderr
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    assert len(lines) in (1, 3) if code == 2 else len(lines) == 1, proc.stderr  # typer's usage box: 3
    for needle in needles:
        assert needle in proc.stderr, proc.stderr


def test_600_deep_nested_array(tmp_path, run_helicalc):
    path = tmp_path / "deep.toml"
    path.write_text(DEFAULT.replace("blades = 3", "blades = " + "[" * 600 + "]" * 600, 1))
    _one_line(run_helicalc("hover", path), 1, "nested too deeply")


QUOTED = '"a.b"'


def _dotted(parts: int, part: str = "a") -> str:
    return ".".join([part] * parts)


def test_deep_dotted_key_in_flight_refused_before_the_parser(tmp_path, run_helicalc):
    # tomllib's time grows with the square of a dotted key's parts (4 s at 20,000, 46 s at
    # 50,000): the key is refused by a linear scan before it is parsed
    path = tmp_path / "deep.toml"
    path.write_text(DEFAULT.replace("[flight]\n", f"[flight]\n{_dotted(20_000)} = 1\n", 1))
    start = time.perf_counter()
    with pytest.raises(ConfigError, match="nested too deeply") as caught:
        load_study(path)
    assert time.perf_counter() - start < 0.5
    assert caught.value.key == "flight" and "20000 parts" in caught.value.message
    _one_line(run_helicalc("hover", path), 1, "deep.toml: flight: a dotted key nested too deeply",
              f"at most {MAX_KEY_PARTS}")


def test_deep_dotted_table_header_refused(tmp_path):
    path = tmp_path / "deep.toml"
    path.write_text(DEFAULT + f"\n[{_dotted(20_000, 'x')}]\n")
    with pytest.raises(ConfigError, match=r"\[x\.x\.x\.\.\.\]: a dotted key nested too deeply"):
        load_study(path)


@pytest.mark.parametrize("text, found", [
    (f"[flight]\n{_dotted(MAX_KEY_PARTS)} = 1\n", None),  # at the limit
    (f"[flight]\n{_dotted(MAX_KEY_PARTS + 1)} = 1\n", (MAX_KEY_PARTS + 1, 2, "flight")),
    (f"[flight]\nx = {{{_dotted(MAX_KEY_PARTS + 1)} = 1}}\n", (MAX_KEY_PARTS + 1, 2, "flight")),  # inline table
    (f"{' . '.join(['a'] * 40)} = 1\n", (40, 1, "top level")),  # spaces around the dots
    (f"[flight]\n{_dotted(20, QUOTED)} = 1\n", None),  # dots inside quoted parts do not count
    (f"[flight]\n{_dotted(40, QUOTED)} = 1\n", (40, 2, "flight")),
    (f"[x]\ns = \"{_dotted(99)}\"\nt = '{_dotted(99)}'\n# {_dotted(99)}\n", None),  # strings, comments
    (f'[x]\ns = """\n{_dotted(99)}\n"""\n[[y.z]]\n{_dotted(40)} = 1\n', (40, 6, "y.z")),  # lines counted
    (f'a = [\n  [1.5, 2.5],\n]\n{_dotted(40)} = 1\n', (40, 4, "top level")),  # an array line is no header
    ('a = "unclosed\n' + _dotted(99), None),  # the parser's syntax error
])
def test_deep_dotted_key_scan(text, found):
    assert deep_dotted_key(text) == found


def test_deep_dotted_key_scan_is_linear():
    # texts on which a scan that backtracks would take the square of their length: strings that
    # never end (each quote a new start), one long part
    for text in ('\\"' * 200_000, 'a = """' + '\\"""' * 100_000, "a" * 400_000, _dotted(200_000)):
        start = time.perf_counter()
        deep_dotted_key(text)
        assert time.perf_counter() - start < 1


def test_dev_zero_and_directories_refused_unread(run_helicalc, tmp_path):
    _one_line(run_helicalc("hover", "/dev/zero"), 1, "/dev/zero: not a regular file")
    _one_line(run_helicalc("hover", tmp_path), 1, "not a regular file")


def test_file_too_large_refused_unread(tmp_path):
    path = tmp_path / "big.toml"
    path.write_text(DEFAULT + "#" * 1_100_000)
    with pytest.raises(ConfigError, match="bytes"):
        load_study(path)


@pytest.mark.parametrize("text", ["-1e308:1e308", "0:1e308:1e-300", "-1.7e308:1.7e308:1e308"])
def test_range_overflow_is_a_range_syntax_error(text):
    with pytest.raises(RangeSyntaxError, match="more than"):
        parse_range(text)


def test_range_overflow_on_the_command_line(run_helicalc_many):
    procs = run_helicalc_many({opt: (("sweep", f"{opt}=-1e308:1e308"), None)
                               for opt in ("--vz", "--collective", "--rpm", "--altitude")})
    for opt, proc in procs.items():
        _one_line(proc, 2, opt)


def test_unknown_airfoil_is_named(tmp_path, run_helicalc):
    path = tmp_path / "r.toml"
    path.write_text(DEFAULT.replace('airfoil = "naca0012"', 'airfoil = "xyz"', 1))
    _one_line(run_helicalc("hover", path), 1, "rotor.airfoil: no such polar file 'xyz'", "bundled: naca0012")


def test_300_character_airfoil_names_rotor_airfoil(tmp_path, run_helicalc):
    path = tmp_path / "r.toml"
    path.write_text(DEFAULT.replace('airfoil = "naca0012"', f'airfoil = "{"a" * 300}"', 1))
    _one_line(run_helicalc("hover", path), 1, "rotor.airfoil:", "300 characters")
    proc = run_helicalc("hover", path)
    assert "File name too long" not in proc.stderr and "cannot write output" not in proc.stderr


def test_control_characters_escaped_in_messages(tmp_path, run_helicalc):
    path = tmp_path / "r.toml"
    path.write_text(DEFAULT.replace('airfoil = "naca0012"', 'airfoil = "\\u001b[31mred\\u0007"', 1))
    proc = run_helicalc("hover", path)
    _one_line(proc, 1, "rotor.airfoil", "\\x1b[31mred\\x07")
    assert "\x1b" not in proc.stderr and "\x07" not in proc.stderr
    # and in the error types themselves, whatever the caller
    assert "\x1b" not in str(ConfigError(None, "rotor.\x1bname", "bad \x1b[2J value"))
    assert "\x9b" not in str(PolarFileError("p\x1b.csv", 3, "'cl' got '\x9b1m'"))
    assert printable("a\nb\tc\x7f") == "a\\nb\\tc\\x7f" and printable("plain é") == "plain é"
