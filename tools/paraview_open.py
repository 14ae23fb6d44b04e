# SPDX-License-Identifier: MIT
# Opens a hemosph snapshots.xdmf with ParaView's own XDMF 3 reader, headless, and checks what
# ParaView sees: the time steps, and at the first and last one the number of points and the point
# arrays. Exit status 1 if a frame is empty or the position-free arrays are missing.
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
    points = reader.GetDataInformation().GetNumberOfPoints()
    arrays = sorted(reader.PointData.keys())
    print(f"  t = {t:g} s: {points} points, arrays: {', '.join(arrays)}")
    ok = ok and points > 0 and {"velocity", "density", "pressure", "kind", "id"} <= set(arrays)
sys.exit(0 if ok else 1)
