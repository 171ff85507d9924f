"""A progress bar for builds: one line on stderr, redrawn in place."""
from __future__ import annotations

import sys
from typing import IO, Optional, Tuple


class ProgressBar:
    """Called with (stage, done, total): stage, bar, percent."""

    def __init__(self, stream: Optional[IO[str]] = None) -> None:
        self.stream = stream or sys.stderr
        self.last: Optional[Tuple[str, int]] = None

    def __call__(self, stage: str, done: int, total: int) -> None:
        fraction = done / total if total else 1.0
        pct = int(round(100 * max(0.0, min(1.0, fraction))))
        if (stage, pct) == self.last:
            return
        self.last = (stage, pct)
        filled = pct * 30 // 100
        self.stream.write(f"\r{stage:<22s} [{'#' * filled}{'.' * (30 - filled)}] {pct:3d}%")
        if stage == "done":
            self.stream.write("\n")
        self.stream.flush()
