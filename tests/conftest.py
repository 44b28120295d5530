"""Shared fixtures: where the repository's bundled files are, and how to run the
installed ``helicalc`` console script as a real subprocess.

The console script is looked for next to the running interpreter first (in CI
the package is installed, not editable, into a fresh virtual environment and
pytest runs from that environment), then on PATH. If it is not found the CLI
tests fail: they are never skipped.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]
CONFIGS = REPO_ROOT / "configs"

# Environment variables that would make rich (or Python) behave as if at a
# terminal, or add noise to stderr; the CLI tests want the plain pipe behaviour.
_NOISY_ENV = ("FORCE_COLOR", "TTY_COMPATIBLE", "TTY_INTERACTIVE", "CLICOLOR_FORCE", "PYTHONWARNINGS",
              "COLUMNS", "LINES", "PYTHONSTARTUP")

CLI_TIMEOUT_S = 60


def find_helicalc() -> str | None:
    """The installed console script: next to sys.executable, else on PATH."""
    return shutil.which("helicalc", path=os.path.dirname(sys.executable)) or shutil.which("helicalc")


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO_ROOT


@pytest.fixture(scope="session")
def configs_dir() -> Path:
    return CONFIGS


@pytest.fixture(scope="session")
def helicalc_exe() -> str:
    exe = find_helicalc()
    if exe is None:
        pytest.fail(
            "the helicalc console script was not found next to "
            f"{sys.executable} nor on PATH; install the package (pip install .) into this environment"
        )
    return exe


@pytest.fixture(scope="session")
def cli_env() -> dict:
    env = {k: v for k, v in os.environ.items() if k not in _NOISY_ENV}
    env["NO_COLOR"] = "1"
    env["PYTHONIOENCODING"] = "utf-8"
    return env


@pytest.fixture(scope="session")
def run_helicalc(helicalc_exe, cli_env):
    """run_helicalc(*args, cwd=None) -> CompletedProcess (text, stdout and stderr piped)."""

    def run(*args, cwd=None, stdin=subprocess.DEVNULL):
        return subprocess.run(
            [helicalc_exe, *map(str, args)], check=False, cwd=cwd, env=cli_env, stdin=stdin,
            capture_output=True, text=True, encoding="utf-8", timeout=CLI_TIMEOUT_S,
        )

    return run


@pytest.fixture(scope="session")
def run_helicalc_many(run_helicalc):
    """run_helicalc_many({name: (args, cwd)}) -> {name: CompletedProcess}, run concurrently.

    Each is still a separate real process; running a table of them a few at a
    time keeps the suite fast on a 2-core machine.
    """

    def run_many(jobs: dict) -> dict:
        workers = max(1, min(len(jobs), os.cpu_count() or 2))
        with ThreadPoolExecutor(max_workers=workers) as pool:
            futures = {name: pool.submit(run_helicalc, *args, cwd=cwd) for name, (args, cwd) in jobs.items()}
            return {name: f.result() for name, f in futures.items()}

    return run_many


class CliResult:
    """What a console-script run gives: exit code, stdout, stderr (like CompletedProcess)."""

    def __init__(self, args, returncode, stdout, stderr):
        self.args, self.returncode, self.stdout, self.stderr = args, returncode, stdout, stderr

    def __repr__(self):
        return f"CliResult(args={self.args!r}, returncode={self.returncode!r}, stderr={self.stderr!r})"


@pytest.fixture
def run_helicalc_inprocess(monkeypatch, capsys):
    """run_helicalc_inprocess(*args, cwd=None) -> CliResult.

    Calls helicalc.cli.main, what the console script (helicalc.cli:run) runs, in this
    process with sys.argv set, as the script would; about a hundred times faster than a
    subprocess, for long tables of cases. An exception escaping main() is what
    the interpreter would print as a traceback: it is returned as such (exit
    code 1, "Traceback" on stderr), so the tests see the same thing either way.
    """
    import traceback

    from helicalc import cli

    def run(*args, cwd=None):
        argv = ["helicalc", *map(str, args)]
        with monkeypatch.context() as m:
            m.setattr(sys, "argv", argv)
            if cwd is not None:
                m.chdir(cwd)
            capsys.readouterr()
            escaped = ""
            try:
                cli.main()
                code = 0
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
            except Exception:  # noqa: BLE001 - the interpreter would print this and exit 1
                escaped = traceback.format_exc()
                code = 1
            out, err = capsys.readouterr()
        return CliResult(argv, code, out, err + escaped)

    return run


@pytest.fixture(scope="session")
def unconverging_rotor(tmp_path_factory) -> Path:
    """The Caradonna-Tung rotor with the Prandtl-Glauert rule on its whole NACA 0012 table:
    at 40 deg collective in a 200 m/s descent (deep windmill brake) root stations have a
    singular swirl model and the solver reports them failed; at 8 deg the same descent
    converges. (With the bundled compressible-stall rule the 40 deg point converges.)"""
    text = (CONFIGS / "caradonna_tung.toml").read_text(encoding="utf-8")
    text = text.replace('airfoil = "naca0012"\n', 'airfoil = "naca0012"\ncompressibility = "prandtl-glauert"\n', 1)
    assert 'compressibility = "prandtl-glauert"' in text
    path = tmp_path_factory.mktemp("unconverging") / "caradonna_tung_pg.toml"
    path.write_text(text, encoding="utf-8")
    return path
