"""Progress through tqdm: rate and ETA on a terminal, one line in a log."""
import io
import pathlib
import subprocess
import sys

import objsearch
from objsearch import ProgressBar

CLI = [sys.executable, "-m", "objsearch"]


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def feed(bar, stages=(("cells", 2000), ("occlusion", 500))):
    for stage, total in stages:
        for done in range(total + 1):
            bar(stage, done, total)
    bar("done", 1, 1)


def test_off_a_terminal_one_line_with_every_stage():
    log = io.StringIO()
    feed(ProgressBar(log))
    text = log.getvalue()
    assert "\r" not in text
    lines = text.splitlines()
    assert len(lines) == 1, lines
    assert lines[0].startswith("build: cells 2000/2000 in ") and "; occlusion 500/500 in " in lines[0]


def test_a_stage_that_is_left_counts_as_complete():
    # The builder's key-place stage reports (0, 1) and then moves on.
    log = io.StringIO()
    bar = ProgressBar(log)
    bar("container key-places", 0, 1)
    bar("occlusion", 1, 1)
    bar.close()
    assert "container key-places 1/1" in log.getvalue()


def test_on_a_terminal_tqdm_shows_rate_and_eta():
    term = Terminal()
    bar = ProgressBar(term)
    for done in range(0, 101):
        bar("cells", done, 100)
    bar("done", 1, 1)
    text = term.getvalue()
    assert "cells: 100%" in text and "100/100" in text
    assert "it/s]" in text  # tqdm's [elapsed<ETA, rate]
    assert "<" in text.rsplit("100/100", 1)[1]
    assert "build:" not in text  # the summary is for logs only


def test_build_to_a_log_file_writes_one_progress_line(tmp_path, data_dir):
    log = tmp_path / "stderr.txt"
    with open(log, "w") as err:
        r = subprocess.run(CLI + ["build", str(data_dir / "scenes" / "tabletop.yaml"), "-o", str(tmp_path / "p.json"),
                                  "--rebuild"], stdout=subprocess.DEVNULL, stderr=err)
    assert r.returncode == 0
    text = log.read_bytes().decode()  # not read_text: it would turn each \r into a line break
    assert "\r" not in text
    assert [line for line in text.splitlines() if line.startswith("build: ")] == [
        next(line for line in text.splitlines() if line.startswith("build: cells "))]


def test_bench_to_a_log_file_writes_one_progress_line(tmp_path):
    log = tmp_path / "stderr.txt"
    with open(log, "w") as err:
        r = subprocess.run(CLI + ["bench", "dogar-sec6", "-o", str(tmp_path / "r.csv"), "--n", "4", "--seeds", "3",
                                  "--planner", "greedy", "--workers", "1"], stdout=subprocess.DEVNULL, stderr=err,
                           cwd=pathlib.Path(__file__).resolve().parents[2])
    assert r.returncode == 0, log.read_text()
    text = log.read_bytes().decode()
    assert "\r" not in text
    lines = text.splitlines()
    assert len(lines) == 1 and lines[0].startswith("dogar-sec6: scenes 3/3 in "), lines



def test_an_anytime_plan_shows_its_best_so_far_on_a_terminal_only(problems_dir):
    from objsearch._progress import ImprovementLine

    problem = objsearch.load_problem(str(problems_dir / "two-shelves.json"))
    term, log = Terminal(), io.StringIO()
    for stream in (term, log):
        line = ImprovementLine(stream)
        plan = objsearch.plan(problem, "omega2-arastar", on_improvement=line)
        line.close()
        assert line.count == len(plan.improvements) > 0
    assert log.getvalue() == ""  # off a terminal: the plan's own summary says it
    text = term.getvalue()
    last = plan.improvements[-1]
    assert "planning:" in text and f"best cost {last.cost:.6g} (within {last.bound:.4g})" in text
