#!/usr/bin/env python3
"""Writes the small test meshes in this folder (plain Python, no packages).

Two shapes, each in OBJ, STL (ascii), PLY (ascii), DAE and glTF (.gltf with
the buffer embedded as base64), so the loader tests check that every format
gives the same triangles:

  cube: a 1 m cube centred at the origin, 12 triangles.
  tray: an open box (no lid) 0.3 x 0.2 x 0.1 m standing on z = 0, centred in
        x and y, 10 triangles.

OBJ and PLY hold quads (the loader must triangulate them). The DAE and glTF
trays put their vertices 0.05 m low and lift them back with a node
transform (the loader must apply node transforms). All faces are
counter-clockwise seen from outside. Run: python3 make_meshes.py
"""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

# Box corners: bit 0 of the index picks +x, bit 1 +y, bit 2 +z.
QUADS = {
    "-z": (0, 2, 3, 1),
    "+z": (4, 5, 7, 6),
    "-y": (0, 1, 5, 4),
    "+y": (2, 6, 7, 3),
    "-x": (0, 4, 6, 2),
    "+x": (1, 3, 7, 5),
}


def box_corners(lo, hi):
    return [tuple(hi[a] if (i >> a) & 1 else lo[a] for a in range(3)) for i in range(8)]


def shapes():
    cube = (box_corners((-0.5, -0.5, -0.5), (0.5, 0.5, 0.5)), [QUADS[k] for k in QUADS])
    tray = (box_corners((-0.15, -0.1, 0.0), (0.15, 0.1, 0.1)), [QUADS[k] for k in QUADS if k != "+z"])
    return {"cube": cube, "tray": tray}


def triangles(quads):
    return [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]


def fmt(v):
    return "%.9g" % v


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    w = [c[i] - a[i] for i in range(3)]
    n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
    length = sum(x * x for x in n) ** 0.5
    return tuple(x / length for x in n)


def write_obj(name, verts, quads):
    lines = ["# %s, written by make_meshes.py (quads)" % name, "o %s" % name]
    lines += ["v %s %s %s" % tuple(map(fmt, v)) for v in verts]
    lines += ["f %d %d %d %d" % tuple(i + 1 for i in q) for q in quads]
    return "\n".join(lines) + "\n"


def write_stl(name, verts, quads):
    lines = ["solid %s" % name]
    for t in triangles(quads):
        a, b, c = (verts[i] for i in t)
        lines.append("  facet normal %s %s %s" % tuple(map(fmt, normal(a, b, c))))
        lines.append("    outer loop")
        lines += ["      vertex %s %s %s" % tuple(map(fmt, p)) for p in (a, b, c)]
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append("endsolid %s" % name)
    return "\n".join(lines) + "\n"


def write_ply(name, verts, quads):
    lines = ["ply", "format ascii 1.0", "comment %s, written by make_meshes.py (quads)" % name,
             "element vertex %d" % len(verts), "property float x", "property float y", "property float z",
             "element face %d" % len(quads), "property list uchar int vertex_indices", "end_header"]
    lines += ["%s %s %s" % tuple(map(fmt, v)) for v in verts]
    lines += ["4 %d %d %d %d" % q for q in quads]
    return "\n".join(lines) + "\n"


def write_dae(name, verts, quads, lift):
    tris = triangles(quads)
    low = [(x, y, z - lift) for x, y, z in verts]
    floats = " ".join(fmt(c) for v in low for c in v)
    indices = " ".join(str(i) for t in tris for i in t)
    return f"""<?xml version="1.0" encoding="utf-8"?>
<!-- {name}, written by make_meshes.py: vertices {lift} m low, the node lifts them back -->
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <unit name="meter" meter="1"/>
    <up_axis>Z_UP</up_axis>
  </asset>
  <library_geometries>
    <geometry id="{name}-mesh" name="{name}">
      <mesh>
        <source id="{name}-positions">
          <float_array id="{name}-positions-array" count="{3 * len(low)}">{floats}</float_array>
          <technique_common>
            <accessor source="#{name}-positions-array" count="{len(low)}" stride="3">
              <param name="X" type="float"/>
              <param name="Y" type="float"/>
              <param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="{name}-vertices">
          <input semantic="POSITION" source="#{name}-positions"/>
        </vertices>
        <triangles count="{len(tris)}">
          <input semantic="VERTEX" source="#{name}-vertices" offset="0"/>
          <p>{indices}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="{name}" name="{name}" type="NODE">
        <matrix sid="transform">1 0 0 0 0 1 0 0 0 0 1 {fmt(lift)} 0 0 0 1</matrix>
        <instance_geometry url="#{name}-mesh" name="{name}"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene>
    <instance_visual_scene url="#scene"/>
  </scene>
</COLLADA>
"""


def write_gltf(name, verts, quads, lift):
    tris = triangles(quads)
    low = [(x, y, z - lift) for x, y, z in verts]
    positions = b"".join(struct.pack("<3f", *v) for v in low)
    indices = b"".join(struct.pack("<3H", *t) for t in tris)
    data = positions + indices
    doc = {
        "asset": {"version": "2.0", "generator": "objsearch make_meshes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": name, "mesh": 0, "translation": [0.0, 0.0, lift]}],
        "meshes": [{"name": name, "primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode("ascii")}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(positions), "target": 34962},
            {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices), "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(low), "type": "VEC3",
             "min": [min(v[a] for v in low) for a in range(3)], "max": [max(v[a] for v in low) for a in range(3)]},
            {"bufferView": 1, "componentType": 5123, "count": 3 * len(tris), "type": "SCALAR"},
        ],
    }
    return json.dumps(doc, indent=1) + "\n"


def main():
    for name, (verts, quads) in shapes().items():
        lift = 0.05 if name == "tray" else 0.0
        files = {
            "obj": write_obj(name, verts, quads),
            "stl": write_stl(name, verts, quads),
            "ply": write_ply(name, verts, quads),
            "dae": write_dae(name, verts, quads, lift),
            "gltf": write_gltf(name, verts, quads, lift),
        }
        for ext, text in files.items():
            with open(os.path.join(HERE, "%s.%s" % (name, ext)), "w", newline="\n") as f:
                f.write(text)


if __name__ == "__main__":
    main()
