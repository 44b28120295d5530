"""helicalc.airfoil.readers as a registry of formats: each bundled polar and format fixture
is sniffed as its own format (and as no other), a new format is one registry entry, and
the format modules never import the dispatcher (no import cycle)."""

from __future__ import annotations

import ast
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from helicalc.airfoil import readers
from helicalc.airfoil.library import bundled_polar_names, bundled_polar_path
from helicalc.airfoil.readers import (
    FORMATS,
    POLAR_FORMATS,
    PolarFileError,
    PolarFormat,
    detect_polar_format,
    polar_format,
    read_polar,
    read_polar_set,
)
from helicalc.airfoil.reynolds import PolarSet

DATA = Path(__file__).resolve().parent / "data"
AIRFOIL = Path(readers.__file__).resolve().parent
FORMAT_MODULES = ("c81", "csv_polar", "xfoil", "toml_polar")

FIXTURES = {
    "c81": [DATA / "c81_format_sample.c81", DATA / "c81_synthetic_11mach.c81"],
    "xfoil": [DATA / "xfoil_synthetic_m0.30.pol", DATA / "xfoil_synthetic_m0.50.pol"],
    "toml": [DATA / "synthetic_polar.toml", DATA / "synthetic_polar_mach.toml"],
    "csv": [bundled_polar_path(name) for name in bundled_polar_names()],
}


def test_registry_entries():
    assert POLAR_FORMATS == tuple(f.name for f in FORMATS) == ("c81", "csv", "xfoil", "toml")
    for fmt in FORMATS:
        assert polar_format(fmt.name) is fmt
        assert all(s.startswith(".") and s == s.lower() for s in fmt.suffixes)
    with pytest.raises(ValueError, match="c81, csv, xfoil, toml"):
        polar_format("dat")


def test_bundled_polars_are_all_csv():
    assert len(FIXTURES["csv"]) >= 3


@pytest.mark.parametrize("kind", sorted(FIXTURES))
def test_each_file_is_sniffed_as_its_format_only(kind):
    for path in FIXTURES[kind]:
        raw = path.read_bytes()
        assert [fmt.name for fmt in FORMATS if fmt.sniff(raw)] == [kind], path.name
        assert detect_polar_format(path) == kind
        polars = read_polar_set(path)
        assert isinstance(polars, PolarSet)
        assert np.array_equal(read_polar(path).cl, polars.default().cl)


def test_content_wins_over_suffix_and_suffix_is_the_fallback(tmp_path):
    renamed = tmp_path / "really_c81.csv"
    renamed.write_bytes(FIXTURES["c81"][0].read_bytes())
    assert detect_polar_format(renamed) == "c81"
    unknown = tmp_path / "empty.pol"
    unknown.write_text("\n")
    assert detect_polar_format(unknown) == "xfoil"  # by suffix
    nothing = tmp_path / "empty.dat"
    nothing.write_text("not a polar\n")
    assert detect_polar_format(nothing) is None
    with pytest.raises(PolarFileError, match="missing column"):
        read_polar(nothing)  # read as native CSV, whose reader says what is missing


def test_a_new_format_is_one_registry_entry(tmp_path, monkeypatch):
    base = read_polar(FIXTURES["toml"][0])

    def sniff(raw: bytes) -> bool:
        return raw.startswith(b"SAME-AS ")

    def read(path):
        return replace(base, name=Path(path).read_text().split()[1])

    monkeypatch.setattr(
        readers, "FORMATS", readers.FORMATS + (PolarFormat("alias", sniff, read, (".alias",)),)
    )
    path = tmp_path / "x.txt"
    path.write_text("SAME-AS toy\n")
    assert detect_polar_format(path) == "alias"
    assert read_polar(path).name == "toy"
    assert read_polar_set(path).polars[0].name == "toy"


def _imports(module: str) -> set[str]:
    tree = ast.parse((AIRFOIL / f"{module}.py").read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
        elif isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
    return names


@pytest.mark.parametrize("module", FORMAT_MODULES + ("table",))
def test_format_modules_never_import_readers(module):
    assert "helicalc.airfoil.readers" not in _imports(module)


def _fresh(code: str) -> str:
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout.strip()


def test_importing_readers_imports_no_format_module():
    loaded = _fresh(
        "import sys, helicalc.airfoil.readers\n"
        "print(' '.join(m for m in ('c81', 'xfoil', 'toml_polar')"
        " if 'helicalc.airfoil.' + m in sys.modules))"
    )
    assert loaded == ""


@pytest.mark.parametrize("module", FORMAT_MODULES + ("table",))
def test_each_format_module_imports_first_in_a_fresh_interpreter(module):
    path = FIXTURES["toml"][1]
    out = _fresh(
        f"import sys, helicalc.airfoil.{module}\n"
        "print('helicalc.airfoil.readers' in sys.modules)\n"
        "from helicalc.airfoil.readers import read_polar\n"
        f"print(read_polar({str(path)!r}).mach.tolist())"
    )
    assert out.splitlines() == ["False", "[0.3, 0.5]"]


def test_a_toml_polar_with_a_deep_dotted_key_is_refused_at_once(tmp_path):
    """A dotted key of 100,000 parts (tomllib's time grows with the square of the depth: tens
    of seconds) is refused before the parser, naming its line; the format sniffer does not
    take it for a polar either."""
    import time

    from helicalc.airfoil.table import PolarFileError
    from helicalc.airfoil.toml_polar import looks_like_toml, read_toml_polar

    text = 'name = "deep"\n' + ".".join(["a"] * 100_000) + " = 1\n"
    path = tmp_path / "deep.toml"
    path.write_text(text)
    start = time.monotonic()
    with pytest.raises(PolarFileError) as info:
        read_toml_polar(path)
    assert not looks_like_toml(text)
    assert time.monotonic() - start < 5.0  # the scan is linear: about 0.1 s
    assert info.value.line == 2 and "nested too deeply" in str(info.value)
