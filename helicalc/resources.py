"""Where the bundled data lives: ``helicalc/_data/`` in an installed wheel, the
repository's top-level ``configs/`` and ``polars/`` in a source checkout."""

from __future__ import annotations

from pathlib import Path

_PACKAGE_DIR = Path(__file__).resolve().parent
DEFAULT_CONFIG = "default"  # the rotor every command uses when none is given


def data_dir(kind: str) -> Path:
    """Folder of bundled files of one kind: "configs" or "polars"."""
    installed = _PACKAGE_DIR / "_data" / kind
    if installed.is_dir():
        return installed
    return _PACKAGE_DIR.parent / kind


def bundled_configs() -> dict[str, Path]:
    """The bundled rotor files by name (file name without .toml), sorted."""
    folder = data_dir("configs")
    return {p.stem: p for p in sorted(folder.glob("*.toml"))}


def bundled_config(name: str) -> Path | None:
    """The bundled rotor file of a name ("default", "caradonna_tung", ...; ".toml" may be
    given), or None."""
    stem = name[:-5] if name.endswith(".toml") else name
    if not stem or "/" in stem or "\\" in stem:
        return None
    return bundled_configs().get(stem)

