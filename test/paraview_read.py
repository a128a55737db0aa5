"""Opens a plunge XDMF series with ParaView and checks that every time step has the arrays; with a
second argument 3, also that the points span all three axes (a 3D run). Usage:
    pvpython paraview_read.py particles.xmf [3]"""
import sys
from paraview import simple, servermanager

reader = simple.XDMFReader(FileNames=[sys.argv[1]])
times = [float(t) for t in reader.TimestepValues]
assert len(times) >= 2, f"expected a time series, got {times}"
for t in times:
    reader.UpdatePipeline(t)
    data = servermanager.Fetch(reader)
    block = data.GetBlock(0) if data.IsA("vtkMultiBlockDataSet") else data
    names = [block.GetPointData().GetArrayName(i) for i in range(block.GetPointData().GetNumberOfArrays())]
    assert block.GetNumberOfPoints() > 0, f"t = {t}: no points"
    for required in ("velocity", "pressure"):
        assert required in names, f"t = {t}: no '{required}' array in {names}"
    if len(sys.argv) > 2 and sys.argv[2] == "3":
        b = block.GetBounds()
        assert all(b[2 * d + 1] > b[2 * d] for d in range(3)), f"t = {t}: points are not 3D, bounds {b}"
print(f"paraview: {len(times)} time steps read from {sys.argv[1]}")
