#!/usr/bin/env python3
"""Writes the collision meshes of the lesplan_test_description fixture (run from any directory;
the output, committed next to this script, is what the tests read).

Every part is an axis-aligned box, so the tests know the expected vertices in closed form. The
comments give each part's corners in the URDF link frame (metres, Z up); the files hold them in
each format's own units and axes:

- base.stl (binary STL): x, y in [-0.1, 0.1], z in [0, 0.1].
- link1.stl (ASCII STL): x, y in [-0.04, 0.04], z in [0, 0.3].
- link2.obj (OBJ, two objects -> two parts, authored at twice the size; the URDF scales it by
  0.5): part "upper" x, y in [-0.03, 0.03], z in [0, 0.12]; part "lower" x, y in [-0.03, 0.03],
  z in [0.13, 0.25].
- link3.dae (COLLADA, <unit meter="0.001"/> and Y_UP, geometry under a node translated by
  (0, 50, 0) mm): x in [-0.02, 0.02], y in [-0.02, 0.03], z in [0, 0.1] (asymmetric in y and z,
  so a wrong axis sign shows).
- fingers.dae (COLLADA, metres, Z_UP, one geometry instanced by two nodes -> two parts): finger
  box x in [-0.01, 0.01], y in [-0.005, 0.005], z in [0, 0.06], translated by y = +0.03 and
  y = -0.03.
"""

import itertools
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

# The 12 triangles of a box over the corner indices i = 4 * ix + 2 * iy + iz (counter-clockwise
# seen from outside).
BOX_TRIANGLES = [
    (0, 1, 3), (0, 3, 2),  # x = lo
    (4, 6, 7), (4, 7, 5),  # x = hi
    (0, 4, 5), (0, 5, 1),  # y = lo
    (2, 3, 7), (2, 7, 6),  # y = hi
    (0, 2, 6), (0, 6, 4),  # z = lo
    (1, 5, 7), (1, 7, 3),  # z = hi
]


def box_corners(lo, hi):
    """The 8 corners of the box [lo, hi], index 4 * ix + 2 * iy + iz."""
    return [tuple((lo, hi)[b][axis] for axis, b in enumerate(bits))
            for bits in itertools.product((0, 1), repeat=3)]


def normal(a, b, c):
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    length = sum(x * x for x in n) ** 0.5
    return tuple(x / length for x in n)


def fmt(x):
    return repr(float(x))


def write_binary_stl(path, corners):
    with open(path, "wb") as f:
        f.write(b"lesplan_test_description binary STL".ljust(80, b" "))
        f.write(struct.pack("<I", len(BOX_TRIANGLES)))
        for tri in BOX_TRIANGLES:
            a, b, c = (corners[i] for i in tri)
            f.write(struct.pack("<3f", *normal(a, b, c)))
            for p in (a, b, c):
                f.write(struct.pack("<3f", *p))
            f.write(struct.pack("<H", 0))


def write_ascii_stl(path, corners):
    lines = ["solid link1"]
    for tri in BOX_TRIANGLES:
        a, b, c = (corners[i] for i in tri)
        lines.append("  facet normal " + " ".join(fmt(x) for x in normal(a, b, c)))
        lines.append("    outer loop")
        for p in (a, b, c):
            lines.append("      vertex " + " ".join(fmt(x) for x in p))
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append("endsolid link1")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_obj(path, parts):
    """parts: list of (name, corners); OBJ indices are 1-based and global."""
    lines = ["# lesplan_test_description: two boxes, authored at twice the size"]
    offset = 0
    for name, corners in parts:
        lines.append("o " + name)
        lines.extend("v " + " ".join(fmt(x) for x in p) for p in corners)
        lines.extend("f " + " ".join(str(offset + i + 1) for i in tri) for tri in BOX_TRIANGLES)
        offset += len(corners)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_dae(path, meter, unit_name, up_axis, corners, nodes):
    """One box geometry instanced by each (name, translation) node."""
    positions = " ".join(fmt(x) for p in corners for x in p)
    indices = " ".join(str(i) for tri in BOX_TRIANGLES for i in tri)
    node_xml = "\n".join(
        f"""      <node id="{name}" name="{name}" type="NODE">
        <translate>{" ".join(fmt(x) for x in t)}</translate>
        <instance_geometry url="#box-mesh"/>
      </node>""" for name, t in nodes)
    text = f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <unit name="{unit_name}" meter="{meter}"/>
    <up_axis>{up_axis}</up_axis>
  </asset>
  <library_geometries>
    <geometry id="box-mesh" name="box">
      <mesh>
        <source id="box-positions">
          <float_array id="box-positions-array" count="{3 * len(corners)}">{positions}</float_array>
          <technique_common>
            <accessor source="#box-positions-array" count="{len(corners)}" stride="3">
              <param name="X" type="float"/>
              <param name="Y" type="float"/>
              <param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="box-vertices">
          <input semantic="POSITION" source="#box-positions"/>
        </vertices>
        <triangles count="{len(BOX_TRIANGLES)}">
          <input semantic="VERTEX" source="#box-vertices" offset="0"/>
          <p>{indices}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="Scene" name="Scene">
{node_xml}
    </visual_scene>
  </library_visual_scenes>
  <scene>
    <instance_visual_scene url="#Scene"/>
  </scene>
</COLLADA>
"""
    with open(path, "w") as f:
        f.write(text)


def main():
    write_binary_stl(os.path.join(HERE, "base.stl"), box_corners((-0.1, -0.1, 0), (0.1, 0.1, 0.1)))
    write_ascii_stl(os.path.join(HERE, "link1.stl"),
                    box_corners((-0.04, -0.04, 0), (0.04, 0.04, 0.3)))
    write_obj(os.path.join(HERE, "link2.obj"), [
        ("upper", box_corners((-0.06, -0.06, 0), (0.06, 0.06, 0.24))),
        ("lower", box_corners((-0.06, -0.06, 0.26), (0.06, 0.06, 0.5))),
    ])
    # Link frame (x, y, z) is Y_UP file (X, Y, Z) = (x, z, -y), in millimetres; the node adds
    # Y = +50, so the geometry spans Y in [-50, 50].
    write_dae(os.path.join(HERE, "link3.dae"), "0.001", "millimeter", "Y_UP",
              box_corners((-20, -50, -30), (20, 50, 20)), [("link3_part", (0, 50, 0))])
    write_dae(os.path.join(HERE, "fingers.dae"), "1", "meter", "Z_UP",
              box_corners((-0.01, -0.005, 0), (0.01, 0.005, 0.06)),
              [("finger_left", (0, 0.03, 0)), ("finger_right", (0, -0.03, 0))])


if __name__ == "__main__":
    main()
