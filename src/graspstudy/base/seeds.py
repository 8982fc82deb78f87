"""Every random choice takes a seed derived from the config's seed and stable names."""

from __future__ import annotations

import zlib

import numpy as np


def derive_seed(base: int, *keys) -> int:
    """A 32-bit seed from ``base`` and names (strings or integers), stable across runs and
    machines (CRC-32, not Python's salted ``hash``)."""
    words = [int(base)] + [zlib.crc32(str(k).encode()) for k in keys]
    return int(np.random.SeedSequence(words).generate_state(1)[0])
