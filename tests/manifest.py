"""The generated manifest of every model (modelDescription/models.json, written by
`suspension describe` from the registry and the variable tables; a Rust test keeps it
current) and the checks each model folder declares (src/models/*/checks.toml). The
generic tests take their model lists from here, so a new model needs no edit to them."""

import json
import pathlib
import tomllib

ROOT = pathlib.Path(__file__).resolve().parent.parent

MODELS = {m["identifier"]: m for m in json.loads((ROOT / "modelDescription" / "models.json").read_text())["models"]}


def _checks():
    found = {}
    for path in sorted((ROOT / "src").rglob("checks.toml")):
        with open(path, "rb") as f:
            data = tomllib.load(f)
        model = data.get("model")
        if model not in MODELS:
            raise ValueError(f"{path}: model = {model!r} is not a registered model")
        found[model] = data
    return found


CHECKS = _checks()


def models(*, model_exchange=None, linear=None, switch=None):
    """The registered models (in registry order) that offer Model Exchange, are linear
    plants, or have the switch of a capability (e.g. "statistics"), as asked."""
    return [name for name, m in MODELS.items()
            if (model_exchange is None or m["model_exchange"] == model_exchange)
            and (linear is None or m["linear"] == linear)
            and (switch is None or switch in m["switches"])]


def states(model):
    """The model's continuous states, in table order."""
    return MODELS[model]["states"]


def checks(model, part):
    """The part of a model's checks.toml (an empty dict when it declares none)."""
    return CHECKS.get(model, {}).get(part, {})


def with_checks(part):
    """The models whose checks.toml has this part."""
    return [name for name in MODELS if part in CHECKS.get(name, {})]
