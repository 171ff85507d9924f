"""A top-down picture of a scene, its hidden cells and a plan, with a side
view of each container that has levels (shelves, cabinets, fridges).

Static parts grey, container regions blue dashed, movable objects orange
(the picked ones darker, labelled with their step number in the printed
plan), the cells hidden behind objects as dots (coloured by prior weight
with a colour bar, or one colour when the prior over them is uniform),
key-places as triangles labelled with their ids, and each drive as the base
path the build planned (through doors, around furniture), labelled with its
step number. Labels are placed so that none overlaps another. Needs
matplotlib (``pip install objsearch[picture]``); drawn with the Agg backend, no
display needed.
"""
from __future__ import annotations

import os
import tempfile
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Set, Tuple

import numpy as np

if TYPE_CHECKING:
    from matplotlib.patches import Rectangle
    from matplotlib.transforms import Bbox

# Scene.meshes(): {'statics' | 'regions' | 'objects': [(id, (n, 3) vertices in
# the part's frame, (m, 3) faces, 4x4 pose)]} (a region's id: its container's).
Meshes = Dict[str, List[Tuple[str, np.ndarray, np.ndarray, np.ndarray]]]
# A label for place_labels: (axes, x, y, text, text keywords).
Label = Tuple[Any, float, float, str, Dict[str, Any]]

STATIC = "#9a9a9a"
REGION = "#1f5fbf"
PICKED = "#f28e2b"
UNPICKED = "#f6c89f"
DRIVE = "#d62728"
HIDDEN = "#6a3d9a"
# A prior is uniform over the hidden cells when their weights differ by less
# than this share (a colour bar would span rounding noise, or matplotlib's
# +-10% around a single value).
UNIFORM = 1e-6
# Containers whose regions (or objects) stand at two or more heights get a side view.
MAX_SIDE_VIEWS = 4


def plan_steps(problem: Any, plan: Any) -> Tuple[Dict[str, int], List[Tuple[int, int, int]]]:
    """({object id: its pick's step number}, [(step number, from key-place, to
    key-place)]), numbered from 1 as ``objsearch plan`` prints them."""
    index = {k: i for i, (k, _) in enumerate(problem.keyplaces)}
    picks: Dict[str, int] = {}
    drives: List[Tuple[int, int, int]] = []
    at = index[problem.start]  # the start's id
    for n, s in enumerate(plan.steps, 1):
        if s.action == "pick":
            picks.setdefault(s.target, n)
        elif s.target in index:
            drives.append((n, at, index[s.target]))
            at = index[s.target]
    return picks, drives


def is_uniform(weights: np.ndarray) -> bool:
    if len(weights) == 0:
        return True
    hi = float(np.max(np.abs(weights)))
    return float(np.ptp(weights)) <= UNIFORM * hi


def _boxes_overlap(a: Bbox, b: Bbox, pad: float = 1.0) -> bool:
    return not (a.x1 + pad <= b.x0 or b.x1 + pad <= a.x0 or a.y1 + pad <= b.y0 or b.y1 + pad <= a.y0)


def text_extent(art: Any, renderer: Any) -> Any:
    """The box of a label's text in display pixels (an Annotation's own
    extent also spans its leader line)."""
    from matplotlib.text import Text

    art.update_positions(renderer)  # where its offset puts it (Annotation's own extent does this)
    return Text.get_window_extent(art, renderer)


def place_labels(fig: Any, labels: List[Label]) -> List[Any]:
    """Put each label (axes, x, y, text, text keywords) at the first offset
    from its anchor, on rings growing outwards, where its box overlaps no
    label placed before it (in display pixels, as matplotlib renders it);
    labels are placed in the order given. Returns the Annotation artists."""
    fig.canvas.draw()  # lays the axes out (equal aspect moves them) before anything is measured
    renderer = fig.canvas.get_renderer()
    placed: List[Any] = []
    boxes: List[Any] = []
    rings = [0.0] + [6.0 * r for r in range(1, 30)]
    directions = [(0, 1), (0, -1), (1, 0), (-1, 0), (1, 1), (-1, 1), (1, -1), (-1, -1)]
    for ax, x, y, text, kw in labels:
        style = dict(fontsize=7, ha="center", va="center", zorder=9,
                     bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8))
        style.update(kw)
        chosen = None
        for r in rings:
            for dx, dy in (directions if r else [(0, 0)]):
                art = ax.annotate(text, (x, y), xytext=(dx * r, dy * r), textcoords="offset points", **style)
                box = text_extent(art, renderer)
                if not any(_boxes_overlap(box, b) for b in boxes):
                    chosen = (art, box, r)
                    break
                art.remove()
            if chosen:
                break
        if chosen is None:  # no free place on any ring: leave it out rather than cover another
            continue
        art, box, r = chosen
        if r > 0:  # a leader back to what it names
            art.remove()
            style["arrowprops"] = dict(arrowstyle="-", color="#777777", lw=0.5, shrinkA=0, shrinkB=0)
            art = ax.annotate(text, (x, y), xytext=art.xyann, textcoords="offset points", **style)
            box = text_extent(art, renderer)
        placed.append(art)
        boxes.append(box)
    return placed


def _levelled_containers(scene: Any, meshes: Meshes) -> List[str]:
    """Containers with regions or objects at two or more heights, most levels first."""
    heights: Dict[str, Set[float]] = {}
    for cid, vertices, _, pose in meshes["regions"]:
        world = vertices @ pose[:3, :3].T + pose[:3, 3]
        heights.setdefault(cid, set()).add(round(float(world[:, 2].min()), 2))
    levelled = [c for c, h in heights.items() if len(h) >= 2]
    levelled.sort(key=lambda c: -len(heights[c]))
    return levelled[:MAX_SIDE_VIEWS]


def _world(vertices: np.ndarray, pose: np.ndarray) -> np.ndarray:
    world: np.ndarray = vertices @ pose[:3, :3].T + pose[:3, 3]
    return world


def _side_view(ax: Any, cid: str, meshes: Meshes, picks: Dict[str, int], hidden_points: np.ndarray,
               labels: List[Label], colours: Optional[Any] = None) -> None:
    """The container seen from its front: its long horizontal axis across,
    z up; every static part, region and object within its bounds."""
    regions = [_world(v, p) for c, v, _, p in meshes["regions"] if c == cid]
    pose = next(p for c, _, _, p in meshes["regions"] if c == cid)
    allpts = np.vstack(regions)
    lo, hi = allpts.min(axis=0) - 0.05, allpts.max(axis=0) + 0.05
    # The region frame's horizontal axis along which the container is widest.
    axes = [pose[:3, 0], pose[:3, 1]]
    spans = [np.ptp(allpts @ a) for a in axes]
    u = axes[int(np.argmax(spans))].copy()
    u[2] = 0.0
    u /= np.linalg.norm(u)
    centre = (lo + hi) / 2

    def near(w: np.ndarray) -> np.bool_:
        return np.all(w.max(axis=0) >= lo) and np.all(w.min(axis=0) <= hi)

    def rect(w: np.ndarray, **kw: Any) -> None:
        s = (w - centre) @ u
        ax.add_patch(_rectangle(s.min(), w[:, 2].min(), np.ptp(s), np.ptp(w[:, 2]), **kw))

    for _, v, _, p in meshes["statics"]:
        w = _world(v, p)
        if near(w) and np.ptp(w[:, 2]) > 0:
            rect(w, facecolor=STATIC, edgecolor="#555555", lw=0.5, alpha=0.25, zorder=1)  # light: a back panel spans it all
    for w in regions:
        rect(w, fill=False, edgecolor=REGION, lw=1.0, ls="--", zorder=2)
    if len(hidden_points):
        inside = np.all((hidden_points >= lo) & (hidden_points <= hi), axis=1)
        pts = hidden_points[inside]
        # The top-down view's colours: by weight on its colour bar's scale, or one colour.
        style = (dict(c=colours.get_array()[inside], cmap=colours.get_cmap(), norm=colours.norm)
                 if colours is not None else dict(color=HIDDEN))
        ax.scatter((pts - centre) @ u, pts[:, 2], s=3, alpha=0.5, lw=0, zorder=3, **style)
    for oid, v, _, p in meshes["objects"]:
        w = _world(v, p)
        if not near(w):
            continue
        rect(w, facecolor=PICKED if oid in picks else UNPICKED, edgecolor="#a0522d", lw=0.6, zorder=4)
        if oid in picks:
            s = (w - centre) @ u
            labels.append((ax, float(s.mean()), float(w[:, 2].mean()), str(picks[oid]), dict(weight="bold")))
    # The container and a margin: walls and floors it touches are cut off.
    across = (allpts - centre) @ u
    ax.set_xlim(across.min() - 0.1, across.max() + 0.1)
    ax.set_ylim(min(0.0, lo[2]), hi[2] + 0.05)
    ax.set_aspect("equal")
    ax.set_title(f"{cid}: side view", fontsize=8)
    ax.set_xlabel("across (m)", fontsize=7)
    ax.set_ylabel("z (m)", fontsize=7)
    ax.tick_params(labelsize=6)


def _rectangle(x: float, y: float, w: float, h: float, **kw: Any) -> Rectangle:
    from matplotlib.patches import Rectangle

    return Rectangle((x, y), w, h, **kw)


def plan_figure(scene: Any, problem: Any, plan: Any, report: Any, title: Optional[str] = None) -> Any:
    """The picture as a matplotlib Figure (Agg). Artists tests look up by
    gid: 'drive-N' (the base path of step N), 'keyplace-ID', 'hidden-cells',
    'colorbar' (the colour bar's axes, only for a prior that is not uniform),
    'side-CONTAINER' (a side view's axes)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    fp = scene.footprints()
    meshes = scene.meshes()
    levelled = _levelled_containers(scene, meshes)
    picks, drives = plan_steps(problem, plan)
    fig = plt.figure(figsize=(12 if levelled else 9, 9))
    if levelled:
        grid = fig.add_gridspec(len(levelled), 2, width_ratios=[2.2, 1])
        ax = fig.add_subplot(grid[:, 0])
        sides = [fig.add_subplot(grid[i, 1]) for i in range(len(levelled))]
    else:
        ax = fig.add_subplot(1, 1, 1)
        sides = []
    labels: List[Label] = []  # placed last, in this order of priority

    for _, corners, _, _ in fp["floor"]:
        ax.add_patch(Polygon(corners, closed=True, facecolor="#f2f2f2", edgecolor="none", zorder=0))
    frame: List[np.ndarray] = []  # what the view must show
    for _, corners, lo, hi in fp["statics"]:
        if hi - lo < 0.03 and lo <= 0.0:  # the floor slab itself
            continue
        ax.add_patch(Polygon(corners, closed=True, facecolor=STATIC, edgecolor="#555555", lw=0.5, alpha=0.6, zorder=1))
        frame.append(corners)
    named = set()
    for cid, corners, _, _ in fp["regions"]:
        ax.add_patch(Polygon(corners, closed=True, fill=False, edgecolor=REGION, lw=1.0, ls="--", zorder=2))
        frame.append(corners)
    for cid in dict.fromkeys(c for c, _, _, _ in fp["regions"]):
        pts = np.vstack([c for i, c, _, _ in fp["regions"] if i == cid])
        named.add(cid)
        labels.append((ax, float(pts[:, 0].mean()), float(pts[:, 1].max()), cid, dict(color=REGION)))
    # The hidden cells: behind objects in every view (the open space and
    # plain-view cells would bury them).
    centres = np.asarray(report.cell_centres)
    hidden = np.asarray(report.cell_occluded, dtype=bool)
    hidden_points = centres[hidden] if len(centres) else np.zeros((0, 3))
    coloured = None  # the weights' scatter, when they differ
    if len(hidden_points):
        weights = np.asarray(problem.cell_weights)
        w = weights[hidden] if len(weights) == len(centres) else np.zeros(0)
        if len(w) and not is_uniform(w):
            sc = ax.scatter(hidden_points[:, 0], hidden_points[:, 1], s=3, c=w, cmap="viridis", alpha=0.6, lw=0,
                            zorder=3, gid="hidden-cells")
            bar = fig.colorbar(sc, ax=ax, shrink=0.6, label=f"weight of a hidden cell ({len(w)} hidden)")
            bar.ax.set_gid("colorbar")
            coloured = sc
        else:
            ax.scatter(hidden_points[:, 0], hidden_points[:, 1], s=3, color=HIDDEN, alpha=0.6, lw=0, zorder=3,
                       gid="hidden-cells", label=f"hidden cell, uniform prior ({len(hidden_points)})")
    for oid, corners, _, _ in fp["objects"]:
        picked = oid in picks
        ax.add_patch(Polygon(corners, closed=True, facecolor=PICKED if picked else UNPICKED,
                             edgecolor="#a0522d", lw=0.6, zorder=4))
        frame.append(corners)
        if picked:
            c = np.mean(corners, axis=0)
            labels.insert(0, (ax, float(c[0]), float(c[1]), str(picks[oid]), dict(weight="bold")))
    pos = np.asarray(report.keyplace_positions)
    ids = [k for k, _ in problem.keyplaces]
    for i, kid in enumerate(ids[:len(pos)]):
        x, y = pos[i]
        ax.plot([x], [y], marker="^", color=DRIVE if kid == problem.start else "#2ca02c", ms=6, zorder=5,
                gid=f"keyplace-{kid}")
        labels.append((ax, float(x), float(y), kid, dict(color="#1b5e20", fontsize=6)))
        frame.append(pos[i:i + 1])
    for n, a, b in drives:
        path = np.asarray(report.base_path(a, b)) if a != b else np.zeros((0, 2))
        if len(path) < 2:
            continue
        ax.plot(path[:, 0], path[:, 1], color=DRIVE, lw=1.2, zorder=6, gid=f"drive-{n}")
        ax.annotate("", xy=path[-1], xytext=path[-2], zorder=6,
                    arrowprops=dict(arrowstyle="->", color=DRIVE, lw=1.2, shrinkA=0, shrinkB=0))
        mid = _halfway(path)
        labels.append((ax, float(mid[0]), float(mid[1]), str(n), dict(color=DRIVE, weight="bold")))
        frame.append(path)
    if frame:
        pts = np.vstack(frame)
        lo, hi = pts.min(axis=0) - 0.3, pts.max(axis=0) + 0.3
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="lower right", fontsize=7)
    drives_n = len(drives)
    ax.set_title(title or f"{problem.name}: {plan.planner}, expected time {plan.expected_time:.1f} s\n"
                          f"{len(picks)} picks, {drives_n} drives; numbers are the plan's steps", fontsize=10)
    for side, cid in zip(sides, levelled):
        side.set_gid(f"side-{cid}")
        _side_view(side, cid, meshes, picks, hidden_points, labels, coloured)
    fig.tight_layout()
    place_labels(fig, labels)
    return fig


def _halfway(path: np.ndarray) -> np.ndarray:
    """The point halfway along a polyline."""
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    if seg.sum() <= 0:
        first: np.ndarray = path[0]
        return first
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    t = cum[-1] / 2
    i = min(int(np.searchsorted(cum, t, side="right")) - 1, len(seg) - 1)
    f = (t - cum[i]) / seg[i] if seg[i] > 0 else 0.0
    mid: np.ndarray = path[i] + f * (path[i + 1] - path[i])
    return mid


def draw_plan(scene: Any, problem: Any, plan: Any, report: Any, path: str,
              title: Optional[str] = None) -> None:
    """Write the picture to ``path`` (PNG, SVG or PDF by its suffix), atomically."""
    import matplotlib.pyplot as plt

    fig = plan_figure(scene, problem, plan, report, title)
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
