# SPDX-License-Identifier: MIT
# Opens a hemosph snapshots.xdmf (particles) or cells.xdmf (cell surfaces) with ParaView's own
# XDMF 3 reader, headless, and checks what ParaView sees: the time steps, and at the first and last
# one the number of points, cells (triangles) and the point arrays. Exit status 1 if a frame is
# empty or the expected arrays are missing.
#   pvpython tools/paraview_open.py runs/poiseuille_2d/snapshots.xdmf
# (ParaView's Python comes with the Debian packages paraview and python3-paraview.)
import sys

from paraview.simple import Xdmf3ReaderS

path = sys.argv[1]
reader = Xdmf3ReaderS(FileName=[path])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues) or [0.0]
print(f"{path}: {len(times)} time steps, t = {times[0]:g} .. {times[-1]:g} s")
ok = True
for t in (times[0], times[-1]):
    reader.UpdatePipeline(t)
    info = reader.GetDataInformation()
    points, cells = info.GetNumberOfPoints(), info.GetNumberOfCells()
    arrays = sorted(reader.PointData.keys())
    print(f"  t = {t:g} s: {points} points, {cells} cells, arrays: {', '.join(arrays)}")
    wanted = {"cell"} if path.endswith("cells.xdmf") else {"velocity", "density", "pressure", "kind", "id"}
    ok = ok and points > 0 and wanted <= set(arrays)
    if path.endswith("cells.xdmf"):
        ok = ok and cells > 0
sys.exit(0 if ok else 1)
