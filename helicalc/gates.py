"""Requirements on output records: ``figure_of_merit >= 0.70``, checked row by row.

A gate is three tokens, read by a small grammar of its own (never Python's eval):

    gate   := KEY OP NUMBER
    KEY    := a record key: a letter or _, then letters, digits or _ (thrust_n, figure_of_merit)
    OP     := <  |  <=  |  >  |  >=  |  ==  |  !=
    NUMBER := [+-] digits [. digits] [e|E [+-] digits]   (no unit: the unit is in the key)

with any spaces between the tokens. The keys a gate may name are the numeric keys of the
command's records (the result columns' own keys: helicalc.commands.batch.gate_keys). A row
passes a gate when its value compares as asked; a row without a value there (a point that
did not converge, a quantity that has none at that point) fails it: a requirement that
cannot be shown to hold is not met.
"""

from __future__ import annotations

import math
import operator
import re
from collections.abc import Iterable
from dataclasses import dataclass

GRAMMAR = "KEY OP NUMBER, OP one of < <= > >= == != (e.g. 'figure_of_merit >= 0.70')"
"""The grammar in one line, for error messages and help texts."""

_OPERATORS = {"<=": operator.le, ">=": operator.ge, "==": operator.eq, "!=": operator.ne,
              "<": operator.lt, ">": operator.gt}
_TOKEN = re.compile(
    r"\s*(?:(?P<key>[A-Za-z_][A-Za-z0-9_]*)|(?P<op><=|>=|==|!=|<|>)"
    r"|(?P<number>[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?))"
)


class GateSyntaxError(ValueError):
    """Text that is not a gate of the grammar, or a key the records do not have: a usage
    error. The message says which and gives the grammar or the allowed keys."""


class GateValueError(ValueError):
    """A gate that reads but whose limit is not a finite number (1e999): bad input."""


def _tokens(text: str) -> list[tuple[str, str]]:
    """(kind, text) of each token, kind one of key, op, number; GateSyntaxError at the first
    character that starts none of them."""
    tokens, at = [], 0
    stripped = text.rstrip()
    while at < len(stripped):
        match = _TOKEN.match(stripped, at)
        if match is None or match.end() == at:
            raise GateSyntaxError(f"{text!r}: cannot read {stripped[at:].strip()!r}; a gate is {GRAMMAR}")
        kind = match.lastgroup
        tokens.append((kind, match.group(kind)))
        at = match.end()
    return tokens


@dataclass(frozen=True)
class Gate:
    """One requirement: the record key, the comparison and the limit (in the key's unit)."""

    key: str
    op: str
    limit: float

    @property
    def text(self) -> str:
        return f"{self.key} {self.op} {self.limit:g}"

    def passes(self, value) -> bool:
        """Whether a record value meets the gate (None or a non-number does not)."""
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            return False
        return _OPERATORS[self.op](value, self.limit)

    def miss(self, value) -> str:
        """What is wrong with a value that fails the gate, and by how much."""
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            return f"{self.key} has no value (limit {self.op} {self.limit:g})"
        off = abs(value - self.limit)
        if self.op in (">", ">="):
            how = f"{off:.4g} below the limit" if value < self.limit else "at the limit"
        elif self.op in ("<", "<="):
            how = f"{off:.4g} above the limit" if value > self.limit else "at the limit"
        elif self.op == "==":
            how = f"off the limit by {off:.4g}"
        else:
            how = "equal to the limit"
        return f"{self.key} = {value:.6g}, {how} ({self.op} {self.limit:g})"


def parse_gate(text: str, allowed_keys: Iterable[str]) -> Gate:
    """The Gate of text (the module's grammar). GateSyntaxError for text that is not a gate
    (naming the grammar) or a key not in allowed_keys (naming them); GateValueError for a
    limit that is not finite."""
    tokens = _tokens(text)
    if [kind for kind, _ in tokens] != ["key", "op", "number"]:
        raise GateSyntaxError(f"{text!r} is not a gate; a gate is {GRAMMAR}")
    (_, key), (_, op), (_, number) = tokens
    allowed = list(allowed_keys)
    if key not in allowed:
        raise GateSyntaxError(f"{text!r}: unknown key {key!r} (allowed: {', '.join(allowed)})")
    limit = float(number)
    if not math.isfinite(limit):
        raise GateValueError(f"{text!r}: the limit must be a finite number (got {number})")
    return Gate(key, op, limit)


@dataclass(frozen=True)
class GateFailure:
    """A record that fails a gate: its source (rotor file or name), point (1-based, in the
    rotor's records), the gate and the value found (None: no value)."""

    source: str
    point: int
    gate: Gate
    value: object

    def detail(self) -> str:
        """One line: point, key, value, limit (and by how much)."""
        return f"point {self.point}: {self.gate.miss(self.value)}"

    def text(self) -> str:
        """detail() after the source."""
        return f"{self.source}: {self.detail()}"


def check(gates: Iterable[Gate], source: str, rows: list[dict]) -> list[GateFailure]:
    """Every (row, gate) of one rotor's records that fails, row by row, gates in order."""
    gates = list(gates)
    return [GateFailure(source, point, gate, row.get(gate.key))
            for point, row in enumerate(rows, start=1) for gate in gates if not gate.passes(row.get(gate.key))]
