"""helicalc.output.files: files are written whole or not at all; what a target is."""

from __future__ import annotations

import io
import os
import re
import sys
from pathlib import Path

import pytest

from helicalc.output import files
from helicalc.output.files import OutputError, write_output

# ----------------------------------------------------------------------------- write_output

def _leftovers(folder: Path, name: str) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name != name)


def test_write_output_to_stdout(capsys):
    write_output("a,b\n1,2\n", "-")
    assert capsys.readouterr().out == "a,b\n1,2\n"


def test_write_output_writes_the_file_and_nothing_else(tmp_path):
    target = tmp_path / "out.csv"
    write_output("a,b\n1,2\n", str(target))
    assert target.read_bytes() == b"a,b\n1,2\n"  # newline="": no translation
    assert _leftovers(tmp_path, "out.csv") == []
    write_output("c\n", str(target))  # replacing an existing file
    assert target.read_text() == "c\n"
    assert _leftovers(tmp_path, "out.csv") == []


def test_write_output_relative_path(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    write_output("x\n", "plain.csv")
    assert (tmp_path / "plain.csv").read_text() == "x\n"
    assert _leftovers(tmp_path, "plain.csv") == []


def test_failed_rename_keeps_the_old_file_and_leaves_no_temp(tmp_path, monkeypatch):
    target = tmp_path / "out.csv"
    target.write_text("old contents\n")

    def broken_replace(src, dst):
        assert Path(src).exists()  # the new text was complete in the temporary file
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(files.os, "replace", broken_replace)
    with pytest.raises(OSError, match="No space left"):
        write_output("new contents\n" * 1000, str(target))
    assert target.read_text() == "old contents\n"  # not truncated, not half-written
    assert _leftovers(tmp_path, "out.csv") == []


def test_failed_write_keeps_the_old_file_and_leaves_no_temp(tmp_path):
    target = tmp_path / "out.csv"
    target.write_text("old contents\n")
    # a lone surrogate cannot be encoded as UTF-8: the write itself fails part way
    with pytest.raises(UnicodeEncodeError):
        write_output("header\n" * 1000 + "\ud800\n", str(target))
    assert target.read_text() == "old contents\n"
    assert _leftovers(tmp_path, "out.csv") == []


def test_interrupted_write_leaves_no_temp(tmp_path, monkeypatch):
    """KeyboardInterrupt (Ctrl-C during a long write) cleans up too, and no file appears."""
    target = tmp_path / "new.csv"

    def interrupted(src, dst):
        raise KeyboardInterrupt

    monkeypatch.setattr(files.os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_output("x\n", str(target))
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(os.name != "posix", reason="POSIX file modes")
def test_written_file_has_the_usual_permissions(tmp_path):
    umask = os.umask(0o022)
    os.umask(umask)
    target = tmp_path / "out.csv"
    write_output("x\n", str(target))
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask


# ----------------------------------------------------------------------------- what a target is

def test_write_output_writes_into_a_device_without_replacing_it():
    # /dev/null stands for any device or pipe: it is written, never renamed over
    write_output("a,b\n1,2\n", "/dev/null")
    assert Path("/dev/null").is_char_device()


def test_write_output_follows_a_symbolic_link(tmp_path):
    real = tmp_path / "real.csv"
    real.write_text("old\n")
    link = tmp_path / "link.csv"
    link.symlink_to(real)
    write_output("new\n", str(link))
    assert link.is_symlink() and real.read_text() == "new\n"


def test_write_output_refuses_a_read_only_file(tmp_path, monkeypatch):
    target = tmp_path / "kept.csv"
    target.write_text("precious\n")
    # root may write anything, so the permission check is simulated
    monkeypatch.setattr(os, "access", lambda path, mode: False)
    with pytest.raises(OutputError, match="read-only"):
        write_output("new\n", str(target))
    assert target.read_text() == "precious\n"


def test_write_output_to_a_full_stdout_is_an_output_error(monkeypatch):
    class Full(io.StringIO):
        def write(self, text):
            raise OSError(28, "No space left on device")

    monkeypatch.setattr("sys.stdout", Full())
    with pytest.raises(OutputError, match="No space left"):
        write_output("x\n", "-")


def test_a_closed_stdout_is_an_output_error(monkeypatch):
    monkeypatch.setattr(sys, "stdout", None)
    with pytest.raises(OutputError, match="stdout is closed"):
        write_output("x\n", "-")


# ----------------------------------------------------------------------------- save_figure

class _Figure:
    """What save_figure uses of a matplotlib figure: its canvas's formats and savefig."""

    def __init__(self, fail: BaseException | None = None):
        self.fail = fail
        self.canvas = self

    def get_supported_filetypes(self):
        return {"png": "Portable Network Graphics", "svg": "Scalable Vector Graphics"}

    def savefig(self, name, dpi, format):
        Path(name).write_text(f"{format} at {dpi} dpi\n")
        if self.fail is not None:
            raise self.fail


def test_save_figure_writes_the_file_and_nothing_else(tmp_path):
    target = tmp_path / "states.png"
    assert files.save_figure(_Figure(), str(target), dpi=90) == target
    assert target.read_text() == "png at 90 dpi\n"
    assert _leftovers(tmp_path, "states.png") == []


@pytest.mark.parametrize("fail", [OSError(28, "No space left on device"), KeyboardInterrupt()])
def test_a_failed_figure_keeps_the_old_file_and_leaves_no_temp(tmp_path, fail):
    target = tmp_path / "states.svg"
    target.write_text("old plot\n")
    with pytest.raises(OutputError if isinstance(fail, OSError) else KeyboardInterrupt):
        files.save_figure(_Figure(fail), str(target))
    assert target.read_text() == "old plot\n"
    assert _leftovers(tmp_path, "states.svg") == []


@pytest.mark.parametrize("name, reason", [("states.gif", "unknown format '.gif'"), ("", "give a file name")])
def test_save_figure_refuses_what_it_cannot_write(tmp_path, monkeypatch, name, reason):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(OutputError, match=reason):
        files.save_figure(_Figure(), name)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name, reason", [("adir", "is a folder"), ("adir.png", "is a folder"),
                                          ("/dev/full", "unknown format '(none)'"), ("map", "unknown format")])
def test_a_plot_needs_a_file_name_with_an_image_suffix(tmp_path, monkeypatch, name, reason):
    """The one rule of a plot's name (plot_target_problem, what the command line checks first):
    a folder, a device or a name without an image suffix is refused naming the allowed ones;
    a1e610f's disc plot wrote adir.png, /dev/full.png."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "adir").mkdir()
    (tmp_path / "adir.png").mkdir()
    problem = files.plot_target_problem(name)
    assert reason in problem and "(allowed: .png, .pdf, .svg" in problem
    with pytest.raises(OutputError, match=re.escape(reason)):
        files.save_figure(_Figure(), name)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["adir", "adir.png"]
    assert files.plot_target_problem("states.PNG") is None


def test_the_disc_plot_is_written_through_save_figure(tmp_path, monkeypatch):
    """disc --plot renders to a temporary file beside the target, then renames it (save_figure)."""
    import inspect

    from helicalc.commands import disc_plot

    assert "save_figure(fig, path" in inspect.getsource(disc_plot.plot_disc)
    assert "savefig" not in inspect.getsource(disc_plot.plot_disc)
