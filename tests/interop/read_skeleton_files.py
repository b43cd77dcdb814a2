"""Reads the skeleton files written by write_interop_skeleton with tools that are not ours,
and compares what they read with the skeleton the library had in memory (y_skeleton.json):

- y_skeleton.ply with Open3D's open3d.io.read_line_set (the PLY vertex and edge elements);
- y_skeleton.obj with VTK's vtkOBJReader (its `v` and `l` records). Open3D reads line sets
  from PLY only, meshio skips OBJ `l` records and Debian 12 has no trimesh, so VTK, a C++
  reader of its own, is the second, independent reader.

Node coordinates must be the very floats in memory, and edges the same pairs in the same
order. Exits 77 (ctest's SKIP) when Open3D or VTK cannot be imported.

usage: read_skeleton_files.py DIR    (run with Debian's /usr/bin/python3)
"""
import json
import os
import sys

SKIP = 77

try:
    import numpy as np
    import open3d as o3d
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError as e:
    print(f"SKIP: {e} (Debian packages python3-open3d, python3-vtk9, python3-numpy)")
    sys.exit(SKIP)


def check(condition, message):
    if not condition:
        print(f"FAIL: {message}")
        sys.exit(1)


def compare(reader, points, lines, nodes, edges):
    check(points.shape == nodes.shape,
          f"{reader}: {points.shape[0]} points, expected {nodes.shape[0]}")
    check(lines.shape == edges.shape,
          f"{reader}: {lines.shape[0]} lines, expected {edges.shape[0]}")
    # Read as float32 by us, as double or float by them: back to float32, they must be equal.
    bad = np.flatnonzero(np.any(points.astype(np.float32) != nodes, axis=1))
    check(bad.size == 0,
          f"{reader}: node {bad[:1]} reads {points[bad[:1]]}, expected {nodes[bad[:1]]}")
    check(np.array_equal(lines, edges), f"{reader}: lines differ from the edges, first rows "
          f"{lines[:3].tolist()} vs {edges[:3].tolist()}")
    print(f"{reader}: {points.shape[0]} points and {lines.shape[0]} lines as written")


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    folder = sys.argv[1]
    with open(os.path.join(folder, "y_skeleton.json"), encoding="utf-8") as f:
        expected = json.load(f)
    nodes = np.array(expected["nodes"], dtype=np.float32)
    edges = np.array(expected["edges"], dtype=np.int64)
    check(nodes.ndim == 2 and nodes.shape[1] == 3 and len(edges) > 0, "bad sidecar")

    line_set = o3d.io.read_line_set(os.path.join(folder, "y_skeleton.ply"))
    compare("open3d.io.read_line_set(.ply)", np.asarray(line_set.points),
            np.asarray(line_set.lines).astype(np.int64), nodes, edges)

    reader = vtk.vtkOBJReader()
    reader.SetFileName(os.path.join(folder, "y_skeleton.obj"))
    reader.Update()
    poly = reader.GetOutput()
    points = vtk_to_numpy(poly.GetPoints().GetData()) if poly.GetPoints() else np.zeros((0, 3))
    check(poly.GetNumberOfPolys() == 0 and poly.GetNumberOfVerts() == 0,
          "vtkOBJReader: the .obj has faces or vertex cells")
    # Each `l i j` record is one line cell of two point ids.
    cells = []
    ids = vtk.vtkIdList()
    lines = poly.GetLines()
    lines.InitTraversal()
    while lines.GetNextCell(ids):
        cells.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
    check(all(len(c) == 2 for c in cells), "vtkOBJReader: a line cell without two points")
    compare("vtkOBJReader(.obj)", points, np.array(cells, dtype=np.int64).reshape(-1, 2),
            nodes, edges)


if __name__ == "__main__":
    main()
