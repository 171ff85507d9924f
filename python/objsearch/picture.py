"""A top-down picture of a scene, its hidden cells and a plan's order.

Static parts grey, container regions blue, movable objects orange (numbered
in the order the plan picks them), the cells hidden behind objects as dots
coloured by their prior weight, key-places as triangles, and the plan's drives as
arrows between key-places in the order it visits them (drawn straight; the
robot follows the planned base paths). Needs matplotlib (``pip install
objsearch[picture]``); drawn with the Agg backend, no display needed.
"""
from __future__ import annotations

import os
import tempfile
from typing import Any, Optional

import numpy as np


def draw_plan(scene: Any, problem: Any, plan: Any, report: Any, path: str,
              title: Optional[str] = None) -> None:
    """Write the picture to ``path`` (PNG, SVG or PDF by its suffix), atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    fp = scene.footprints()
    fig, ax = plt.subplots(figsize=(9, 9))
    for _, corners, _, _ in fp["floor"]:
        ax.add_patch(Polygon(corners, closed=True, facecolor="#f2f2f2", edgecolor="none", zorder=0))
    for _, corners, lo, hi in fp["statics"]:
        if hi - lo < 0.03 and lo <= 0.0:  # the floor slab itself
            continue
        ax.add_patch(Polygon(corners, closed=True, facecolor="#9a9a9a", edgecolor="#555555", lw=0.5, alpha=0.6, zorder=1))
    labelled = set()
    for cid, corners, _, _ in fp["regions"]:
        ax.add_patch(Polygon(corners, closed=True, fill=False, edgecolor="#1f5fbf", lw=1.0, ls="--", zorder=2))
        if cid not in labelled:
            labelled.add(cid)
            c = np.mean(corners, axis=0)
            ax.text(c[0], c[1], cid, color="#1f5fbf", fontsize=7, ha="center", va="center", zorder=6)
    # The hidden cells: behind objects in every view, coloured by weight
    # (the open space and plain-view cells would bury them).
    centres = np.asarray(report.cell_centres)
    hidden = np.asarray(report.cell_occluded, dtype=bool)
    if len(centres) and hidden.any():
        weights = np.asarray(problem.cell_weights)
        keep = np.flatnonzero(hidden)
        sc = ax.scatter(centres[keep, 0], centres[keep, 1], s=3, c=weights[keep] if len(weights) == len(centres) else None,
                        cmap="viridis", alpha=0.6, lw=0, zorder=3)
        fig.colorbar(sc, ax=ax, shrink=0.6, label=f"weight of a hidden cell ({len(keep)} hidden)")
    order: dict[str, int] = {}
    for s in plan.steps:
        if s.action == "pick":
            order.setdefault(s.target, len(order) + 1)
    for oid, corners, _, _ in fp["objects"]:
        picked = oid in order
        ax.add_patch(Polygon(corners, closed=True, facecolor="#f28e2b" if picked else "#f6c89f",
                             edgecolor="#a0522d", lw=0.6, zorder=4))
        if picked:
            c = np.mean(corners, axis=0)
            ax.text(c[0], c[1], str(order[oid]), fontsize=7, ha="center", va="center", weight="bold", zorder=7)
    pos = [tuple(p) for p in np.asarray(report.keyplace_positions)]
    ids = [k for k, _ in problem.keyplaces]
    where = {ids[i]: pos[i] for i in range(min(len(ids), len(pos)))}
    for kid, (x, y) in where.items():
        ax.plot([x], [y], marker="^", color="#2ca02c" if kid != "start" else "#d62728", ms=6, zorder=5)
    visit = [problem.start]
    visit += [s.target for s in plan.steps if s.action == "move"]
    for a, b in zip(visit, visit[1:]):
        if a in where and b in where:
            ax.annotate("", xy=where[b], xytext=where[a], zorder=6,
                        arrowprops=dict(arrowstyle="->", color="#d62728", lw=1.2))
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title or f"{problem.name}: {plan.planner}, expected time {plan.expected_time:.1f} s "
                          f"({len(order)} picks, {max(0, len(visit) - 1)} drives)", fontsize=10)
    directory = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=directory, suffix=os.path.splitext(path)[1] or ".png")
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=130, bbox_inches="tight")
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    finally:
        plt.close(fig)
