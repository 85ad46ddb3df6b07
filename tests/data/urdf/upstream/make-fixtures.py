#!/usr/bin/env python3
"""Writes the mesh files of this fixture tree (run from this folder; the output is committed).

The tree reproduces what robot packages as upstream ships them hold (see ../README or the test
test_robot_files.cpp): a source checkout whose URDF finds its own package among its ancestors, and
meshes in three other packages found through --package-path, ROS_PACKAGE_PATH and AMENT_PREFIX_PATH;
a Collada file with Y_UP and centimetre units; an STL in millimetres scaled by the URDF.
"""
import os


def box(sx, sy, sz, cx=0.0, cy=0.0, cz=0.0):
    """The 12 triangles of an axis-aligned box, outward facing."""
    x0, x1, y0, y1, z0, z1 = cx - sx / 2, cx + sx / 2, cy - sy / 2, cy + sy / 2, cz - sz / 2, cz + sz / 2
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0), (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 4, 7, 3)]
    tris = []
    for a, b, c, d in quads:
        tris += [(a, b, c), (a, c, d)]
    return v, tris


def write_stl(path, v, tris):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("solid fixture\n")
        for t in tris:
            f.write("  facet normal 0 0 0\n    outer loop\n")
            for i in t:
                f.write("      vertex %g %g %g\n" % v[i])
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid fixture\n")


def write_dae(path, v, tris, unit_name, unit_meter, up_axis, colour):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    pos = " ".join("%g %g %g" % p for p in v)
    idx = " ".join("%d %d %d" % t for t in tris)
    with open(path, "w") as f:
        f.write(f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <unit name="{unit_name}" meter="{unit_meter}"/>
    <up_axis>{up_axis}</up_axis>
  </asset>
  <library_effects>
    <effect id="paint-effect"><profile_COMMON><technique sid="common"><phong>
      <diffuse><color sid="diffuse">{colour}</color></diffuse>
    </phong></technique></profile_COMMON></effect>
  </library_effects>
  <library_materials>
    <material id="paint" name="paint"><instance_effect url="#paint-effect"/></material>
  </library_materials>
  <library_geometries>
    <geometry id="shape" name="shape"><mesh>
      <source id="shape-positions"><float_array id="shape-positions-array" count="{len(v) * 3}">{pos}</float_array>
        <technique_common><accessor source="#shape-positions-array" count="{len(v)}" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="shape-vertices"><input semantic="POSITION" source="#shape-positions"/></vertices>
      <triangles material="paint" count="{len(tris)}"><input semantic="VERTEX" source="#shape-vertices" offset="0"/>
        <p>{idx}</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="node" name="node">
      <instance_geometry url="#shape"><bind_material><technique_common>
        <instance_material symbol="paint" target="#paint"/>
      </technique_common></bind_material></instance_geometry>
    </node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
""")


pkg = "ws/src/nss_arm_description"
# The base: 20 x 10 x 4 cm, written in centimetres with Y up (its 4 cm along y), painted blue. ROS
# tools (rviz, MoveIt) apply the unit and not the up axis: in the link frame it stays 4 cm along y.
write_dae(pkg + "/meshes/visual/base.dae", *box(20, 4, 10, 0, 2, 0), "centimeter", "0.01", "Y_UP", "0.1 0.3 0.9 1")
# The upper arm: 6 x 6 x 40 cm in millimetres from z = 0 up (the URDF scales it by 0.001).
write_stl(pkg + "/meshes/collision/upper.stl", *box(60, 60, 400, 0, 0, 200))
write_stl(pkg + "/meshes/visual/upper.stl", *box(60, 60, 400, 0, 0, 200))
# The forearm's visual through ROS_PACKAGE_PATH (a package below an entry), the hand's through
# AMENT_PREFIX_PATH, the tool's through --package-path; all in metres.
write_stl("ros_path/robots/nss_ros_meshes/meshes/forearm.stl", *box(0.05, 0.05, 0.3, 0, 0, 0.15))
write_stl("ament_prefix/share/nss_ament_meshes/meshes/hand.stl", *box(0.08, 0.04, 0.06, 0, 0, 0.03))
write_stl("extra_path/nss_tool_meshes/meshes/tool.stl", *box(0.02, 0.02, 0.08, 0, 0, 0.04))
