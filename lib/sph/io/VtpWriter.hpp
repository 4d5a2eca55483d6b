// VtpWriter: ParaView output. One VTK PolyData file (.vtp, XML, written through VTK) per write
// time under <case>/VTK/, and a collection <case>/<caseName>.pvd listing them with their times,
// so ParaView opens the whole run with one click. Point arrays: U (3 components, z = 0 in 2D),
// p, rho, m, type (the ParticleType codes of ParticleSet.hpp), id, volume (m / rho, the V_j of
// the SPH interpolant), h (the smoothing length, once setSmoothingLength has been called), plus
// any extra arrays a scene adds. Field data: TimeValue (the time; ParaView reads it as the
// file's time when the file is opened alone) and typeNames (string array, entry k names type
// code k: fluid, wall, ghost, wallInterface, solid, solidFixed).
// Ghost particles are written only on request (controlDict 'writeGhosts yes;', addGhostsWith):
// each file then also holds the ghosts of the state it writes, rebuilt by the scene's wall
// treatment from that state (those of the last force evaluation lag a step behind), after the
// real particles, with type 2 and id -1 - (index of the mirrored particle); a scene's own
// arrays are nan on them.
//
// The file names: <case>/<name>.pvd and <case>/VTK/<name>_NNNNNN.vtp, 'name' being the
// controlDict's outputName or the case folder's name (RunControl::outputNameOr).
// A decomposed run (parallel/GatheredOutput.hpp) writes instead, by default, one piece per
// process, VTK/<name>_NNNNNN_<rank>.vtp (writePiece, every process), and the parallel file that
// names them, VTK/<name>_NNNNNN.pvtp (writePieces, one process, once every piece is complete),
// which the .pvd lists: ParaView opens it as one data set.
//
// The data are VTK's appended raw binary by default; VtpFormat::ascii writes readable numbers
// (controlDict 'writeFormat ascii;'), with 'precision' significant digits ('writePrecision';
// 0: every digit, so that the values read back are the doubles written).
//
// Every file is written to a temporary name and renamed into place, so an interrupted run
// never leaves a half-written .vtp or .pvd; the .pvd lists only files that are complete.
#pragma once

#include "sph/core/Types.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sph::io
{

// An extra per-particle array to write: name and one value per real particle.
struct PointArray
{
    std::string name;
    int components;             // 1 (scalar) or more (e.g. 4 for a 2x2 tensor)
    std::vector<double> values; // realCount * components values
};

// How the .vtp data are written (RunControl: writeFormat, writePrecision).
struct VtpFormat
{
    bool ascii = false;
    int precision = 0;  // ascii: significant digits of floating-point numbers, 0 = all
};

class VtpWriter
{
public:
    VtpWriter(std::filesystem::path caseDir, std::string caseName, VtpFormat format = {});

    const VtpFormat& format() const { return format_; }
    // The name of the files: <name>.pvd, VTK/<name>_NNNNNN.vtp.
    const std::string& name() const { return caseName_; }

    // Write the ghost particles too: 'addGhosts' is given a copy of the real particles before
    // each write and adds the ghosts of that state (e.g. GhostWalls::update).
    template <int Dim>
    void addGhostsWith(std::function<void(ParticleSet<Dim>&)> addGhosts);

    // The kernel's smoothing length h, written as the point array 'h' (ParaView's SPH filters
    // and sphProbe read it); 0 (the default): no 'h' array.
    void setSmoothingLength(double h) { smoothingLength_ = h; }
    double smoothingLength() const { return smoothingLength_; }

    template <int Dim>
    void write(const ParticleSet<Dim>& ps, double time, const std::vector<PointArray>& extra = {});

    // Files written so far: (time, path relative to the case folder).
    const std::vector<std::pair<double, std::string>>& written() const { return written_; }

    // One process's part of a decomposed write: its particles as piece 'piece' of the write
    // numbered 'number' (every process, the same number: the next one of the writing
    // process's series); not listed in the .pvd.
    template <int Dim>
    void writePiece(const ParticleSet<Dim>& ps, double time, std::size_t number, int piece,
                    const std::vector<PointArray>& extra = {});
    // Then, on the process that writes the .pvd (it wrote a piece of this write too): the .pvtp
    // of 'pieces' pieces numbered nextNumber(), listed in the .pvd.
    void writePieces(double time, int pieces);
    std::size_t nextNumber() const { return nextNumber_; }

    // Continue a series after a restart: these files were written before (the .pvd is rewritten
    // to list exactly them; the next .vtp gets the number after the highest of theirs).
    void resume(std::vector<std::pair<double, std::string>> written);

    // Write 'text' to 'path' atomically (temporary file in the same folder, then rename).
    static void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

    // Remove the temporary files (.<name>.tmp<pid>) that a killed process left in 'folder'
    // (only those whose process is gone). Returns how many.
    static int removeStaleTemporaries(const std::filesystem::path& folder);

private:
    void writePvd() const;
    // <name>_NNNNNN.vtp, or piece k: <name>_NNNNNN_k.vtp, or the parallel file: .pvtp.
    std::string fileName(std::size_t number, const std::string& tail) const;
    // 'ps' (with its ghosts when asked: addGhostsWith) to 'path'.
    template <int Dim>
    void writeState(const ParticleSet<Dim>& ps, double time, const std::vector<PointArray>& extra,
                    const std::filesystem::path& path);
    // The first 'count' particles of 'ps'; the extra arrays cover its real particles.
    template <int Dim>
    void writeParticles(const ParticleSet<Dim>& ps, std::size_t count, double time,
                        const std::vector<PointArray>& extra, const std::filesystem::path& path);

    // The point arrays of the last file written (VTK type name, name, components): a .pvtp
    // declares its pieces' arrays.
    struct ArrayLayout
    {
        std::string type, name;
        int components;
    };
    std::vector<ArrayLayout> arrays_;

    std::filesystem::path caseDir_;
    std::string caseName_;
    VtpFormat format_;
    double smoothingLength_ = 0;
    std::vector<std::pair<double, std::string>> written_;
    std::size_t nextNumber_ = 0;  // of the next file, <case>_NNNNNN.vtp
    std::function<void(ParticleSet<2>&)> addGhosts2_;  // writeGhosts, per dimension
    std::function<void(ParticleSet<3>&)> addGhosts3_;
};

} // namespace sph::io
