"""Progress bars for long work: live on a terminal, a line every few seconds in a log."""

from __future__ import annotations

import sys

LOG_INTERVAL = 10.0  # s between a log's progress lines


def progress_bar(iterable=None, total=None, desc="", unit="it"):
    """A tqdm bar (its rate and the time that remains) on stderr. Where stderr is a file
    (a workflow job's log), one line every ``LOG_INTERVAL`` seconds instead of a redrawn
    one, so the log reads as a history of the job's progress."""
    from tqdm import tqdm

    if sys.stderr.isatty():
        return tqdm(iterable, total=total, desc=desc, unit=unit)
    return tqdm(
        iterable,
        total=total,
        desc=desc,
        unit=unit,
        file=_Lines(sys.stderr),
        mininterval=LOG_INTERVAL,
        maxinterval=LOG_INTERVAL,
        ascii=True,
    )


class _Lines:
    """A stream that ends each of tqdm's redraws with a newline (tqdm starts them with \\r)."""

    def __init__(self, stream):
        self.stream = stream

    def write(self, text):
        text = text.replace("\r", "")
        if text.strip():
            self.stream.write(text.rstrip("\n") + "\n")

    def flush(self):
        self.stream.flush()
