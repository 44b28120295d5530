"""helicalc.output.streams: text from input echoed safely, messages that never fail."""

from __future__ import annotations

import sys

import pytest

from helicalc.output.streams import message, printable


@pytest.mark.parametrize("raw, shown", [
    ("plain name", "plain name"),
    ("\x1b[31mred\x1b[0m", "\\x1b[31mred\\x1b[0m"),
    ("bell\x07 cr\r nl\n", "bell\\x07 cr\\r nl\\n"),
    ("c1\x9b2J del\x7f", "c1\\x9b2J del\\x7f"),
    ("bidi \u202egnp.exe line\u2028sep", "bidi \\u202egnp.exe line\\u2028sep"),
    ("é Ω 🚁", "é Ω 🚁"),  # printable unicode stays as it is
])
def test_printable_escapes_what_a_terminal_would_obey(raw, shown):
    assert printable(raw) == shown
    assert printable(shown) == shown  # escaping twice changes nothing


def test_messages_escape_and_survive_a_missing_stderr(monkeypatch, capsys):
    message("error: \x1b[31mname")
    assert capsys.readouterr().err == "error: \\x1b[31mname\n"
    monkeypatch.setattr(sys, "stderr", None)
    message("dropped")  # a closed stderr: no exception
