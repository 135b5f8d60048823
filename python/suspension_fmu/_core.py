"""The models, their FMUs, and native runs.

A native run drives the same Rust instance the FMU's C functions drive, step for
step as an FMI 2.0 Co-Simulation master does, so its numbers are the FMU's, bit for
bit (tests/test_python_package.py checks it against fmpy)."""

from __future__ import annotations

import importlib.resources
import math
import pathlib
from typing import Mapping, Sequence

import numpy as np
import pandas as pd

from . import _native
from ._errors import SuspensionError

Parameters = Mapping[str, float]

#: ISO 8608 road classes, A (very good) to H (very poor).
ROAD_CLASSES = "ABCDEFGH"


def models() -> list[str]:
    """Every model this package serves (their FMUs' model identifiers)."""
    return list(_native.models())


def variables(model: str) -> pd.DataFrame:
    """The variable table of ``model``: name, value reference, causality, variability,
    type, start value, unit and description, one row per variable."""
    return pd.DataFrame(_native.variables(model)).set_index("name")


def fmu_path(model: str, fmi_version: int = 2) -> pathlib.Path:
    """The path of the FMU of ``model`` shipped with this package, for fmpy or any
    other importer: ``fmi_version`` 2 (FMI 2.0, Co-Simulation and Model Exchange) or
    3 (FMI 3.0)."""
    if fmi_version not in (2, 3):
        raise SuspensionError(f"fmi_version must be 2 or 3, not {fmi_version!r}", "fmi_version")
    if model not in models():
        raise SuspensionError(f"unknown model {model!r} (expected one of {', '.join(models())})", "model")
    folder = importlib.resources.files("suspension_fmu") / "fmus"
    if fmi_version == 3:
        folder = folder / "fmi3"
    path = pathlib.Path(str(folder / f"{model}.fmu"))
    if not path.is_file():
        raise FileNotFoundError(
            f"{path} is missing: this build of suspension_fmu has no FMUs "
            "(install it with `pip install .` from the repository, which packs them)"
        )
    return path


def iso_road(road_class: str = "C", seed: int = 1, speed: float = 20.0) -> dict[str, float]:
    """The road model's parameters for an ISO 8608 random road of class ``road_class``
    (A to H) with the random phases of ``seed``, driven over at ``speed`` [m/s]."""
    if not isinstance(road_class, str) or road_class.upper() not in ROAD_CLASSES or len(road_class) != 1:
        raise SuspensionError(f"road class {road_class!r} is not one of ISO 8608's A to H", "road_class")
    return {"profile": 5, "iso_class": ROAD_CLASSES.index(road_class.upper()) + 1,
            "iso_seed": seed, "speed": speed}


def _pairs(values: Parameters | None, label: str) -> list[tuple[str, float]]:
    """``values`` as (name, float) pairs; bools and ints become 0/1 and exact floats."""
    if values is None:
        return []
    if not isinstance(values, Mapping):
        raise SuspensionError(f"{label} must be a mapping of names to numbers, not {type(values).__name__}", label)
    pairs = []
    for name, value in values.items():
        if not isinstance(name, str):
            raise SuspensionError(f"{label}: the name {name!r} is not a string", label)
        try:
            pairs.append((name, float(value)))
        except (TypeError, ValueError):
            raise SuspensionError(f"{name} = {value!r} is not a number", name) from None
    return pairs


def _frame(columns: Sequence[str], data: bytes) -> pd.DataFrame:
    values = np.frombuffer(data, dtype=np.float64).reshape(-1, len(columns))
    return pd.DataFrame(values.copy(), columns=list(columns))


def _times(t) -> list[float]:
    try:
        times = np.asarray(t, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        raise SuspensionError("t must be a sequence of times [s]", "t") from None
    return times.tolist()


def simulate(
    model: str,
    params: Parameters | None = None,
    *,
    t,
    road: Parameters | str | None = None,
    inputs: Mapping[str, Sequence[float]] | None = None,
    held: Sequence[str] = (),
    outputs: Sequence[str] | None = None,
) -> pd.DataFrame:
    """Run ``model`` natively and return one row per time of ``t``, the column
    ``time`` [s] first, then the outputs (every output, or those named).

    ``params`` sets parameters (and inputs held at a value) by name, in the model
    description's units (kg, N/m, N.s/m, m). ``road`` couples the road model (Road or
    VehicleRoad, whichever has the model's road inputs): a dict of its parameters, for
    example :func:`iso_road`, or ``"iso:C"``; each road input then gets the road's
    value and exact derivative at every time. ``inputs`` gives inputs sampled at the
    times of ``t``, linear in between; those named in ``held`` are held over each step
    instead (a valve or a switch: the Rig's ``valve``). The steps are the intervals of
    ``t``.

    Raises :class:`SuspensionError` naming the parameter for any bad input, before
    the run starts; a refusal during the run (too many switches in a step) names
    what the model named.
    """
    if isinstance(road, str):
        kind, _, road_class = road.partition(":")
        if kind != "iso":
            raise SuspensionError(f"road {road!r}: expected \"iso:A\" to \"iso:H\" or a dict of road parameters", "road")
        road = iso_road(road_class)
    times = _times(t)
    sampled = []
    for name, values in (inputs or {}).items():
        sampled.append((name, np.asarray(values, dtype=np.float64).ravel().tolist()))
    columns, data = _native.simulate(
        model,
        _pairs(params, "params"),
        None if road is None else _pairs(road, "road"),
        sampled,
        [str(name) for name in held],
        times,
        list(outputs or []),
    )
    return _frame(columns, data)


def _finite(value: float, name: str) -> float:
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise SuspensionError(f"{name} = {value!r} is not a number", name) from None
    if not math.isfinite(value):
        raise SuspensionError(f"{name} = {value} is not finite", name)
    return value
