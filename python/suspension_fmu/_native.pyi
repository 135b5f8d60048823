"""Type stubs of the extension module (python/src/lib.rs). Tables come back as
(columns, row-major float64 bytes in native order)."""

from typing import Any

Pairs = list[tuple[str, float]]
TableBytes = tuple[list[str], bytes]

def models() -> list[str]: ...
def variables(model: str) -> list[dict[str, Any]]: ...
def simulate(
    model: str,
    parameters: Pairs,
    road: Pairs | None,
    inputs: list[tuple[str, list[float]]],
    times: list[float],
    outputs: list[str],
) -> TableBytes: ...
def check_run(
    model: str, parameters: Pairs, road: Pairs | None, inputs: list[tuple[str, list[float]]], times: list[float]
) -> None: ...
def design_metrics(
    model: str, parameters: Pairs, road: Pairs | None, inputs: list[tuple[str, list[float]]], times: list[float]
) -> dict[str, float]: ...
def analyze_json(args: list[str]) -> dict[str, Any]: ...
def frequency_response(model: str, parameters: Pairs, frequencies: list[float]) -> TableBytes: ...
def sweep_grid(model: str, parameters: Pairs, grid: list[tuple[str, list[float]]], road_class: str, speed: float) -> TableBytes: ...
