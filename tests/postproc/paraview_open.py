# Run by python3 with ParaView's modules first on PYTHONPATH (scripts/paraview-check), headless: ParaView itself opens our
# .vtk, .vtp and .pvd files. Usage: python3 paraview_open.py <file> <points> <array,array,...> [<timesteps>]
import sys
from paraview.simple import OpenDataFile, UpdatePipeline, servermanager

path, points, arrays = sys.argv[1], int(sys.argv[2]), sys.argv[3].split(",")
src = OpenDataFile(path)
if src is None:
    sys.exit("ParaView could not open " + path)
UpdatePipeline(proxy=src)
data = servermanager.Fetch(src)
if data.IsA("vtkCompositeDataSet"):  # some readers wrap the dataset in blocks
    it = data.NewIterator()
    it.InitTraversal()
    data = it.GetCurrentDataObject()
if data.GetNumberOfPoints() != points:
    sys.exit("%s: %d points, expected %d" % (path, data.GetNumberOfPoints(), points))
names = [data.GetPointData().GetArrayName(i) for i in range(data.GetPointData().GetNumberOfArrays())]
for a in arrays:
    if a not in names:
        sys.exit("%s: array %s missing (has %s)" % (path, a, names))
if len(sys.argv) > 4:
    steps = len(src.TimestepValues) if hasattr(src, "TimestepValues") else 0
    if steps != int(sys.argv[4]):
        sys.exit("%s: %d time steps, expected %d" % (path, steps, int(sys.argv[4])))
print("ok", path, data.GetNumberOfPoints(), names)
