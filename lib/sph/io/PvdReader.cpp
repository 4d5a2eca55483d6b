#include "sph/io/PvdReader.hpp"

#include "sph/core/FatalError.hpp"
#include "sph/io/Dictionary.hpp"

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPPolyDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cstdlib>

namespace sph::io
{

namespace fs = std::filesystem;

std::vector<PvdEntry> readPvd(const fs::path& pvd)
{
    const std::string name = pvd.string();
    std::error_code ec;
    if (!fs::is_regular_file(pvd, ec))
        throw FatalError(name, 0, "", "no such .pvd collection (has the case been run?)");
    vtkNew<vtkXMLDataParser> parser;
    parser->SetFileName(name.c_str());
    const int warnings = vtkObject::GetGlobalWarningDisplay();
    vtkObject::SetGlobalWarningDisplay(0);
    const int ok = parser->Parse();
    vtkObject::SetGlobalWarningDisplay(warnings);
    vtkXMLDataElement* root = ok ? parser->GetRootElement() : nullptr;
    if (!root) throw FatalError(name, 0, "", "not a well-formed XML file");
    const char* type = root->GetAttribute("type");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    if (std::string(root->GetName()) != "VTKFile" || !type || std::string(type) != "Collection" ||
        !collection)
        throw FatalError(name, 0, "",
                         "not a ParaView collection (<VTKFile type=\"Collection\"><Collection>)");
    std::vector<PvdEntry> out;
    for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k)
    {
        vtkXMLDataElement* e = collection->GetNestedElement(k);
        if (std::string(e->GetName()) != "DataSet") continue;
        const std::string which = "DataSet " + std::to_string(out.size() + 1) + ": ";
        const char* step = e->GetAttribute("timestep");
        const char* file = e->GetAttribute("file");
        char* end = nullptr;
        const double t = step ? std::strtod(step, &end) : 0.0;
        if (!step || end == step || *end != '\0')
            throw FatalError(name, 0, "timestep", which + "no numeric 'timestep'");
        if (!file || !*file) throw FatalError(name, 0, "file", which + "no 'file'");
        const fs::path listed(file);
        out.push_back({t, listed.is_absolute() ? listed : pvd.parent_path() / listed});
    }
    if (out.empty()) throw FatalError(name, 0, "", "the collection lists no DataSet");
    std::stable_sort(out.begin(), out.end(),
                     [](const PvdEntry& a, const PvdEntry& b) { return a.time < b.time; });
    return out;
}

vtkSmartPointer<vtkPolyData> readVtp(const fs::path& file)
{
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw FatalError(file.string(), 0, "", "no such .vtp file");
    // A decomposed run's .pvtp: its pieces, one after the other, read as one data set.
    const bool pieces = file.extension() == ".pvtp";
    vtkSmartPointer<vtkXMLReader> reader;
    if (pieces) reader = vtkSmartPointer<vtkXMLPPolyDataReader>::New();
    else reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.string().c_str());
    const int warnings = vtkObject::GetGlobalWarningDisplay();
    vtkObject::SetGlobalWarningDisplay(0);
    reader->Update();
    vtkObject::SetGlobalWarningDisplay(warnings);
    vtkSmartPointer<vtkPolyData> poly = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
    if (reader->GetErrorCode() != 0 || !poly || poly->GetNumberOfPoints() == 0)
        throw FatalError(file.string(), 0, "", std::string("not a readable ") +
                                                   (pieces ? ".pvtp file (or a piece is missing)"
                                                           : ".vtp file") +
                                                   ", or it holds no points");
    return poly;
}

std::vector<double> pvdTimes(const std::vector<PvdEntry>& entries)
{
    std::vector<double> times;
    for (const auto& e : entries) times.push_back(e.time);
    return times;
}

fs::path casePvd(const fs::path& caseDir)
{
    std::error_code ec;
    const fs::path controlDict = caseDir / "system" / "controlDict";
    if (fs::is_regular_file(controlDict, ec))
    {
        const Dictionary control = Dictionary::fromFile(controlDict);
        if (control.found("outputName"))
        {
            const fs::path chosen = caseDir / (control.get<std::string>("outputName") + ".pvd");
            if (!fs::is_regular_file(chosen, ec))
                control.fatal("outputName", "the case has no " + chosen.filename().string() +
                                                " (has it been run since outputName was set?)");
            return chosen;
        }
    }
    auto folder = fs::absolute(caseDir).lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path();
    const fs::path named = caseDir / (folder.filename().string() + ".pvd");
    if (fs::is_regular_file(named, ec)) return named;
    std::vector<fs::path> found;
    for (const auto& e : fs::directory_iterator(caseDir, ec))
        if (e.path().extension() == ".pvd" && e.path().filename() != "blowUp.pvd")
            found.push_back(e.path());
    if (found.size() == 1) return found.front();
    if (found.empty())
        throw FatalError(caseDir.string(), 0, "",
                         "the case folder holds no .pvd collection (has the case been run?)");
    std::string names;
    for (const auto& f : found) names += " " + f.filename().string();
    throw FatalError(caseDir.string(), 0, "",
                     "several .pvd collections (" + names.substr(1) + "), none named " +
                         named.filename().string() + ": give the file");
}

} // namespace sph::io
