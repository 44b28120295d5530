"""Where output goes, and the errors of writing it: stdout, a device, or a file written whole.

open_output and write_output take a target: "-" is stdout, checked (CheckedStdout:
a closed stdout or a failed write is an OutputError, a broken pipe PipeClosed); an
existing device or pipe is written directly; a regular file is written through a
temporary file in its folder and renamed over the target when it is finished
(_Temporary, also save_figure's), so a reader never sees half a file, and while
the temporary file exists SIGTERM and SIGINT remove it (helicalc.signals). OutputError
says which file could not be written and why, on one line. check_plot_target: the one rule
of a plot's file name (PLOT_SUFFIXES).
"""

from __future__ import annotations

import io
import os
import sys
import tempfile
from pathlib import Path


class OutputError(OSError):
    """An output file that cannot be written: the path and the reason, on one line."""


class PipeClosed(Exception):
    """The reader of a pipe went away (``helicalc sweep ... | head -1``): the command ends
    quietly (helicalc.cli.main, EXIT_BROKEN_PIPE). Not an OSError, so that no handler of
    write errors mistakes it for one."""


def write_failed(label: str, exc: OSError) -> Exception:
    """The exception for a failed write to label: PipeClosed for a broken pipe, else OutputError."""
    if isinstance(exc, BrokenPipeError):
        return PipeClosed(label)
    if isinstance(exc, OutputError):  # already says where (the checked stdout)
        return exc
    return OutputError(f"{label}: cannot write output: {exc.strerror or exc}")


def _file_mode(path: Path) -> int:
    """Mode for a new output file: the existing file's, else 0666 less the umask."""
    try:
        return path.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def stdout_closed() -> OutputError:
    """The error of writing to a stdout that was closed when helicalc started."""
    return OutputError("stdout: cannot write output: stdout is closed")


class CheckedStdout:
    """stdout, checked: writing to a stdout that was closed when helicalc started (None) raises
    OutputError, a broken pipe PipeClosed, any other failed write OutputError; everything else
    is the stream's own. sys.stdout while the command line runs (streams.standard_streams), and
    what every write to stdout goes through (open_output("-"))."""

    def __init__(self, stream):
        self._stream = stream

    def __getattr__(self, name):  # buffer, line_buffering, ...: the stream's
        if self._stream is None:
            raise AttributeError(name)
        return getattr(self._stream, name)

    @property
    def encoding(self) -> str:
        return getattr(self._stream, "encoding", None) or "utf-8"

    @property
    def errors(self) -> str:
        return getattr(self._stream, "errors", None) or "strict"

    def _call(self, name: str, *args):
        if self._stream is None:
            raise stdout_closed()
        try:
            return getattr(self._stream, name)(*args)
        except OSError as exc:
            raise write_failed("stdout", exc) from None

    def write(self, text):
        return self._call("write", text)

    def flush(self) -> None:
        if self._stream is not None:
            self._call("flush")

    def isatty(self) -> bool:
        return self._stream is not None and self._stream.isatty()

    def fileno(self) -> int:
        if self._stream is None:
            raise io.UnsupportedOperation("stdout is closed")
        return self._stream.fileno()


class _Stdout:
    """stdout as an output target: sys.stdout at each write, through CheckedStdout."""

    def write(self, text: str) -> None:
        CheckedStdout(sys.stdout).write(text)

    def finish(self) -> None:
        CheckedStdout(sys.stdout).flush()

    def abandon(self) -> None:
        pass


class _Direct:
    """An existing device or pipe (/dev/stdout, a FIFO): opened and written directly."""

    def __init__(self, path: Path, label: str):
        self.label = label
        try:
            self.handle = open(path, "w", encoding="utf-8", newline="")
        except OSError as exc:
            raise OutputError(f"{label}: cannot write output: {exc.strerror or exc}") from None

    def write(self, text: str) -> None:
        try:
            self.handle.write(text)
        except OSError as exc:
            raise write_failed(self.label, exc) from None

    def finish(self) -> None:
        try:
            self.handle.close()
        except OSError as exc:
            raise write_failed(self.label, exc) from None

    def abandon(self) -> None:
        try:
            self.handle.close()
        except OSError:
            pass


class _Temporary:
    """A temporary file beside path (same folder, so the rename cannot cross file systems) that
    either becomes path (put_in_place: path's mode kept, else 0666 less the umask) or disappears
    (remove); from the moment it exists, SIGTERM and SIGINT remove it (helicalc.signals: made
    and registered with both signals held, so that none can come between). The one mechanism
    of every atomic write: text files (_Atomic) and figures (save_figure). fd: its open
    descriptor, the caller's to use or close; raises OSError when it cannot be made."""

    def __init__(self, path: Path, suffix: str):
        from helicalc import signals

        self.path = path
        folder = path.parent if str(path.parent) else Path(".")
        with signals.held():
            self.fd, self.name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix, dir=folder)
            signals.add_file(self.name)

    def put_in_place(self) -> None:
        from helicalc import signals

        os.chmod(self.name, _file_mode(self.path))
        os.replace(self.name, self.path)
        signals.discard_file(self.name)

    def remove(self) -> None:
        from helicalc import signals

        _remove_quietly(self.name)
        signals.discard_file(self.name)


def _remove_quietly(name: str) -> None:
    try:
        os.unlink(name)
    except OSError:
        pass


class _Atomic:
    """A regular file written whole or not at all (_Temporary): the text goes to a temporary
    file in its folder, renamed over it when finished, removed when abandoned (an error, an
    interrupt, SIGTERM)."""

    def __init__(self, path: Path):
        self.path = path
        try:
            self.tmp = _Temporary(path, ".tmp")
        except OSError as exc:
            raise OutputError(f"{path}: cannot write output: {exc.strerror or exc}") from None
        self.handle = os.fdopen(self.tmp.fd, "w", encoding="utf-8", newline="")

    def write(self, text: str) -> None:
        try:
            self.handle.write(text)
        except OSError as exc:
            self.abandon()
            raise OutputError(f"{self.path}: cannot write output: {exc.strerror or exc}") from None

    def finish(self) -> None:
        try:
            self.handle.close()
            self.tmp.put_in_place()
        except BaseException as exc:
            self.abandon()
            if isinstance(exc, OSError):
                raise OutputError(f"{self.path}: cannot write output: {exc.strerror or exc}") from None
            raise

    def abandon(self) -> None:
        try:
            self.handle.close()
        except OSError:
            pass
        self.tmp.remove()


class open_output:  # noqa: N801 - used as a function: `with open_output(target) as out:`
    """An output target for text written in pieces: stdout ("-"), or a file written whole
    or not at all.

    A regular file (new or existing) is written through a temporary file in its folder,
    renamed over it when the block ends without an error: the file keeps its mode and
    a reader never sees half of it; on an error, an interrupt or SIGTERM the temporary
    file is removed. A symbolic link is followed and its target replaced the same way.
    Anything else that exists (a device such as /dev/stdout, a pipe) is opened and
    written directly, never replaced. An existing file that is not writable, a folder
    and an empty name are refused. Raises OutputError naming the file.
    """

    def __init__(self, target: str):
        if target == "-":
            self.sink = _Stdout()
            return
        if not target:
            raise OutputError("cannot write output: the file name is empty")
        path = Path(target)
        if path.is_dir():
            raise OutputError(f"{target}: cannot write output: is a folder")
        if path.exists() and not path.is_file():  # through links: /dev/stdout to a pipe has no name
            self.sink = _Direct(path, target)
            return
        if path.is_symlink():
            path = Path(os.path.realpath(path))
        if path.exists() and not os.access(path, os.W_OK):
            raise OutputError(f"{target}: cannot write output: the file is read-only")
        self.sink = _Atomic(path)

    def __enter__(self):
        return self.sink

    def __exit__(self, kind, exc, tb):
        if kind is None:
            self.sink.finish()
        else:
            self.sink.abandon()
        return False


def write_output(text: str, target: str) -> None:
    """Write text to stdout (target "-") or to the file target, whole or not at all
    (open_output). Raises OutputError naming the file when it cannot be written."""
    with open_output(target) as out:
        out.write(text)


PLOT_SUFFIXES = (".png", ".pdf", ".svg", ".eps", ".ps", ".jpg", ".jpeg", ".tif", ".tiff", ".webp")
"""The file names a plot may have: the image formats matplotlib writes with its own backends."""


def plot_target_problem(target) -> str | None:
    """Why target cannot name a plot (empty, a folder, a suffix not in PLOT_SUFFIXES), or None.
    The one rule of a plot's file name: the command line refuses such a name before anything
    is solved (a usage error, helicalc.commands.options.check_files), save_figure when it is
    called (OutputError)."""
    path = Path(str(target))
    allowed = f"(allowed: {', '.join(PLOT_SUFFIXES)})"
    if not str(target):
        return f"give a file name such as states.png {allowed}"
    if path.is_dir():
        return f"is a folder: give a file name such as states.png {allowed}"
    if path.suffix.lower() not in PLOT_SUFFIXES:
        return f"unknown format {path.suffix or '(none)'!r} {allowed}"
    return None


def save_figure(fig, target, dpi: int = 120) -> Path:
    """Save a matplotlib figure to target atomically (_Temporary: a temporary file beside it,
    then rename), as every output file is written.

    The format comes from the suffix (PLOT_SUFFIXES); a folder, an empty name or another
    suffix raise OutputError naming the file (plot_target_problem). Returns the path written.
    """
    problem = plot_target_problem(target)
    if problem is not None:
        raise OutputError(f"{target or '(empty)'}: cannot write plot: {problem}")
    path = Path(target)
    suffix = path.suffix.lower().lstrip(".")
    try:
        tmp = _Temporary(path, f".{suffix}")
        os.close(tmp.fd)
    except OSError as exc:
        raise OutputError(f"{target}: cannot write plot: {exc.strerror or exc}") from None
    try:
        fig.savefig(tmp.name, dpi=dpi, format=suffix)
        tmp.put_in_place()
    except BaseException as exc:
        tmp.remove()
        if isinstance(exc, OSError):
            raise OutputError(f"{target}: cannot write plot: {exc.strerror or exc}") from None
        raise
    return path
