"""The one registry of model choices: each kind of model, its named objects, its default.

| kind | file key | models | defined in |
|---|---|---|---|
| tip_loss | solver.tip_loss | prandtl, none | helicalc/theory/losses.py |
| root_loss | solver.root_loss | prandtl, none | helicalc/theory/losses.py |
| inflow | solver.inflow | annulus | helicalc/theory/inflow.py |
| forward_inflow | solver.forward_inflow | uniform, linear, annulus | helicalc/theory/forward/inflow.py |
| flapping | solver.flapping | hinged, none | helicalc/theory/forward/options.py |
| compressibility | rotor.compressibility, a polar's own rule | none, prandtl-glauert, karman-tsien | helicalc/airfoil/compressibility.py |

The pydantic Literals of the file schema, the CLI's choices and the docs'
lists are generated from here (``choices(kind)``); the solver receives the
objects (``get(kind, name)``), never the strings. A new model is one object in
its module's registry; nothing here changes.
"""

from __future__ import annotations

_REGISTRIES = {  # kind -> (module, registry): imported only when the kind is asked for
    "tip_loss": ("helicalc.theory.losses", "LOSS_MODELS"),
    "root_loss": ("helicalc.theory.losses", "LOSS_MODELS"),
    "inflow": ("helicalc.theory.inflow", "INFLOW_MODELS"),
    "forward_inflow": ("helicalc.theory.forward.inflow", "FORWARD_INFLOW_MODELS"),
    "flapping": ("helicalc.theory.forward.options", "FLAPPING_MODELS"),
    "compressibility": ("helicalc.airfoil.compressibility", "COMPRESSIBILITY"),
}


def _registry(kind: str) -> dict:
    """The registry of one kind of model (its module imported on first use)."""
    import importlib

    module, name = _REGISTRIES[kind]
    return getattr(importlib.import_module(module), name)


def _registries() -> dict:
    return {kind: _registry(kind) for kind in _REGISTRIES}


def _defaults() -> dict:
    from helicalc.theory.bemt.options import BemtOptions
    from helicalc.theory.forward.options import ForwardOptions

    options, forward = BemtOptions(), ForwardOptions()
    out = {kind: getattr(options, kind).name for kind in ("tip_loss", "root_loss", "inflow")}
    out.update(forward_inflow=forward.inflow.name, flapping=forward.flapping.name)
    return out


def default(kind: str) -> str | None:
    """The default model name of a kind (BemtOptions' default; None for compressibility,
    whose default is the polar file's own rule)."""
    return _defaults().get(kind)


def choices(kind: str) -> tuple[str, ...]:
    """The model names of one kind, in registry order."""
    return tuple(_registry(kind))


def get(kind: str, name: str):
    """The model object of a kind by name; ValueError naming the allowed names."""
    return lookup(_registry(kind), kind, name)


def lookup(registry: dict, what: str, model):
    """The object of registry called model (a model object is returned as it is); ValueError
    "<what> must be one of (...)" for an unknown name. Every registry's lookup."""
    if not isinstance(model, str):
        return model
    try:
        return registry[model]
    except KeyError:
        raise ValueError(f"{what} must be one of {tuple(registry)} (got {model!r})") from None


def describe() -> list[dict]:
    """Every model of every kind: kind, name, default (bool), summary (the model's own
    one-line description), for listings."""
    return [{"kind": kind, "name": name, "default": name == default(kind), "summary": model.summary}
            for kind, registry in _registries().items() for name, model in registry.items()]
