"""Paper 1's analyses of a linear model, natively: the state space, modes,
stability, transfer functions, frequency response, random-road RMS, LQR and sweeps.

The numbers are the ones ``suspension analyze --json`` prints for the same
parameters (the same Rust code, run in this process); matrices and polynomials come
as numpy arrays, results as dataclasses, tables as pandas DataFrames."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np
import pandas as pd

from . import _native
from ._core import Parameters, ROAD_CLASSES, _finite, _frame, _pairs
from ._errors import SuspensionError


@dataclass(frozen=True)
class Mode:
    """One mode: a pair of eigenvalues and what moves."""

    name: str
    natural_frequency_hz: float
    damped_frequency_hz: float
    damping_ratio: float
    oscillatory: bool
    eigenvalues: np.ndarray
    #: Each motion's share of the mode's kinetic energy (QuarterCar: the body's).
    participation: dict[str, float]


@dataclass(frozen=True)
class TransferFunction:
    """num(s) / den(s), coefficients from the highest power; den is monic."""

    num: np.ndarray
    den: np.ndarray
    dc_gain: float

    def __call__(self, s: complex | np.ndarray) -> complex | np.ndarray:
        """The value at the complex frequency ``s`` [rad/s]."""
        return np.polyval(self.num, s) / np.polyval(self.den, s)


@dataclass(frozen=True)
class Stability:
    stable: bool
    description: str
    #: The largest real part of the eigenvalues [1/s].
    largest_real_part: float


@dataclass(frozen=True)
class Analysis:
    """Everything paper 1 asks of a linear model's state space x' = A x + B u,
    y = C x + D u + E u'."""

    model: str
    parameters: dict[str, float]
    states: list[str]
    inputs: list[str]
    outputs: list[str]
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    E: np.ndarray
    eigenvalues: np.ndarray
    modes: list[Mode]
    stability: Stability
    transfer_functions: dict[str, TransferFunction]
    #: Deflections at rest under gravity [m], from the unloaded springs.
    static_deflection: dict[str, float]
    #: The whole ``suspension analyze --json`` object (controllability, observability...).
    raw: dict = field(repr=False)


def _complex(pairs) -> np.ndarray:
    return np.array([complex(re, im) for re, im in pairs], dtype=complex)


def _args(model: str, params: Parameters | None) -> list[str]:
    args = ["--model", model]
    for name, value in _pairs(params, "params"):
        args += ["--param", f"{name}={value!r}"]
    return args


def analyze(model: str = "QuarterCar", params: Parameters | None = None) -> Analysis:
    """The analysis of the linear ``model`` with ``params`` (the rest at their
    defaults, SI units: Ms, Mu [kg], Ks, Kt [N/m], Bs, Bt [N.s/m])."""
    raw = _native.analyze_json(_args(model, params))
    modes = [
        Mode(
            name=m["name"],
            natural_frequency_hz=m["natural_frequency_hz"],
            damped_frequency_hz=m["damped_frequency_hz"],
            damping_ratio=m["damping_ratio"],
            oscillatory=m["oscillatory"],
            eigenvalues=_complex(m["eigenvalues"]),
            participation=m.get("participation", {"body": m.get("body_participation")}),
        )
        for m in raw["modes"]
    ]
    transfer = {
        name: TransferFunction(np.array(tf["num"], dtype=float), np.array(tf["den"], dtype=float), raw["dc_gain"][name])
        for name, tf in raw["transfer_functions"].items()
    }
    return Analysis(
        model=raw.get("model", model),
        parameters=dict(raw["parameters"]),
        states=list(raw["states"]),
        inputs=list(raw["inputs"]),
        outputs=list(raw["outputs"]),
        A=np.array(raw["A"], dtype=float),
        B=np.array(raw["B"], dtype=float),
        C=np.array(raw["C"], dtype=float),
        D=np.array(raw["D"], dtype=float),
        E=np.array(raw["E"], dtype=float),
        eigenvalues=_complex(raw["eigenvalues"]),
        modes=modes,
        stability=Stability(raw["stable"], raw["stability"], raw["largest_real_part"]),
        transfer_functions=transfer,
        static_deflection=dict(raw["static_deflection"]),
        raw=raw,
    )


def modes(model: str = "QuarterCar", params: Parameters | None = None) -> list[Mode]:
    """The modes of ``model``: frequency [Hz], damping ratio and shape of each."""
    return analyze(model, params).modes


def stability(model: str = "QuarterCar", params: Parameters | None = None) -> Stability:
    """Whether ``model`` is asymptotically stable, from its eigenvalues."""
    return analyze(model, params).stability


def transfer_functions(model: str = "QuarterCar", params: Parameters | None = None) -> dict[str, TransferFunction]:
    """Every transfer function ``output/input`` of ``model`` (QuarterCar's ``zs/zr`` is
    paper 1's Zs/Zr)."""
    return analyze(model, params).transfer_functions


def frequency_response(
    model: str = "QuarterCar",
    params: Parameters | None = None,
    frequencies: Sequence[float] | None = None,
) -> pd.DataFrame:
    """Magnitude [dB] and unwrapped phase [deg] of every transfer function at
    ``frequencies`` [Hz] (default: 400 log-spaced from 0.1 to 100 Hz), one row per
    frequency, columns ``<name>_magnitude_db`` and ``<name>_phase_deg``."""
    if frequencies is None:
        frequencies = np.logspace(-1, 2, 400)
    frequencies = np.asarray(frequencies, dtype=np.float64).ravel().tolist()
    columns, data = _native.frequency_response(model, _pairs(params, "params"), frequencies)
    return _frame(columns, data)


@dataclass(frozen=True)
class RandomRoad:
    """The exact stationary statistics on an ISO 8608 road."""

    model: str
    road_class: str
    speed: float
    #: The ISO 2631-1 Wk-weighted RMS acceleration of the body or seat [m/s2].
    comfort_rms: float
    #: The RMS of every output that stays bounded, by name.
    rms: dict[str, float]
    #: Outputs that follow the road's displacement (no stationary RMS).
    follows_the_road: list[str]
    raw: dict = field(repr=False)


def _road_args(road_class: str, speed: float) -> list[str]:
    if not isinstance(road_class, str) or len(road_class) != 1 or road_class.upper() not in ROAD_CLASSES:
        raise SuspensionError(f"road class {road_class!r} is not one of ISO 8608's A to H", "road_class")
    return ["--road", f"iso:{road_class.upper()}", "--speed", repr(_finite(speed, "speed"))]


def random_road(
    model: str = "QuarterCar",
    params: Parameters | None = None,
    road_class: str = "C",
    speed: float = 20.0,
) -> RandomRoad:
    """The exact RMS of every output on an ISO 8608 road of ``road_class`` at
    ``speed`` [m/s], and the Wk comfort figure."""
    raw = _native.analyze_json(_args(model, params) + _road_args(road_class, speed))
    return RandomRoad(
        model=raw["model"],
        road_class=road_class.upper(),
        speed=float(speed),
        comfort_rms=raw["comfort"]["rms"],
        rms=dict(raw["rms"]),
        follows_the_road=list(raw["follows_the_road"]),
        raw=raw,
    )


@dataclass(frozen=True)
class Regulator:
    """The LQR state feedback Fa = -K x of the active quarter car."""

    #: The state x = (susp_defl, vs, tire_defl, vu).
    state: list[str]
    #: The gains in the order of ``state`` [N/m, N.s/m, N/m, N.s/m].
    K: np.ndarray
    closed_loop_eigenvalues: np.ndarray
    P: np.ndarray
    raw: dict = field(repr=False)


def lqr(
    params: Parameters | None = None,
    q_travel: float = 1e4,
    q_tire: float = 1e5,
    r_force: float = 1e-8,
) -> Regulator:
    """The LQR of QuarterCar with an actuator force Fa, minimising the integral of
    acc_s^2 + q_travel susp_defl^2 + q_tire tire_defl^2 + r_force Fa^2."""
    weights = ["--lqr", "--q-travel", repr(_finite(q_travel, "q_travel")), "--q-tire",
               repr(_finite(q_tire, "q_tire")), "--r-force", repr(_finite(r_force, "r_force"))]
    raw = _native.analyze_json(_args("QuarterCar", params) + weights)
    return Regulator(
        state=list(raw["state"]),
        K=np.array([raw["gains"][f"K_{name}"] for name in raw["state"]], dtype=float),
        closed_loop_eigenvalues=_complex(raw["closed_loop_eigenvalues"]),
        P=np.array(raw["P"], dtype=float),
        raw=raw,
    )


def sweep(
    model: str = "QuarterCar",
    grid: Mapping[str, Sequence[float]] | None = None,
    road_class: str = "C",
    speed: float = 20.0,
    params: Parameters | None = None,
) -> pd.DataFrame:
    """The exact random-road figures (``rms_acc_s_wk`` comfort, ``rms_tire_force``,
    ``rms_susp_defl``, per corner for a car) of every combination of the values in
    ``grid`` (name -> values; the first varies slowest), on every core. One row per
    design: the swept parameters, then the figures."""
    if not grid:
        raise SuspensionError("sweep needs a grid: {name: values, ...}", "grid")
    axes = [(name, np.asarray(values, dtype=np.float64).ravel().tolist()) for name, values in grid.items()]
    _road_args(road_class, speed)
    columns, data = _native.sweep_grid(model, _pairs(params, "params"), axes, road_class.upper(), float(speed))
    return _frame(columns, data)
