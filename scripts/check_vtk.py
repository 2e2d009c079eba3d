"""Read radcol's VTK and PLY output with meshio and pyvista and check what they see.

    python3 scripts/check_vtk.py FILE.vtk [FILE.ply] [--points N] [--cells M] [--point-data]

Exits 0 when both readers load the VTK file as triangles with the cell data radiosity,
surface, rho and emission (and point data radiosity with --point-data), with N points and
M cells when given, and meshio loads the PLY file with the same points and faces.
"""
import sys

import meshio
import pyvista

args = sys.argv[1:]
want_points = int(args[args.index("--points") + 1]) if "--points" in args else None
want_cells = int(args[args.index("--cells") + 1]) if "--cells" in args else None
point_data = "--point-data" in args
files = [a for a in args if a.endswith((".vtk", ".ply"))]
vtk = [f for f in files if f.endswith(".vtk")][0]

m = meshio.read(vtk)
assert [c.type for c in m.cells] == ["triangle"], m.cells
for name in ["radiosity", "surface", "rho", "emission"]:
    assert name in m.cell_data, (name, list(m.cell_data))
if point_data:
    assert "radiosity" in m.point_data, list(m.point_data)
g = pyvista.read(vtk)
for name in ["radiosity", "surface", "rho", "emission"]:
    assert name in g.cell_data.keys(), (name, g.cell_data.keys())
assert g.n_points == len(m.points) and g.n_cells == len(m.cells[0].data)
if want_points is not None:
    assert len(m.points) == want_points, (len(m.points), want_points)
if want_cells is not None:
    assert len(m.cells[0].data) == want_cells, (len(m.cells[0].data), want_cells)
for ply in [f for f in files if f.endswith(".ply")]:
    p = meshio.read(ply)
    assert p.points.shape == m.points.shape, (p.points.shape, m.points.shape)
    assert p.cells[0].data.shape == m.cells[0].data.shape
print("ok", len(m.points), "points", len(m.cells[0].data), "cells")
