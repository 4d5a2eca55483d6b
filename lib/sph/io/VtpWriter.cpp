#include "sph/io/VtpWriter.hpp"

#include "sph/core/FatalError.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkLongLongArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace sph::io
{

namespace fs = std::filesystem;

namespace
{
// The legend of the 'type' array, entry k for code k (ParticleType, ParticleSet.hpp).
constexpr const char* particleTypeNames[] = {"fluid", "wall", "ghost", "wallInterface",
                                             "solid", "solidFixed"};
static_assert(int(ParticleType::Fluid) == 0 && int(ParticleType::Wall) == 1 &&
              int(ParticleType::Ghost) == 2 && int(ParticleType::WallInterface) == 3 &&
              int(ParticleType::Solid) == 4 && int(ParticleType::SolidFixed) == 5 &&
              std::size(particleTypeNames) == 6, "typeNames must follow ParticleType");

// A temporary name next to 'path' (same folder, so rename() is atomic).
fs::path temporaryFor(const fs::path& path)
{
    return path.parent_path() / ("." + path.filename().string() + ".tmp" +
                                 std::to_string(static_cast<long>(::getpid())));
}

// 'v' rounded to 'digits' significant decimal digits (0: unchanged). VTK writes ASCII doubles
// with the fewest digits that read back as the same double, so a rounded value is written with
// at most 'digits' digits.
double roundToDigits(double v, int digits)
{
    if (digits <= 0 || !std::isfinite(v)) return v;
    char b[40];
    std::snprintf(b, sizeof b, "%.*e", digits - 1, v);
    return std::strtod(b, nullptr);
}

// The number NNNNNN of a listed file ".../<name>_NNNNNN.vtp" (or .pvtp), or -1.
long fileNumber(const std::string& file)
{
    const auto dot = file.rfind('.');
    if (dot == std::string::npos || (file.compare(dot, std::string::npos, ".vtp") != 0 &&
                                     file.compare(dot, std::string::npos, ".pvtp") != 0))
        return -1;
    const auto bar = file.rfind('_', dot);
    if (bar == std::string::npos || dot == bar + 1) return -1;
    const std::string digits = file.substr(bar + 1, dot - bar - 1);
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
        return -1;
    return std::stol(digits);
}

void renameInto(const fs::path& tmp, const fs::path& path)
{
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec)
        throw FatalError("cannot move " + tmp.string() + " to " + path.string() + ": " +
                         ec.message());
}
} // namespace

VtpWriter::VtpWriter(fs::path caseDir, std::string caseName, VtpFormat format)
    : caseDir_(std::move(caseDir)), caseName_(std::move(caseName)), format_(format)
{
    std::error_code ec;
    fs::create_directories(caseDir_ / "VTK", ec);
    if (ec)
        throw FatalError("cannot create output folder " + (caseDir_ / "VTK").string() + ": " +
                         ec.message());
}

int VtpWriter::removeStaleTemporaries(const fs::path& folder)
{
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return 0;
    int removed = 0;
    for (const auto& e : fs::directory_iterator(folder, ec))
    {
        const std::string name = e.path().filename().string();
        const auto at = name.rfind(".tmp");
        if (name.empty() || name[0] != '.' || at == std::string::npos || at + 4 >= name.size())
            continue;
        const std::string digits = name.substr(at + 4);
        if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        const long pid = std::stol(digits);
        if (pid == static_cast<long>(::getpid())) continue;
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // still running
        if (fs::remove(e.path(), ec)) ++removed;
    }
    return removed;
}

void VtpWriter::writeFileAtomically(const fs::path& path, const std::string& text)
{
    const fs::path tmp = temporaryFor(path);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw FatalError("cannot write " + tmp.string());
        out << text;
        out.flush();
        if (!out)
        {
            out.close();
            std::error_code ec;
            fs::remove(tmp, ec);
            throw FatalError("writing " + path.string() + " failed (disk full?); the previous " +
                             "version, if any, is kept");
        }
    }
    renameInto(tmp, path);
}

template <int Dim>
void VtpWriter::addGhostsWith(std::function<void(ParticleSet<Dim>&)> addGhosts)
{
    if constexpr (Dim == 2) addGhosts2_ = std::move(addGhosts);
    else addGhosts3_ = std::move(addGhosts);
}

std::string VtpWriter::fileName(std::size_t number, const std::string& tail) const
{
    std::ostringstream name;
    name << caseName_ << "_" << std::setw(6) << std::setfill('0') << number << tail;
    return name.str();
}

template <int Dim>
void VtpWriter::write(const ParticleSet<Dim>& ps, double time,
                      const std::vector<PointArray>& extra)
{
    const std::string name = fileName(nextNumber_, ".vtp");
    writeState(ps, time, extra, caseDir_ / "VTK" / name);
    written_.emplace_back(time, "VTK/" + name);
    ++nextNumber_;
    writePvd();
}

template <int Dim>
void VtpWriter::writePiece(const ParticleSet<Dim>& ps, double time, std::size_t number,
                           int piece, const std::vector<PointArray>& extra)
{
    writeState(ps, time, extra,
               caseDir_ / "VTK" / fileName(number, "_" + std::to_string(piece) + ".vtp"));
}

void VtpWriter::writePieces(double time, int pieces)
{
    std::ostringstream s;
    s << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PPolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <PPolyData GhostLevel=\"0\">\n"
      << "    <PPointData Vectors=\"U\">\n";
    for (const auto& a : arrays_)
        s << "      <PDataArray type=\"" << a.type << "\" Name=\"" << a.name
          << "\" NumberOfComponents=\"" << a.components << "\"/>\n";
    s << "    </PPointData>\n"
      << "    <PPoints>\n"
      << "      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
      << "    </PPoints>\n";
    for (int k = 0; k < pieces; ++k)
        s << "    <Piece Source=\"" << fileName(nextNumber_, "_" + std::to_string(k) + ".vtp")
          << "\"/>\n";
    s << "  </PPolyData>\n</VTKFile>\n";
    const std::string name = fileName(nextNumber_, ".pvtp");
    writeFileAtomically(caseDir_ / "VTK" / name, s.str());
    written_.emplace_back(time, "VTK/" + name);
    ++nextNumber_;
    writePvd();
}

template <int Dim>
void VtpWriter::writeState(const ParticleSet<Dim>& ps, double time,
                           const std::vector<PointArray>& extra, const fs::path& path)
{
    const auto& addGhosts = [this]() -> const std::function<void(ParticleSet<Dim>&)>& {
        if constexpr (Dim == 2) return addGhosts2_;
        else return addGhosts3_;
    }();
    if (!addGhosts)
    {
        writeParticles(ps, ps.realCount(), time, extra, path);
        return;
    }
    ParticleSet<Dim> withGhosts;
    withGhosts.copyRealFrom(ps);
    addGhosts(withGhosts);
    writeParticles(withGhosts, withGhosts.size(), time, extra, path);
}

template <int Dim>
void VtpWriter::writeParticles(const ParticleSet<Dim>& ps, std::size_t count, double time,
                               const std::vector<PointArray>& extra, const fs::path& path)
{
    const vtkIdType n = static_cast<vtkIdType>(count);
    const vtkIdType real = static_cast<vtkIdType>(ps.realCount());

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    vtkNew<vtkDoubleArray> U;
    U->SetName("U");
    U->SetNumberOfComponents(3);
    U->SetNumberOfTuples(n);
    vtkNew<vtkDoubleArray> p, rho, m, volume, h;
    p->SetName("p");
    rho->SetName("rho");
    m->SetName("m");
    volume->SetName("volume");
    h->SetName("h");
    for (auto* a : {p.Get(), rho.Get(), m.Get(), volume.Get()}) a->SetNumberOfTuples(n);
    const bool writeH = smoothingLength_ > 0;
    if (writeH) h->SetNumberOfTuples(n);
    vtkNew<vtkIntArray> type;
    type->SetName("type");
    type->SetNumberOfTuples(n);
    vtkNew<vtkLongLongArray> id;
    id->SetName("id");
    id->SetNumberOfTuples(n);
    vtkNew<vtkCellArray> verts;

    const int digits = format_.ascii ? format_.precision : 0;
    const auto r = [digits](double v) { return roundToDigits(v, digits); };
    for (vtkIdType i = 0; i < n; ++i)
    {
        double xyz[3] = {0, 0, 0}, uvw[3] = {0, 0, 0};
        for (int a = 0; a < Dim; ++a)
        {
            xyz[a] = r(ps.x[i][a]);
            uvw[a] = r(ps.v[i][a]);
        }
        points->SetPoint(i, xyz);
        U->SetTuple(i, uvw);
        p->SetValue(i, r(ps.p[i]));
        rho->SetValue(i, r(ps.rho[i]));
        m->SetValue(i, r(ps.m[i]));
        volume->SetValue(i, r(ps.m[i] / ps.rho[i]));
        if (writeH) h->SetValue(i, r(smoothingLength_));
        type->SetValue(i, ps.type[i]);
        id->SetValue(i, ps.id[i]);
        verts->InsertNextCell(1, &i);
    }

    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetVerts(verts);
    auto* pd = poly->GetPointData();
    pd->AddArray(U);
    pd->SetActiveVectors("U");
    pd->AddArray(p);
    pd->AddArray(rho);
    pd->AddArray(m);
    pd->AddArray(type);
    pd->AddArray(id);
    pd->AddArray(volume);
    if (writeH) pd->AddArray(h);
    for (const auto& e : extra)
    {
        if (e.values.size() != static_cast<std::size_t>(real * e.components))
            throw FatalError("VtpWriter: array '" + e.name + "' has the wrong size");
        vtkNew<vtkDoubleArray> a;
        a->SetName(e.name.c_str());
        a->SetNumberOfComponents(e.components);
        a->SetNumberOfTuples(n);
        for (vtkIdType i = 0; i < n; ++i)
            for (int c = 0; c < e.components; ++c)
                a->SetComponent(i, c, i < real ? r(e.values[i * e.components + c])
                                               : std::numeric_limits<double>::quiet_NaN());
        pd->AddArray(a);
    }

    vtkNew<vtkDoubleArray> timeValue;
    timeValue->SetName("TimeValue");
    timeValue->SetNumberOfTuples(1);
    timeValue->SetValue(0, time);
    vtkNew<vtkStringArray> typeNames;
    typeNames->SetName("typeNames");
    for (const char* t : particleTypeNames) typeNames->InsertNextValue(t);
    poly->GetFieldData()->AddArray(timeValue);
    poly->GetFieldData()->AddArray(typeNames);

    arrays_.clear();
    for (int k = 0; k < pd->GetNumberOfArrays(); ++k)
    {
        vtkDataArray* a = pd->GetArray(k);
        arrays_.push_back({a->GetDataType() == VTK_INT         ? "Int32"
                           : a->GetDataType() == VTK_LONG_LONG ? "Int64"
                                                               : "Float64",
                           a->GetName(), a->GetNumberOfComponents()});
    }
    const fs::path tmp = temporaryFor(path);

    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(tmp.string().c_str());
    writer->SetInputData(poly);
    if (format_.ascii)
        writer->SetDataModeToAscii();
    else
    {
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff();
    }
    // A failure is reported below, as a FatalError; VTK's own error print would only repeat it.
    const int warnings = vtkObject::GetGlobalWarningDisplay();
    vtkObject::SetGlobalWarningDisplay(0);
    const int ok = writer->Write();
    vtkObject::SetGlobalWarningDisplay(warnings);
    if (ok != 1 || writer->GetErrorCode() != 0)
    {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw FatalError("cannot write " + path.string() + " (disk full?); the files written " +
                         "before are complete and listed in " + caseName_ + ".pvd");
    }
    renameInto(tmp, path);
}

void VtpWriter::resume(std::vector<std::pair<double, std::string>> written)
{
    written_ = std::move(written);
    nextNumber_ = written_.size();
    for (const auto& entry : written_)
        nextNumber_ = std::max(nextNumber_, static_cast<std::size_t>(fileNumber(entry.second) + 1));
    writePvd();
}

void VtpWriter::writePvd() const
{
    std::ostringstream s;
    s << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
    s << std::setprecision(12);
    for (const auto& [t, file] : written_)
        s << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file
          << "\"/>\n";
    s << "  </Collection>\n</VTKFile>\n";
    writeFileAtomically(caseDir_ / (caseName_ + ".pvd"), s.str());
}

template void VtpWriter::write<2>(const ParticleSet<2>&, double, const std::vector<PointArray>&);
template void VtpWriter::write<3>(const ParticleSet<3>&, double, const std::vector<PointArray>&);
template void VtpWriter::writePiece<2>(const ParticleSet<2>&, double, std::size_t, int,
                                      const std::vector<PointArray>&);
template void VtpWriter::writePiece<3>(const ParticleSet<3>&, double, std::size_t, int,
                                      const std::vector<PointArray>&);
template void VtpWriter::addGhostsWith<2>(std::function<void(ParticleSet<2>&)>);
template void VtpWriter::addGhostsWith<3>(std::function<void(ParticleSet<3>&)>);

} // namespace sph::io
