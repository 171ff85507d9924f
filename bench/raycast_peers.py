"""All-hits ray casting: objsearch's Embree code against three Python peers.

Builds one scene and one set of segments from a seed, runs every available
method on the same triangles and the same segments in this one process and
prints a table of rays per second, ratios to Open3D and to `embree-plain`
(our baseline: Embree called plainly, one ray at a time, a filter rejecting
every hit) and the hits each method missed or added against a float64
brute force on a sample of the segments.

    .venv/bin/python bench/raycast_peers.py                 # 1,000,000 segments
    .venv/bin/python bench/raycast_peers.py --rays 20000    # quick check
    .venv/bin/python bench/raycast_peers.py --methods open3d,trimesh

The peers are pip packages installed for this benchmark only:

    pip install -r bench/requirements-peers.txt

A peer that is missing is reported and skipped; so is objsearch's RayScene
while it is not in the build.

The query. Every method returns, per segment (origin -> end), the set of
distinct box ids hit strictly before the segment's end, as CSR arrays
(offsets int64 (N+1,), ids int32 sorted per ray), and whether the static
geometry (the floor) is hit before the end. A segment whose end lies inside
a box has hit that box (it crossed its surface).

The scene (see make_scene): a region x in [0, 1.4], y in [0, 0.8],
z in [0, 0.4] m; a floor slab 0.5 m wider than the region on each side,
2 cm thick, top face at z = 0; 150 boxes with sides drawn uniformly from
3-20 cm, random yaw, resting on the floor (z from 0 to their height) at
random positions with the whole footprint inside the region. Boxes may
overlap one another (nothing rejects overlaps: a segment then hits both).
Each box is 12 triangles; the floor is a box of 12 triangles too. Segments
run from the camera at (0.7, -0.6, 0.5) to end points uniform in the region,
so a segment reaches the floor only if its end is at z = 0 (never, in
practice): `blocked` is false for all of them, but is computed and checked.

The brute force is a numpy Möller-Trumbore in float64 over all triangles
(strict: t in (0, 1), u, v >= 0, u + v <= 1). Each disagreement with it is
labelled borderline when the segment grazes the box (its chord through the
box, computed by an exact slab test in float64) or ends at the box's
surface, within --eps metres; any other disagreement is a real miss/extra.

Timing: "Mrays/s" is the whole query, from numpy arrays in to the common
CSR answer out (a peer's post-processing, in numpy, is counted); "cast" is
the peer's own call(s) alone. Scene building (and the BVH build, forced by
a warm-up query) is not timed in either. A run shorter than 3 s is repeated
twice more and the fastest kept.
"""
from __future__ import annotations

import argparse
import importlib
import importlib.metadata as md
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

REGION = np.array([1.4, 0.8, 0.4])
CAMERA = np.array([0.7, -0.6, 0.5])
INSTALL_HINT = "pip install -r bench/requirements-peers.txt"
OUT = Path(__file__).resolve().parent / "out" / "raycast_peers.md"

# Box corners: index i has x sign bit 0, y bit 1, z bit 2.
_SIGNS = np.array([[(i & 1) * 2 - 1, (i >> 1 & 1) * 2 - 1, (i >> 2 & 1) * 2 - 1]
                   for i in range(8)], dtype=np.float64)
_QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
BOX_TRIS = np.array([t for a, b, c, d in _QUADS for t in ((a, b, c), (a, c, d))], dtype=np.int32)


# --------------------------------------------------------------------------- scene

class Scene:
    """Boxes (center, half extents, yaw) and the floor slab, as triangles."""

    def __init__(self, centers, halves, yaws, floor_center, floor_half):
        self.centers, self.halves, self.yaws = centers, halves, yaws
        self.floor_center, self.floor_half = floor_center, floor_half
        self.n = len(centers)
        self.box_meshes = [box_mesh(c, h, y) for c, h, y in zip(centers, halves, yaws)]
        self.floor_mesh = box_mesh(floor_center, floor_half, 0.0)

    def combined(self):
        """One mesh: boxes first, floor last; tri_owner maps triangle -> box id (n = floor)."""
        verts = [v for v, _ in self.box_meshes] + [self.floor_mesh[0]]
        tris = [t + 8 * i for i, (_, t) in enumerate(self.box_meshes)] + [self.floor_mesh[1] + 8 * self.n]
        owner = np.repeat(np.arange(self.n + 1, dtype=np.int32), len(BOX_TRIS))
        return np.concatenate(verts), np.concatenate(tris).astype(np.int32), owner


def rot_z(yaw):
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def box_mesh(center, half, yaw):
    verts = (_SIGNS * half) @ rot_z(yaw).T + center
    return verts.astype(np.float64), BOX_TRIS.copy()


def make_scene(seed: int, n_boxes: int = 150, lo=0.03, hi=0.20) -> Scene:
    rng = np.random.default_rng(seed)
    size = rng.uniform(lo, hi, (n_boxes, 3))
    yaw = rng.uniform(0.0, 2 * np.pi, n_boxes)
    half = size / 2
    # Half-extent along x and y of the yawed footprint, to keep it in the region.
    c, s = np.abs(np.cos(yaw)), np.abs(np.sin(yaw))
    ex = c * half[:, 0] + s * half[:, 1]
    ey = s * half[:, 0] + c * half[:, 1]
    cx = rng.uniform(ex, REGION[0] - ex)
    cy = rng.uniform(ey, REGION[1] - ey)
    centers = np.stack([cx, cy, half[:, 2]], axis=1)
    floor_half = np.array([REGION[0] / 2 + 0.5, REGION[1] / 2 + 0.5, 0.01])
    floor_center = np.array([REGION[0] / 2, REGION[1] / 2, -0.01])
    return Scene(centers, half, yaw, floor_center, floor_half)


def make_segments(seed: int, n: int):
    rng = np.random.default_rng(seed + 1_000_003)
    ends = rng.uniform(0.0, 1.0, (n, 3)) * REGION
    origins = np.broadcast_to(CAMERA, (n, 3)).copy()
    return origins, ends


# --------------------------------------------------------------------------- helpers

def pairs_to_csr(n, ray, obj, n_boxes):
    """(ray, object) hit pairs, object n_boxes = static -> offsets, ids, blocked.

    Deduplicates with a (rays x boxes) bitmap, in blocks of rays, rather than np.unique
    (a sort): several times faster, so a peer is not charged for our harness."""
    ray = np.asarray(ray, dtype=np.int64)
    obj = np.asarray(obj, dtype=np.int64)
    blocked = np.zeros(n, dtype=bool)
    st = obj == n_boxes
    blocked[ray[st]] = True
    keep = ~st
    key = ray[keep] * n_boxes + obj[keep]
    block = max(1, (1 << 25) // max(n_boxes, 1))  # rays per bitmap block (~32 MB)
    counts = np.zeros(n, dtype=np.int64)
    ids_out = []
    # keys of one ray block are contiguous in key order only if ray is sorted; split by mask
    order_sorted = key.size < 2 or bool(np.all(key[1:] // n_boxes >= key[:-1] // n_boxes))
    mark = np.zeros(min(n, block) * n_boxes, dtype=bool)
    for s in range(0, n, block):
        e = min(n, s + block)
        if order_sorted:
            a, b = np.searchsorted(key, [s * n_boxes, e * n_boxes])
            k = key[a:b] - s * n_boxes
        else:
            k = key[(key >= s * n_boxes) & (key < e * n_boxes)] - s * n_boxes
        m = mark[:(e - s) * n_boxes]
        m[k] = True
        flat = np.flatnonzero(m)
        m[flat] = False
        counts[s:e] = np.bincount(flat // n_boxes, minlength=e - s)
        ids_out.append((flat % n_boxes).astype(np.int32))
    offsets = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(counts, out=offsets[1:])
    ids = np.concatenate(ids_out) if ids_out else np.zeros(0, dtype=np.int32)
    return offsets, ids, blocked


def csr_sets(offsets, ids, rows):
    return [set(ids[offsets[i]:offsets[i + 1]].tolist()) for i in rows]


def version(dist):
    try:
        return md.version(dist)
    except md.PackageNotFoundError:
        return None


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


# --------------------------------------------------------------------------- brute force

def brute_force(scene: Scene, origins, ends, chunk=128):
    """Float64 Möller-Trumbore over every triangle: per-ray sets of boxes, blocked flags."""
    V, T, owner = scene.combined()
    v0, v1, v2 = V[T[:, 0]], V[T[:, 1]], V[T[:, 2]]
    e1, e2 = v1 - v0, v2 - v0
    n = len(origins)
    sets, blocked = [], np.zeros(n, dtype=bool)
    for s in range(0, n, chunk):
        o = origins[s:s + chunk, None, :]
        d = (ends[s:s + chunk] - origins[s:s + chunk])[:, None, :]
        p = np.cross(d, e2)
        det = np.einsum("rtk,tk->rt", p, e1)
        ok = np.abs(det) > 1e-300
        inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
        tv = o - v0
        u = np.einsum("rtk,rtk->rt", tv, p) * inv
        q = np.cross(tv, e1)
        v = np.einsum("rtk,rtk->rt", d, q) * inv
        t = np.einsum("tk,rtk->rt", e2, q) * inv
        hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0) & (t < 1)
        for r in range(hit.shape[0]):
            objs = set(np.unique(owner[hit[r]]).tolist())
            if scene.n in objs:
                blocked[s + r] = True
                objs.discard(scene.n)
            sets.append(objs)
    return sets, blocked


def slab_margin(scene: Scene, origins, ends):
    """(R, n_boxes) signed margin in metres, > 0 iff the segment enters the box before its end.

    min(chord through the box along the line, distance from entry to the segment's end,
    distance from origin to exit); |margin| small = grazing / ending at the surface."""
    d = ends - origins
    L = np.linalg.norm(d, axis=1)[:, None]
    out = np.empty((len(origins), scene.n))
    for b in range(scene.n):
        R = rot_z(scene.yaws[b])
        o = (origins - scene.centers[b]) @ R
        dl = d @ R
        h = scene.halves[b]
        with np.errstate(divide="ignore", invalid="ignore"):
            t1 = (-h - o) / dl
            t2 = (h - o) / dl
        tmin = np.max(np.minimum(t1, t2), axis=1)
        tmax = np.min(np.maximum(t1, t2), axis=1)
        out[:, b] = np.minimum(np.minimum(tmax - tmin, 1.0 - tmin), tmax) * L[:, 0]
    return out


# --------------------------------------------------------------------------- methods
# Each runner: prepare(scene) -> state (untimed: builds the scene), then
# run(state, origins, ends) -> (offsets, ids, blocked, cast_seconds, notes).

class Skip(Exception):
    pass


def need(module):
    try:
        return importlib.import_module(module)
    except ImportError as e:
        raise Skip(f"not installed ({e}); {INSTALL_HINT}") from None


# ---- objsearch

def ours_prepare(scene, method):
    try:
        from objsearch import _core
    except ImportError as e:
        raise Skip(f"objsearch not importable ({e})") from None
    if not hasattr(_core, "RayScene"):
        raise Skip("not available (objsearch._core.RayScene not in this build)")
    objects = [(v, t.astype(np.int32)) for v, t in scene.box_meshes]
    rs = _core.RayScene(objects, (scene.floor_mesh[0], scene.floor_mesh[1].astype(np.int32)))
    return dict(rs=rs, method=method)


def ours_run(st, origins, ends, threads=0):
    t0 = time.perf_counter()
    offsets, ids, blocked = st["rs"].all_hits(origins, ends, method=st["method"], threads=threads)
    dt = time.perf_counter() - t0
    return (np.asarray(offsets), np.asarray(ids), np.asarray(blocked), dt,
            f'RayScene.all_hits(method="{st["method"]}", threads={threads})')


# ---- Open3D

def open3d_prepare(scene, chunk):
    o3d = need("open3d")
    rs = o3d.t.geometry.RaycastingScene()
    gid_to_box = {}
    for b, (v, t) in enumerate(scene.box_meshes):
        g = rs.add_triangles(o3d.core.Tensor(v.astype(np.float32)),
                             o3d.core.Tensor(t.astype(np.uint32)))
        gid_to_box[g] = b
    g = rs.add_triangles(o3d.core.Tensor(scene.floor_mesh[0].astype(np.float32)),
                         o3d.core.Tensor(scene.floor_mesh[1].astype(np.uint32)))
    gid_to_box[g] = scene.n
    lut = np.full(max(gid_to_box) + 1, -1, dtype=np.int64)
    for g, b in gid_to_box.items():
        lut[g] = b
    return dict(o3d=o3d, rs=rs, lut=lut, chunk=chunk, n=scene.n)


def open3d_run(st, origins, ends):
    o3d, rs, lut, n_boxes = st["o3d"], st["rs"], st["lut"], st["n"]
    rays = np.empty((len(origins), 6), dtype=np.float32)
    rays[:, :3] = origins
    rays[:, 3:] = ends - origins
    chunk = st["chunk"] or len(rays)
    rays_out, objs_out, cast = [], [], 0.0
    for s in range(0, len(rays), chunk):
        part = o3d.core.Tensor.from_numpy(rays[s:s + chunk])
        t0 = time.perf_counter()
        lx = rs.list_intersections(part)  # nthreads=0: all cores
        cast += time.perf_counter() - t0
        t_hit = lx["t_hit"].numpy()
        keep = t_hit < 1.0  # t in units of the (unnormalised) direction = end - origin
        rays_out.append(lx["ray_ids"].numpy()[keep].astype(np.int64) + s)
        objs_out.append(lut[lx["geometry_ids"].numpy()[keep]])
    off, ids, blocked = pairs_to_csr(len(rays), np.concatenate(rays_out), np.concatenate(objs_out), n_boxes)
    return off, ids, blocked, cast, (f"RaycastingScene.list_intersections(rays (N,6) f32, nthreads=0), "
                                     f"{'one call' if chunk >= len(rays) else f'chunks of {chunk}'}; "
                                     f"keep t_hit < 1")


# ---- trimesh + embreex

def trimesh_prepare(scene):
    trimesh = need("trimesh")
    need("embreex")
    from trimesh.ray import ray_pyembree
    V, T, owner = scene.combined()
    mesh = trimesh.Trimesh(vertices=V, faces=T, process=False)
    inter = ray_pyembree.RayMeshIntersector(mesh)
    return dict(inter=inter, owner=owner, n=scene.n)


def trimesh_run(st, origins, ends):
    inter, owner, n_boxes = st["inter"], st["owner"], st["n"]
    d = ends - origins
    t0 = time.perf_counter()
    # trimesh re-casts each ray from just past every hit until it leaves the
    # scene (infinite rays: no tfar); the locations come for free with it.
    tri, ray, loc = inter.intersects_id(origins, d, multiple_hits=True, return_locations=True)
    cast = time.perf_counter() - t0
    t = np.einsum("ij,ij->i", loc - origins[ray], d[ray]) / np.einsum("ij,ij->i", d[ray], d[ray])
    keep = t < 1.0
    off, ids, blocked = pairs_to_csr(len(origins), ray[keep], owner[tri[keep]], n_boxes)
    return off, ids, blocked, cast, ("RayMeshIntersector(combined mesh).intersects_id(multiple_hits=True, "
                                     "return_locations=True); t = (loc-o).d/|d|^2 < 1")


# ---- PyBullet

def pybullet_prepare(scene, mode):
    p = need("pybullet")
    cid = p.connect(p.DIRECT)
    body_to_box = {}

    def add(center, half, yaw, b):
        cs = p.createCollisionShape(p.GEOM_BOX, halfExtents=half.tolist(), physicsClientId=cid)
        body = p.createMultiBody(baseMass=0, baseCollisionShapeIndex=cs, basePosition=center.tolist(),
                                 baseOrientation=p.getQuaternionFromEuler([0, 0, float(yaw)]),
                                 physicsClientId=cid)
        body_to_box[body] = b

    for b in range(scene.n):
        add(scene.centers[b], scene.halves[b], scene.yaws[b], b)
    add(scene.floor_center, scene.floor_half, 0.0, scene.n)
    lut = np.full(max(body_to_box) + 1, -1, dtype=np.int64)
    for body, b in body_to_box.items():
        lut[body] = b
    # pybullet 3.2.7 accepts MAX_RAY_INTERSECTION_BATCH_SIZE (16384) rays per call but
    # silently returns one result fewer (the last ray is dropped): stay one below it.
    batch = int(getattr(p, "MAX_RAY_INTERSECTION_BATCH_SIZE", 16384)) - 1
    if mode == "hitnumber":
        try:
            p.rayTestBatch([[0, 0, 1]], [[0, 0, 0.5]], numThreads=0, reportHitNumber=0, physicsClientId=cid)
        except TypeError:
            mode = "recast"
    return dict(p=p, cid=cid, lut=lut, batch=batch, mode=mode, n=scene.n)


def _bullet_cast(st, frm, to, **kw):
    """rayTestBatch over any number of rays in batches: (body ids, hit fractions, positions)."""
    p, cid, B = st["p"], st["cid"], st["batch"]
    n = len(frm)
    body = np.empty(n, dtype=np.int64)
    frac = np.empty(n)
    pos = np.empty((n, 3)) if kw.pop("positions", False) else None
    for s in range(0, n, B):
        res = p.rayTestBatch(frm[s:s + B].tolist(), to[s:s + B].tolist(), numThreads=0,
                             physicsClientId=cid, **kw)
        k = len(res)
        if k != len(frm[s:s + B]):
            raise RuntimeError(f"rayTestBatch returned {k} results for {len(frm[s:s + B])} rays")
        body[s:s + k] = [r[0] for r in res]
        frac[s:s + k] = [r[2] for r in res]
        if pos is not None:
            pos[s:s + k] = [r[3] for r in res]
    return body, frac, pos


def pybullet_run(st, origins, ends):
    lut, n_boxes = st["lut"], st["n"]
    n = len(origins)
    rays_out, objs_out, cast, rounds = [], [], 0.0, 0
    if st["mode"] == "hitnumber":
        # Bullet's AllHitsRayResultCallback reports one hit per collision object (a box
        # shape is one convex); reportHitNumber=k returns the k-th. Rays with no k-th hit
        # drop out of round k+1. Each round re-runs the full all-hits cast of its rays.
        live = np.arange(n)
        while live.size:
            t0 = time.perf_counter()
            body, _, _ = _bullet_cast(st, origins[live], ends[live], reportHitNumber=rounds)
            cast += time.perf_counter() - t0
            hit = body >= 0
            rays_out.append(live[hit])
            objs_out.append(lut[body[hit]])
            live = live[hit]
            rounds += 1
        note = (f"rayTestBatch(numThreads=0, reportHitNumber=k) in batches of {st['batch']}, "
                f"k = 0..{rounds - 1} while any ray has a k-th hit")
    else:
        # Fallback for a pybullet without reportHitNumber: first hit only, re-cast from just
        # past each hit to the segment's end. Inexact: Bullet reports a ray that starts inside
        # a box as hitting it again at fraction 0, so a re-cast ray never gets past the first
        # box it enters (measured: ~80% of the hits missed). Says so in the output.
        d = ends - origins
        step = 1e-6 / np.linalg.norm(d, axis=1)
        live = np.arange(n)
        frm = origins.copy()
        while live.size and rounds < 64:
            t0 = time.perf_counter()
            body, frac, pos = _bullet_cast(st, frm[live], ends[live], positions=True)
            cast += time.perf_counter() - t0
            hit = body >= 0
            rays_out.append(live[hit])
            objs_out.append(lut[body[hit]])
            live = live[hit]
            frm[live] = pos[hit] + d[live] * step[live, None]
            rounds += 1
        note = (f"rayTestBatch(numThreads=0) first hit, re-cast from 1 um past each hit "
                f"(no reportHitNumber; stuck inside boxes, misses hits); {rounds} rounds")
    off, ids, blocked = pairs_to_csr(n, np.concatenate(rays_out), np.concatenate(objs_out), n_boxes)
    return off, ids, blocked, cast, note


# --------------------------------------------------------------------------- driver

def method_table(args):
    m = {
        "objsearch": (lambda sc: ours_prepare(sc, "coherent"), lambda st, o, e: ours_run(st, o, e, args.threads)),
        "embree-plain": (lambda sc: ours_prepare(sc, "plain"), lambda st, o, e: ours_run(st, o, e, args.threads)),
        "open3d": (lambda sc: open3d_prepare(sc, args.open3d_chunk), open3d_run),
        "trimesh+embreex": (trimesh_prepare, trimesh_run),
        "pybullet": (lambda sc: pybullet_prepare(sc, args.bullet_mode), pybullet_run),
    }
    for extra in args.ours_methods:
        m[f"objsearch-{extra}"] = ((lambda x: lambda sc: ours_prepare(sc, x))(extra),
                                   lambda st, o, e: ours_run(st, o, e, args.threads))
    return m


def compare(res, ref_sets, ref_blocked, margin, sample, eps):
    off, ids, blocked = res
    got = csr_sets(off, ids, sample)
    miss = miss_b = extra = extra_b = 0
    worst_miss = 0.0
    for k, (g, r) in enumerate(zip(got, ref_sets)):
        for b in r - g:
            if abs(margin[k, b]) < eps:
                miss_b += 1
            else:
                miss += 1
                worst_miss = max(worst_miss, margin[k, b])
        for b in g - r:
            if b < 0 or b >= margin.shape[1] or abs(margin[k, b]) >= eps:
                extra += 1
            else:
                extra_b += 1
    bl = int(np.sum(blocked[sample] != ref_blocked))
    return dict(miss=miss, miss_b=miss_b, extra=extra, extra_b=extra_b, blocked_diff=bl,
                worst_miss=worst_miss)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rays", type=int, default=1_000_000)
    ap.add_argument("--boxes", type=int, default=150)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--sample", type=int, default=2000, help="segments checked against the brute force")
    ap.add_argument("--eps", type=float, default=1e-5, help="metres: borderline grazing/end margin")
    ap.add_argument("--methods", default="objsearch,embree-plain,open3d,trimesh+embreex,pybullet")
    ap.add_argument("--ours-methods", default="", help="extra RayScene.all_hits methods, comma separated")
    ap.add_argument("--threads", type=int, default=0, help="RayScene threads (0 = all)")
    ap.add_argument("--open3d-chunk", type=int, default=0, help="rays per list_intersections call (0 = all)")
    ap.add_argument("--bullet-mode", choices=["hitnumber", "recast"], default="hitnumber")
    ap.add_argument("--no-repeat", action="store_true", help="never repeat a short run")
    ap.add_argument("--out", default=str(OUT))
    args = ap.parse_args(argv)
    args.ours_methods = [m for m in args.ours_methods.split(",") if m]

    print(f"machine: {cpu_model()}, {os.cpu_count()} logical cores, {platform.system()} {platform.release()}, "
          f"Python {platform.python_version()}")
    vers = {d: version(d) for d in ["objsearch", "numpy", "open3d", "trimesh", "embreex", "pybullet"]}
    print("versions: " + ", ".join(f"{d} {v or '-'}" for d, v in vers.items()))

    scene = make_scene(args.seed, args.boxes)
    origins, ends = make_segments(args.seed, args.rays)
    n_tri = (scene.n + 1) * len(BOX_TRIS)
    print(f"scene: seed {args.seed}, {scene.n} boxes + floor ({n_tri} triangles), {args.rays:,} segments "
          f"from {tuple(CAMERA.tolist())} to uniform points in [0,{REGION[0]}]x[0,{REGION[1]}]x[0,{REGION[2]}]")

    rng = np.random.default_rng(args.seed + 7)
    sample = np.sort(rng.choice(args.rays, size=min(args.sample, args.rays), replace=False))
    t0 = time.perf_counter()
    ref_sets, ref_blocked = brute_force(scene, origins[sample], ends[sample])
    margin = slab_margin(scene, origins[sample], ends[sample])
    slab_sets = [set(np.nonzero(m > 0)[0].tolist()) for m in margin]
    slab_disagree = sum(len(a ^ b) for a, b in zip(ref_sets, slab_sets))
    close = int(np.sum(np.abs(margin) < args.eps))
    mean_hits = np.mean([len(s) for s in ref_sets])
    print(f"brute force: {len(sample)} segments in {time.perf_counter() - t0:.1f} s, "
          f"{mean_hits:.2f} boxes hit per segment, {int(ref_blocked.sum())} blocked; "
          f"slab test disagrees on {slab_disagree} (segment, box) pairs; "
          f"{close} pairs within {args.eps:g} m of grazing/ending")

    table = method_table(args)
    rows = []
    for name in [m for m in args.methods.split(",") if m] + [f"objsearch-{m}" for m in args.ours_methods]:
        if name not in table:
            print(f"{name}: unknown method")
            continue
        prep, run = table[name]
        try:
            t0 = time.perf_counter()
            st = prep(scene)
            run(st, origins[:1000], ends[:1000])  # warm-up: lazy BVH builds, imports
            build = time.perf_counter() - t0
        except Skip as e:
            print(f"{name}: skipped - {e}")
            rows.append(dict(name=name, skipped=str(e)))
            continue
        best = None
        for rep in range(3):
            t0 = time.perf_counter()
            off, ids, blocked, cast, note = run(st, origins, ends)
            total = time.perf_counter() - t0
            if best is None or total < best[0]:
                best = (total, cast, off, ids, blocked, note)
            if args.no_repeat or total >= 3.0:
                break
        total, cast, off, ids, blocked, note = best
        cmp_ = compare((off, ids, blocked), ref_sets, ref_blocked, margin, sample, args.eps)
        row = dict(name=name, total=total, cast=cast, mrays=args.rays / total / 1e6,
                   cast_mrays=args.rays / cast / 1e6, build=build, note=note,
                   hits_per_ray=len(ids) / args.rays, n_blocked=int(np.sum(blocked)), **cmp_)
        rows.append(row)
        print(f"{name}: {row['mrays']:.3f} Mrays/s ({total:.2f} s; cast {cast:.2f} s), "
              f"missed {cmp_['miss']} (+{cmp_['miss_b']} borderline), extra {cmp_['extra']} "
              f"(+{cmp_['extra_b']} borderline), blocked diff {cmp_['blocked_diff']}; "
              f"{row['hits_per_ray']:.2f} boxes/segment; {note}", flush=True)

    ran = {r["name"]: r for r in rows if "skipped" not in r}
    ref_o3d = ran.get("open3d", {}).get("mrays")
    ref_plain = ran.get("embree-plain", {}).get("mrays")
    ratio = lambda x, ref: f"{x / ref:.2f}" if ref else "-"
    head = ("| method | Mrays/s | cast-only Mrays/s | x Open3D | x embree-plain | boxes/segment "
            "| missed (borderline) | extra (borderline) | blocked diff | max missed margin (mm) |")
    lines = [head, "|" + "|".join(["---"] * (head.count("|") - 1)) + "|"]
    for r in rows:
        if "skipped" in r:
            lines.append(f"| {r['name']} | {r['skipped']} |" + " |" * 8)
            continue
        lines.append(f"| {r['name']} | {r['mrays']:.3f} | {r['cast_mrays']:.3f} | {ratio(r['mrays'], ref_o3d)} "
                     f"| {ratio(r['mrays'], ref_plain)} | {r['hits_per_ray']:.3f} | {r['miss']} ({r['miss_b']}) "
                     f"| {r['extra']} ({r['extra_b']}) | {r['blocked_diff']} | {r['worst_miss'] * 1e3:.3f} |")
    print()
    print("\n".join(lines))
    print()
    for r in rows:
        if "skipped" not in r:
            print(f"  {r['name']}: {r['note']}; scene build + warm-up {r['build']:.2f} s")

    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out, "w") as f:
        f.write("# All-hits ray casting: objsearch vs Python peers\n\n")
        f.write(f"Command: `{' '.join([Path(sys.argv[0]).name] + (argv if argv is not None else sys.argv[1:]))}`\n\n")
        f.write(f"- machine: {cpu_model()}, {os.cpu_count()} logical cores\n")
        f.write("- versions: " + ", ".join(f"{d} {v or '-'}" for d, v in vers.items()) + "\n")
        f.write(f"- scene: seed {args.seed}, {scene.n} boxes (3-20 cm, random yaw, may overlap) + floor slab, "
                f"{n_tri} triangles; {args.rays:,} segments from the camera {tuple(CAMERA.tolist())} to uniform points "
                f"in the {REGION[0]} x {REGION[1]} x {REGION[2]} m region\n")
        f.write(f"- brute force: float64 Möller-Trumbore on {len(sample)} sampled segments, "
                f"{mean_hits:.2f} boxes hit per segment; borderline = within {args.eps:g} m of grazing "
                f"or of the segment's end\n\n")
        f.write("\n".join(lines) + "\n\n")
        for r in rows:
            if "skipped" not in r:
                f.write(f"- {r['name']}: {r['note']}\n")
    print(f"\nwrote {out}")


if __name__ == "__main__":
    main()
