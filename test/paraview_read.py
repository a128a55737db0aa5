"""Opens a plunge XDMF series with ParaView and checks that every time step has the arrays."""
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
print(f"paraview: {len(times)} time steps read from {sys.argv[1]}")
