// PvdReader: the output times of a run, from its ParaView collection (<case>/<name>.pvd, written
// by VtpWriter), read with VTK's XML parser: one (time, .vtp or .pvtp file) per DataSet entry,
// in time order; and the .vtp (.pvtp) files it lists. Every post-processing tool reads them
// through here.
//
// Errors (FatalError naming the file): no .pvd, not well-formed XML, not a VTK Collection, a
// DataSet without a numeric 'timestep' or a 'file', no DataSet at all.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <string>
#include <vector>

namespace sph::io
{

struct PvdEntry
{
    double time;
    std::filesystem::path file;  // as listed, made relative to the current folder
};

// The entries of 'pvd', sorted by time.
std::vector<PvdEntry> readPvd(const std::filesystem::path& pvd);

// The times of 'entries', in their order (for ArgList::selectTimes).
std::vector<double> pvdTimes(const std::vector<PvdEntry>& entries);

// One .vtp file, read with VTK's XML reader, or a decomposed run's .pvtp (its pieces in order,
// one data set). Errors: no such file, unreadable (a missing piece) or no points.
vtkSmartPointer<vtkPolyData> readVtp(const std::filesystem::path& file);

// The collection of the run in 'caseDir': <case>/<outputName>.pvd when system/controlDict sets
// outputName (an error if that file does not exist), else <case>/<folder name>.pvd if it
// exists, otherwise the one .pvd in the folder other than blowUp.pvd (an error if there are
// none or several).
std::filesystem::path casePvd(const std::filesystem::path& caseDir);

} // namespace sph::io
