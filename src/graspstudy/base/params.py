"""Stage parameters: documented defaults, overridden by the config, unknown keys refused."""

from __future__ import annotations


def with_defaults(params: dict, defaults: dict, what: str) -> dict:
    """``defaults`` updated by ``params``; an unknown key raises ``ValueError`` naming it."""
    unknown = sorted(set(params) - set(defaults))
    if unknown:
        raise ValueError(f"unknown {what} parameter {unknown[0]!r}; known: {', '.join(defaults)}")
    return {**defaults, **params}


class Range:
    """A setting's plausible values: ``low`` to ``high`` (both included) in ``unit``; an
    ``integer`` setting takes whole numbers only. Values outside are refused before any job:
    a timestep of 1e-9 hangs a trial, one of 1e9 or infinity makes it explode."""

    def __init__(self, low, high, unit="", integer=False):
        self.low, self.high, self.unit, self.integer = low, high, unit, integer

    def __repr__(self) -> str:
        unit = f" {self.unit}" if self.unit else ""
        kind = "an integer" if self.integer else "a number"
        return f"{kind} in [{self.low:g}, {self.high:g}]{unit}"

    def check(self, value, name: str):
        """``value`` as a float (an int for an integer setting); else ``ValueError`` naming
        ``name``, the range and its unit."""
        number = (int,) if self.integer else (int, float)
        if (
            isinstance(value, bool)
            or not isinstance(value, number)
            or not (self.low <= value <= self.high)
        ):
            raise ValueError(f"{name} must be {self!r}, got {shown(value)}")
        return int(value) if self.integer else float(value)


SHOWN = 80  # characters of an offending value shown in a message


def shown(value) -> str:
    """``value`` as a message shows it: its repr, cut to ``SHOWN`` characters (a message
    names a value, never repeats a 100 KB one)."""
    import reprlib

    short = reprlib.Repr()
    short.maxlevel, short.maxlist, short.maxdict = 3, 6, 6
    short.maxstring = short.maxother = SHOWN
    text = short.repr(value)
    return text if len(text) <= SHOWN else text[: SHOWN - 3] + "..."
