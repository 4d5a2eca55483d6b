// Checkpoint: the complete state of a run in one HDF5 file, from which the run continues bit for
// bit as if it had never stopped (TimeLoop writes and reads it; see TimeLoop.hpp).
//
// File layout (HDF5, written with the C library):
//   /                  attributes format = "sphSuite checkpoint", version, application, dim,
//                      time, step, deltaT, writeIndex, writeInterval, checkpointIndex,
//                      particleCount, checksum (FNV-1a 64 of every dataset below, in order)
//   /particles/<name>  per-particle fields in the set's current order: doubles x, v (count x
//                      dim), rho, p, m; integers type, id (anything a scene adds likewise)
//   /state/<key>       the scene's controller state (TimeLoop::saveState): key -> doubles
//   /output/times, /output/files   the .vtp files written so far (the .pvd continues them)
//
// Writing is atomic: a temporary file in the same folder, flushed to disk (fsync), then renamed.
// Reading refuses anything that is not a complete checkpoint (not HDF5, truncated, another
// program's file, a dataset missing or of the wrong size, checksum mismatch) with a FatalError
// naming the file and what is wrong.
//
// CheckpointSeries: the case's checkpoints/ folder: checkpoint_<step>.h5 files; the newest two
// are kept (the previous one survives until the new one is complete, and stays usable if the
// newest is damaged afterwards).
#pragma once

#include "sph/io/RunControl.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sph::io
{

// A scene's controller state: named arrays of doubles (a body-force controller's force and
// integral, a solid's stress tensor per particle in the particle order of the checkpoint, ...).
using StateMap = std::map<std::string, std::vector<double>>;

// The controller state read back from a checkpoint, for TimeLoop::restoreState.
struct CheckpointState
{
    StateMap values;
    std::string file;  // the checkpoint it came from (for messages)

    bool has(const std::string& key) const { return values.count(key) > 0; }
    // The array 'key'; with expectedSize > 0 it must have exactly that many values. Missing key
    // or wrong size -> FatalError naming the checkpoint file and the key.
    const std::vector<double>& get(const std::string& key, std::size_t expectedSize = 0) const;
    // The scalars of one entry written with packScalars, back into the same variables in the
    // same order (FatalError as get() if absent or of another count).
    void unpackScalars(const std::string& key, const std::vector<double*>& into) const;
};

// A scene's running scalars (a monitor's extremes, counters) as one state entry:
//   loop.saveState = [&] { return io::StateMap{{"monitor", io::packScalars({&a, &b})}}; };
//   loop.restoreState = [&](const io::CheckpointState& c) { c.unpackScalars("monitor", {&a, &b}); };
std::vector<double> packScalars(const std::vector<double*>& from);

struct CheckpointData
{
    static constexpr int formatVersion = 1;

    std::string application;
    int dim = 0;
    double time = 0;
    long step = 0;
    double deltaT = 0;          // the last step's deltaT
    long writeIndex = 0;        // index of the next .vtp write time (writeIndex * writeInterval)
    double writeInterval = 0;
    long checkpointIndex = 0;   // index of the next checkpoint time (or step, see RunControl)
    std::size_t particleCount = 0;
    std::map<std::string, std::vector<double>> doubles;         // per-particle, flattened
    std::map<std::string, std::vector<std::int64_t>> integers;  // per-particle
    StateMap state;
    std::vector<double> writtenTimes;        // .vtp written so far: time ...
    std::vector<std::string> writtenFiles;   // ... and path relative to the case folder

    std::string source;  // set by read(): the file it came from

    // Atomic write to 'file' (temporary + fsync + rename); FatalError on any failure.
    void write(const std::filesystem::path& file) const;
    // Read and verify; FatalError naming the file on anything that is not a complete checkpoint.
    static CheckpointData read(const std::filesystem::path& file);

    // A per-particle field that must be present with 'components' values per particle.
    const std::vector<double>& doubleField(const std::string& name, int components) const;
    const std::vector<std::int64_t>& integerField(const std::string& name) const;
};

class CheckpointSeries
{
public:
    explicit CheckpointSeries(std::filesystem::path caseDir);

    const std::filesystem::path& folder() const { return folder_; }
    // checkpoint_<step>.h5 files present, oldest first (by step).
    std::vector<std::filesystem::path> list() const;
    std::optional<std::filesystem::path> latest() const;
    // Write data as checkpoint_<step>.h5, then delete all but the newest 'keep'. Returns the path.
    std::filesystem::path write(const CheckpointData& data, int keep = 2) const;

private:
    std::filesystem::path folder_;
};

// The checkpoint a run starts from, as the controlDict (startFrom) and the command line
// (-restart, -restartFrom FILE) in 'control' say: nothing (start at t = 0) or the checkpoint,
// read and verified (FatalError naming the file otherwise; also when it was written by another
// application). A relative -restartFrom path is looked up in the case folder first.
std::optional<CheckpointData> startingCheckpoint(const std::filesystem::path& caseDir,
                                                 const RunControl& control);

} // namespace sph::io
