"""Progress of builds and benchmarks on stderr, through tqdm.

On a terminal: a tqdm bar per stage (count, rate, elapsed and ETA), redrawn
in place. Anywhere else (a log file, a pipe): nothing while it runs and one
line when it ends, since redraws in a file are thousands of useless lines.
"""
from __future__ import annotations

import sys
import time
from typing import IO, TYPE_CHECKING, Dict, List, NoReturn, Optional

from tqdm import tqdm

if TYPE_CHECKING:
    from ._core import Improvement

#: the stage name the builder reports last
DONE = "done"


class ProgressBar:
    """Called with (stage, done, total); ``close()`` ends it (the build's
    "done" stage closes it too). ``name`` starts the final line."""

    def __init__(self, stream: Optional[IO[str]] = None, name: str = "build") -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.name = name
        isatty = getattr(self.stream, "isatty", None)
        self.live = bool(isatty and isatty())
        self.bar: Optional[tqdm[NoReturn]] = None  # a bar of counts, not of an iterable
        self.stage: Optional[str] = None
        self.stages: Dict[str, List[float]] = {}  # stage -> [done, total, seconds]
        self.started = self.stage_started = time.perf_counter()
        self.closed = False

    def __call__(self, stage: str, done: int, total: int) -> None:
        if self.closed:
            return
        if stage == DONE:
            self.close()
            return
        now = time.perf_counter()
        if stage != self.stage:
            self._end_stage(now)
            self.stage, self.stage_started = stage, now
            if self.live:
                self.bar = tqdm(total=total, initial=done, desc=stage, file=self.stream, leave=True, dynamic_ncols=True)
        self.stages[stage] = [done, total, now - self.stage_started]
        if self.bar is not None:
            if self.bar.total != total:
                self.bar.total = total
            self.bar.update(done - self.bar.n)

    def _end_stage(self, now: float, complete: bool = True) -> None:
        """A stage ends when the next begins: the builder moves on only once it is complete."""
        if self.stage is not None:
            record = self.stages[self.stage]
            record[2] = now - self.stage_started
            if complete:
                record[0] = record[1]
        if self.bar is not None:
            if complete:
                self.bar.update((self.bar.total or 0) - self.bar.n)
            self.bar.close()
            self.bar = None

    def close(self, complete: bool = True) -> None:
        """Ends the bar; off a terminal, writes the one line. ``complete=False``
        (the work failed): the stage is left where it stopped and no summary
        is written, so the error that follows is the one line."""
        if self.closed:
            return
        self.closed = True
        self._end_stage(time.perf_counter(), complete)
        if not self.live and complete:
            self.stream.write(self.summary() + "\n")
            self.stream.flush()

    def summary(self) -> str:
        """One line: each stage's count and seconds, and the total."""
        parts = [f"{stage} {done:g}/{total:g} in {seconds:.1f} s" + (f" ({done / seconds:.3g}/s)" if seconds > 0 else "")
                 for stage, (done, total, seconds) in self.stages.items()]
        return f"{self.name}: {'; '.join(parts) or 'nothing to do'}; {time.perf_counter() - self.started:.1f} s in all"


class ImprovementLine:
    """An anytime planner's progress (``plan(on_improvement=...)``): on a
    terminal, one line redrawn in place with the best plan so far, its
    proven bound and the time it came; anywhere else nothing (the plan's
    summary says the same once it ends). ``close()`` ends the line."""

    def __init__(self, stream: Optional[IO[str]] = None) -> None:
        self.stream = stream if stream is not None else sys.stderr
        isatty = getattr(self.stream, "isatty", None)
        self.live = bool(isatty and isatty())
        self.bar: Optional[tqdm[NoReturn]] = None
        self.count = 0

    def __call__(self, improvement: Improvement) -> None:
        self.count += 1
        if not self.live:
            return
        if self.bar is None:
            self.bar = tqdm(desc="planning", file=self.stream, leave=False, dynamic_ncols=True,
                            bar_format="{desc}: {n_fmt} plans [{elapsed}{postfix}]")
        bound = "no bound" if improvement.bound == float("inf") else f"within {improvement.bound:.4g}"
        self.bar.update(1)
        # Redrawn at each improvement: they are few, and each is news.
        self.bar.set_postfix_str(f"best cost {improvement.cost:.6g} ({bound}) at {improvement.time_s:.2f} s")

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None
