"""suspension_fmu: vehicle-suspension plants (the seed papers' quarter car, the half
and full car, a corner, a body, roads) from Python, computed by the same Rust core as
the FMUs that ship inside this package.

- :func:`fmu_path` gives the path of a shipped FMU for fmpy or any FMI importer;
- :func:`simulate` runs a model natively, equal to the FMU bit for bit;
- :func:`analyze`, :func:`modes`, :func:`frequency_response`, :func:`random_road`,
  :func:`lqr` and :func:`sweep` are paper 1's analyses;
- :func:`campaign` spreads nonlinear design studies over a Dask cluster.

Every bad input raises :class:`SuspensionError` (a ValueError) naming the parameter.
Units are SI throughout: kg, N/m, N.s/m, m, s, Hz."""

from ._core import fmu_path, iso_road, models, simulate, variables
from ._errors import SuspensionError
from .analysis import (
    Analysis,
    Mode,
    RandomRoad,
    Regulator,
    Stability,
    TransferFunction,
    analyze,
    frequency_response,
    lqr,
    modes,
    random_road,
    stability,
    sweep,
    transfer_functions,
)
from .campaign import campaign

__all__ = [
    "Analysis", "Mode", "RandomRoad", "Regulator", "Stability", "SuspensionError", "TransferFunction",
    "analyze", "campaign", "fmu_path", "frequency_response", "iso_road", "lqr", "models", "modes",
    "random_road", "simulate", "stability", "sweep", "transfer_functions", "variables",
]
