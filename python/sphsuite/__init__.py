"""sphsuite: the output of a sphSuite run as numpy arrays, by time.

A run writes VTK/<name>_NNNNNN.vtp per output time and a collection <name>.pvd listing them
with their times (sph::io::VtpWriter); a decomposed run (-parallel) by default a .pvtp per time
naming one .vtp piece per process, read here as one data set (its pieces one after the other).
This module reads both with VTK's own Python readers (Debian's python3-vtk9, or ParaView's
python3-paraview) and numpy:

    import sphsuite
    run = sphsuite.Series("tutorials/damBreak")   # a case folder or a .pvd file
    run.times                                     # numpy array, oldest first
    s = run.at(0.1)                               # the output at t = 0.1 (or run.latest())
    s.points                                      # (n, 3) positions, z = 0 in 2D
    s["p"], s["U"]                                # (n,) and (n, 3) arrays
    s.fluid()                                     # boolean mask: type == fluid
    s.type_names                                  # ['fluid', 'wall', ...], code k = entry k

A time that is not an output time is an error (KeyError naming the file and the times), as
for the command-line tools' -time.
"""

import os
import re
import xml.etree.ElementTree as ElementTree

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPPolyDataReader, vtkXMLPolyDataReader

__all__ = ["Series", "Snapshot", "read_pvd", "read_vtp", "case_pvd"]


def _output_name(case):
    """The outputName entry of the case's system/controlDict, or None (a plain reading: comments
    removed, the first 'outputName NAME;' at the start of a line)."""
    control = os.path.join(case, "system", "controlDict")
    if not os.path.isfile(control):
        return None
    with open(control) as f:
        text = re.sub(r"/\*.*?\*/", " ", f.read(), flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    found = re.search(r"^[ \t]*outputName[ \t]+([^;\s]+)[ \t]*;", text, flags=re.M)
    return found.group(1).strip('"') if found else None


def case_pvd(case):
    """The .pvd of a case folder: <case>/<outputName>.pvd when system/controlDict sets
    outputName, else <case>/<folder name>.pvd, or the one .pvd in it other than blowUp.pvd
    (as the command-line tools find it)."""
    case = os.path.abspath(case)
    chosen = _output_name(case)
    if chosen is not None:
        named = os.path.join(case, chosen + ".pvd")
        if not os.path.isfile(named):
            raise FileNotFoundError("%s: no %s.pvd (outputName of system/controlDict; has the "
                                    "case been run since it was set?)" % (case, chosen))
        return named
    named = os.path.join(case, os.path.basename(case.rstrip(os.sep)) + ".pvd")
    if os.path.isfile(named):
        return named
    found = sorted(f for f in os.listdir(case) if f.endswith(".pvd") and f != "blowUp.pvd")
    if len(found) != 1:
        raise FileNotFoundError(
            "%s: %s" % (case, "no .pvd collection (has the case been run?)" if not found
                        else "several .pvd collections (%s): give the file" % " ".join(found)))
    return os.path.join(case, found[0])


def read_pvd(pvd):
    """[(time, .vtp path)] of a .pvd collection, sorted by time."""
    try:
        root = ElementTree.parse(pvd).getroot()
    except (OSError, ElementTree.ParseError) as e:
        raise ValueError("%s: not a readable .pvd collection (%s)" % (pvd, e)) from None
    collection = root.find("Collection")
    if root.tag != "VTKFile" or root.get("type") != "Collection" or collection is None:
        raise ValueError("%s: not a ParaView collection" % pvd)
    entries = []
    for k, e in enumerate(collection.findall("DataSet")):
        try:
            t = float(e.get("timestep"))
        except (TypeError, ValueError):
            raise ValueError("%s: DataSet %d has no numeric 'timestep'" % (pvd, k + 1)) from None
        if not e.get("file"):
            raise ValueError("%s: DataSet %d has no 'file'" % (pvd, k + 1))
        entries.append((t, os.path.join(os.path.dirname(os.path.abspath(pvd)), e.get("file"))))
    if not entries:
        raise ValueError("%s: the collection lists no DataSet" % pvd)
    return sorted(entries, key=lambda entry: entry[0])


class Snapshot:
    """One .vtp (or .pvtp) file: points, point arrays (by name), field data (TimeValue,
    typeNames)."""

    def __init__(self, path):
        if not os.path.isfile(path):
            raise FileNotFoundError("%s: no such .vtp file" % path)
        pieces = path.endswith(".pvtp")
        reader = vtkXMLPPolyDataReader() if pieces else vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        poly = reader.GetOutput()
        if poly is None or poly.GetNumberOfPoints() == 0:
            raise ValueError("%s: not a readable %s, or holds no points"
                             % (path, ".pvtp (or a piece is missing)" if pieces else ".vtp"))
        self.file = path
        self.points = vtk_to_numpy(poly.GetPoints().GetData()).astype(float)
        pd = poly.GetPointData()
        self.arrays = {pd.GetArrayName(k): vtk_to_numpy(pd.GetArray(k))
                       for k in range(pd.GetNumberOfArrays()) if pd.GetArray(k) is not None}
        fd = poly.GetFieldData()
        time = fd.GetArray("TimeValue")
        self.time = float(time.GetValue(0)) if time is not None else None
        names = fd.GetAbstractArray("typeNames")
        self.type_names = ([names.GetValue(k) for k in range(names.GetNumberOfValues())]
                           if names is not None else [])

    def __getitem__(self, name):
        if name not in self.arrays:
            raise KeyError("%s: no point array '%s'; the arrays: %s"
                           % (self.file, name, " ".join(self.arrays)))
        return self.arrays[name]

    def __contains__(self, name):
        return name in self.arrays

    def of_type(self, name):
        """Boolean mask of the particles of type 'name' (an entry of type_names)."""
        if name not in self.type_names:
            raise KeyError("%s: no particle type '%s'; the types: %s"
                           % (self.file, name, " ".join(self.type_names)))
        return self["type"] == self.type_names.index(name)

    def fluid(self):
        return self.of_type("fluid")


def read_vtp(path):
    return Snapshot(path)


class Series:
    """The output times of a run (a case folder or its .pvd), read lazily by time."""

    def __init__(self, case_or_pvd):
        self.pvd = case_or_pvd if case_or_pvd.endswith(".pvd") else case_pvd(case_or_pvd)
        entries = read_pvd(self.pvd)
        self.times = numpy.array([t for t, _ in entries])
        self.files = [f for _, f in entries]

    def __len__(self):
        return len(self.files)

    def index(self, time):
        """The index of output time 'time' (matched to 1e-9 relative, as the .pvd's 12
        significant digits allow); KeyError if it is not an output time."""
        tol = 1e-9 * numpy.maximum(1.0, numpy.abs(self.times))
        hits = numpy.nonzero(numpy.abs(self.times - time) <= tol)[0]
        if len(hits) == 0:
            raise KeyError("%s: no output time %g; the times: %s"
                           % (self.pvd, time, " ".join("%.12g" % t for t in self.times)))
        return int(hits[0])

    def at(self, time):
        return Snapshot(self.files[self.index(time)])

    def latest(self):
        return Snapshot(self.files[-1])

    def __iter__(self):
        """(time, Snapshot) for every output time, oldest first."""
        for t, f in zip(self.times, self.files):
            yield float(t), Snapshot(f)
