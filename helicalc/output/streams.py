"""The standard streams while the command line runs, and text for people.

standard_streams is the output rules of the command line (a closed or failing
stdout is an OutputError, a broken pipe PipeClosed, a closed or failing stderr
drops messages); message and message_out write a text for people; printable
makes any text from input safe to echo to a terminal.
"""

from __future__ import annotations

import os
import sys

from helicalc.airfoil.table import printable as _escape_controls
from helicalc.output.files import CheckedStdout, write_output

_INVISIBLE = {c: f"\\u{ord(c):04x}" for c in "\u2028\u2029\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069"}


def printable(text) -> str:
    """str(text) safe to echo to a terminal: control characters (C0, DEL, C1: escape codes,
    bells, carriage returns, newlines; helicalc.airfoil.table.printable, as the input errors
    do) and the characters that reorder or break a line (bidirectional overrides, the
    Unicode line and paragraph separators) written as visible escapes. Everything the
    command line echoes from input goes through it: rotor and polar names in table titles,
    headers and cells, option values and file names in messages."""
    text = _escape_controls(text)
    if any(c in _INVISIBLE for c in text):
        text = "".join(_INVISIBLE.get(c, c) for c in text)
    return text


def printable_lines(text: str) -> str:
    """printable of each line of a text of several lines (a table title, a message)."""
    return "\n".join(printable(line) for line in str(text).split("\n"))


# ----------------------------------------------------------------------------- the standard streams

class _Discard:
    """A stream that takes everything and keeps nothing (a closed or failed stderr)."""

    encoding = "utf-8"
    errors = "strict"

    def write(self, text) -> int:
        return len(text)

    def flush(self) -> None:
        pass

    def isatty(self) -> bool:
        return False


class standard_streams:  # used as a function: `with standard_streams():`
    """The output rules of the command line for the block (helicalc.cli.main):

    - a standard stream closed when helicalc started (``>&-``, ``2>&-``) has /dev/null
      opened on its descriptor, so that no file helicalc opens takes its place;
    - stdout: writing to a closed stdout is an OutputError, a broken pipe is PipeClosed
      (files.CheckedStdout);
    - stderr: a closed stderr takes messages and drops them; a failed write to stderr is
      ignored (message). Messages are never a reason to fail.

    On leaving, sys.stdout and sys.stderr are what they were, unless writing to them failed:
    then /dev/null is put on their descriptor, so the interpreter's final flush cannot fail
    again (its status would be 120)."""

    def __enter__(self):
        for fd, stream in ((0, sys.stdin), (1, sys.stdout), (2, sys.stderr)):
            if stream is None:
                try:
                    os.fstat(fd)
                except OSError:
                    os.open(os.devnull, os.O_RDWR)  # the lowest free descriptor: fd itself
        self.stdout, self.stderr = sys.stdout, sys.stderr
        sys.stdout = CheckedStdout(self.stdout)
        sys.stderr = self.stderr if self.stderr is not None else _Discard()
        return self

    def __exit__(self, *exc):
        sys.stdout, sys.stderr = self.stdout, self.stderr
        for stream in (self.stdout, self.stderr):
            try:
                if stream is not None:
                    stream.flush()
            except OSError:
                _to_devnull(stream)
        return False


def _to_devnull(stream) -> None:
    """/dev/null on stream's descriptor (a real file only: not a test's captured stream)."""
    try:
        fd = stream.fileno()
    except (AttributeError, OSError, ValueError):
        return
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, fd)
        os.close(null)
    except OSError:
        pass


def message(text: str) -> None:
    """A message for people: to stderr, each line printable. A closed or failing stderr is
    not an error: the message is dropped (the command's exit code says what happened)."""
    try:
        sys.stderr.write(printable_lines(str(text).rstrip("\n")) + "\n")
        sys.stderr.flush()
    except (AttributeError, OSError, ValueError):  # None, a broken pipe, a closed file
        pass


def message_out(text: str) -> None:
    """A short text for people on stdout (a summary where the data went to a file)."""
    write_output(printable_lines(text.rstrip("\n")) + "\n", "-")
