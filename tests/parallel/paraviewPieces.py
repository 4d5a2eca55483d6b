# ParaView opens a decomposed run's default output as one data set per time: pvbatch loads the
# .pvd (which lists one .pvtp per time, each naming one .vtp piece per process) and, at every
# time it lists, counts the points and sums the 'id' array, and sorts the pressures: all must
# equal the serial run's (the same particles, once each, with the same values).
#   pvbatch paraviewPieces.py PIECES_PVD SERIAL_PVD
import sys

import numpy

from paraview import servermanager
from paraview.simple import PVDReader
from vtkmodules.numpy_interface import dataset_adapter as dsa


def counts(pvd):
    reader = PVDReader(FileName=pvd)
    out = []
    for t in reader.TimestepValues:
        reader.UpdatePipeline(t)
        data = dsa.WrapDataObject(servermanager.Fetch(reader))
        p = tuple(numpy.sort(numpy.asarray(data.PointData["p"])))
        out.append((t, data.GetNumberOfPoints(), int(numpy.sum(data.PointData["id"])), p))
    return out


pieces, serial = counts(sys.argv[1]), counts(sys.argv[2])
print("pieces: (time, points, sum of ids):", [entry[:3] for entry in pieces])
if len(pieces) < 3 or pieces != serial:
    print("FAIL: ParaView reads (time, points, sum of ids) %s from the pieces, %s serially, or "
          "other pressures" % ([e[:3] for e in pieces], [e[:3] for e in serial]))
    sys.exit(1)
print("OK: ParaView reads every time of the .pvtp series as the serial run's %d particles"
      % pieces[0][1])
