"""The "how to add" recipes of docs/architecture.md, followed to the letter with a throwaway
model: each new model is one object in its module's registry, and from then on the file
key, helicalc.load, the solver and the listing take it. Each runs in a fresh interpreter,
because the schema's Literal choices are read from the registry when the schema is first
imported (a model registered later is not a file choice in that process)."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

RUN_TIMEOUT_S = 120


def _run(code: str) -> dict:
    proc = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True,
                          timeout=RUN_TIMEOUT_S)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_a_tip_loss_model_is_one_object_in_the_registry():
    """A constant factor F = 0.9 registered in LOSS_MODELS: solver.tip_loss takes it, the solve
    uses it (thrust at the same collective below the no-loss thrust: a smaller F means more
    induced velocity per unit thrust, Ning 2014 eq. 5), helicalc models lists it."""
    out = _run("""
        import json
        from dataclasses import dataclass
        from typing import ClassVar
        from helicalc.theory import losses

        @dataclass(frozen=True)
        class ConstantLoss:
            name: str = "constant-0.9"
            summary: ClassVar[str] = "F = 0.9 (a throwaway model)"
            active: ClassVar[bool] = True
            def tip(self, blades, r_over_r, abs_sin_phi): return 0.9
            def root(self, blades, r_over_r, root_cutout_ratio, abs_sin_phi): return 0.9
            def tip_constant(self, blades, r_over_r): return None
            def root_constant(self, blades, r_over_r, root_cutout_ratio): return None
            def factor(self, constant, abs_sin_phi): return 0.9

        losses.LOSS_MODELS["constant-0.9"] = ConstantLoss()
        import helicalc
        from helicalc import models
        thrust = {name: float(helicalc.solve(helicalc.load("default", tip_loss=name)).thrust_n[0])
                  for name in ("constant-0.9", "none")}
        listed = [r["name"] for r in models.describe() if r["kind"] == "tip_loss"]
        print(json.dumps({"thrust": thrust, "listed": listed}))
    """)
    assert "constant-0.9" in out["listed"]
    assert out["thrust"]["constant-0.9"] < out["thrust"]["none"]


def test_an_unregistered_model_name_is_refused_naming_the_key():
    """The same name without the registry entry is a one-line ConfigError at solver.tip_loss."""
    out = _run("""
        import json
        import helicalc
        try:
            helicalc.load("default", tip_loss="constant-0.9")
            print(json.dumps({"key": None}))
        except helicalc.ConfigError as exc:
            print(json.dumps({"key": exc.key, "text": str(exc)}))
    """)
    assert out["key"] is not None and "tip_loss" in out["key"]
    assert "prandtl" in out["text"] and "none" in out["text"]
