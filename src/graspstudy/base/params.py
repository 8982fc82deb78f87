"""Stage parameters: documented defaults, overridden by the config, unknown keys refused."""

from __future__ import annotations


def with_defaults(params: dict, defaults: dict, what: str) -> dict:
    """``defaults`` updated by ``params``; an unknown key raises ``ValueError`` naming it."""
    unknown = sorted(set(params) - set(defaults))
    if unknown:
        raise ValueError(f"unknown {what} parameter {unknown[0]!r}; known: {', '.join(defaults)}")
    return {**defaults, **params}
