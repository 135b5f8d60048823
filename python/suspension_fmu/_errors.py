"""The one exception the package raises for bad input."""


class SuspensionError(ValueError):
    """An input the core refused.

    ``parameter`` names the parameter (or argument) the refusal is about, or is None
    when the reason names no single one; ``reason`` says why, in the core's words.
    """

    def __init__(self, reason: str, parameter: "str | None" = None):
        super().__init__(reason if parameter is None or parameter in reason else f"{parameter}: {reason}")
        self.reason = reason
        self.parameter = parameter
