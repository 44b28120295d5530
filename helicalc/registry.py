"""The generic model registry: each kind of model, the module that holds its registry, and the
lookup of a model by name.

This module imports no physics, so every model module can import it (``lookup``) without an
import cycle. A kind's module is named here as a string and imported only when that kind is
asked for (``registry(kind)``), which keeps start-up lazy: the rotor file's schema asks for the
choices, the solver for the objects. The listing with the defaults is helicalc.models'.
"""

from __future__ import annotations

import importlib

KINDS = {  # kind -> (module, registry): imported only when the kind is asked for
    "tip_loss": ("helicalc.theory.losses", "LOSS_MODELS"),
    "root_loss": ("helicalc.theory.losses", "LOSS_MODELS"),
    "inflow": ("helicalc.theory.inflow", "INFLOW_MODELS"),
    "forward_inflow": ("helicalc.theory.forward.inflow", "FORWARD_INFLOW_MODELS"),
    "flapping": ("helicalc.theory.forward.options", "FLAPPING_MODELS"),
    "compressibility": ("helicalc.airfoil.compressibility", "COMPRESSIBILITY"),
    "method": ("helicalc.methods", "METHODS"),
}
"""The kinds of model choice, in the order of the listing (``helicalc models``)."""


def registry(kind: str) -> dict:
    """The registry of one kind of model, name -> object (its module imported on first use)."""
    module, name = KINDS[kind]
    return getattr(importlib.import_module(module), name)


def choices(kind: str) -> tuple[str, ...]:
    """The model names of one kind, in registry order."""
    return tuple(registry(kind))


def get(kind: str, name):
    """The model object of a kind by name (an object is returned as it is); ValueError naming
    the allowed names."""
    return lookup(registry(kind), kind, name)


def lookup(table: dict, what: str, model):
    """The object of table called model (a model object is returned as it is); ValueError
    "<what> must be one of (...)" for an unknown name. Every registry's lookup."""
    if not isinstance(model, str):
        return model
    try:
        return table[model]
    except KeyError:
        raise ValueError(f"{what} must be one of {tuple(table)} (got {model!r})") from None
