#include "sph/io/Checkpoint.hpp"

#include "sph/core/FatalError.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace sph::io
{

namespace fs = std::filesystem;

namespace
{

constexpr const char* formatName = "sphSuite checkpoint";

// FNV-1a, 64 bit: a cheap checksum over everything the file holds.
struct Fnv
{
    std::uint64_t h = 1469598103934665603ull;
    void add(const void* data, std::size_t n)
    {
        const auto* b = static_cast<const unsigned char*>(data);
        for (std::size_t k = 0; k < n; ++k)
        {
            h ^= b[k];
            h *= 1099511628211ull;
        }
    }
    void add(const std::string& s) { add(s.data(), s.size()); }
    template <class T>
    void addValue(const T& v)
    {
        add(&v, sizeof v);
    }
};

std::uint64_t checksumOf(const CheckpointData& d)
{
    Fnv f;
    f.add(d.application);
    f.addValue(d.dim);
    f.addValue(d.time);
    f.addValue(d.step);
    f.addValue(d.deltaT);
    f.addValue(d.writeIndex);
    f.addValue(d.writeInterval);
    f.addValue(d.checkpointIndex);
    const auto count = static_cast<std::uint64_t>(d.particleCount);
    f.addValue(count);
    for (const auto& [name, v] : d.doubles)
    {
        f.add("particles/" + name);
        f.add(v.data(), v.size() * sizeof(double));
    }
    for (const auto& [name, v] : d.integers)
    {
        f.add("particles/" + name);
        f.add(v.data(), v.size() * sizeof(std::int64_t));
    }
    for (const auto& [name, v] : d.state)
    {
        f.add("state/" + name);
        f.add(v.data(), v.size() * sizeof(double));
    }
    f.add(d.writtenTimes.data(), d.writtenTimes.size() * sizeof(double));
    for (const auto& s : d.writtenFiles) f.add(s + "\n");
    return f.h;
}

// Owning HDF5 handle.
class Handle
{
public:
    using Closer = herr_t (*)(hid_t);
    Handle(hid_t id, Closer close) : id_(id), close_(close) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle()
    {
        if (id_ >= 0) close_(id_);
    }
    operator hid_t() const { return id_; }
    bool valid() const { return id_ >= 0; }

private:
    hid_t id_;
    Closer close_;
};

// Errors of the HDF5 calls: one message naming the file.
struct Writer
{
    std::string file;
    hid_t dcpl;

    [[noreturn]] void fail(const std::string& what) const
    {
        throw FatalError("cannot write checkpoint " + file + ": " + what + " (disk full?)");
    }
    void check(herr_t status, const std::string& what) const
    {
        if (status < 0) fail(what);
    }

    template <class T>
    void attribute(hid_t where, const char* name, hid_t type, const T& value) const
    {
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        Handle a(H5Acreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        if (!a.valid()) fail(std::string("attribute ") + name);
        check(H5Awrite(a, type, &value), std::string("attribute ") + name);
    }
    void attribute(hid_t where, const char* name, const std::string& value) const
    {
        Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type, std::max<std::size_t>(1, value.size()));
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        Handle a(H5Acreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        if (!a.valid()) fail(std::string("attribute ") + name);
        std::string padded = value.empty() ? std::string(1, '\0') : value;
        check(H5Awrite(a, type, padded.data()), std::string("attribute ") + name);
    }
    void dataset(hid_t where, const std::string& name, hid_t type, const void* data,
                 std::size_t n) const
    {
        const hsize_t dims[1] = {static_cast<hsize_t>(n)};
        Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
        Handle ds(H5Dcreate2(where, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                  H5Dclose);
        if (!ds.valid()) fail("dataset " + name);
        if (n > 0) check(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "dataset " + name);
    }
    hid_t group(hid_t where, const char* name, hid_t gcpl) const
    {
        const hid_t g = H5Gcreate2(where, name, H5P_DEFAULT, gcpl, H5P_DEFAULT);
        if (g < 0) fail(std::string("group ") + name);
        return g;
    }
};

struct Reader
{
    std::string file;
    std::uintmax_t fileBytes = 0;

    [[noreturn]] void fail(const std::string& what) const
    {
        throw FatalError(file, 0, "",
                         "not a usable sphSuite checkpoint: " + what +
                             ".\n    The file is damaged, cut short or not a checkpoint. Move it "
                             "away; -restart then continues from the previous checkpoint, if "
                             "there is one.");
    }

    template <class T>
    T attribute(hid_t where, const char* name, hid_t type) const
    {
        if (H5Aexists(where, name) <= 0) fail(std::string("attribute '") + name + "' is missing");
        Handle a(H5Aopen(where, name, H5P_DEFAULT), H5Aclose);
        Handle t(H5Aget_type(a), H5Tclose);
        if (!a.valid() || !t.valid() || H5Tget_class(t) != H5Tget_class(type))
            fail(std::string("attribute '") + name + "' has the wrong type");
        T value{};
        if (H5Aread(a, type, &value) < 0) fail(std::string("attribute '") + name + "' unreadable");
        return value;
    }
    std::string stringAttribute(hid_t where, const char* name) const
    {
        if (H5Aexists(where, name) <= 0) fail(std::string("attribute '") + name + "' is missing");
        Handle a(H5Aopen(where, name, H5P_DEFAULT), H5Aclose);
        Handle t(H5Aget_type(a), H5Tclose);
        if (!a.valid() || !t.valid() || H5Tget_class(t) != H5T_STRING || H5Tis_variable_str(t) > 0)
            fail(std::string("attribute '") + name + "' is not a string");
        const std::size_t n = H5Tget_size(t);
        if (n == 0 || n > (1u << 20)) fail(std::string("attribute '") + name + "' has a bad size");
        std::string s(n, '\0');
        if (H5Aread(a, t, s.data()) < 0) fail(std::string("attribute '") + name + "' unreadable");
        s.resize(std::strlen(s.c_str()));
        return s;
    }
    // A 1-D dataset read as doubles or int64 (whatever it is stored as, within its class).
    template <class T>
    std::vector<T> dataset(hid_t where, const std::string& name, hid_t memType) const
    {
        Handle ds(H5Dopen2(where, name.c_str(), H5P_DEFAULT), H5Dclose);
        if (!ds.valid()) fail("dataset '" + name + "' is missing or unreadable");
        Handle space(H5Dget_space(ds), H5Sclose);
        if (!space.valid() || H5Sget_simple_extent_ndims(space) != 1)
            fail("dataset '" + name + "' is not one-dimensional");
        hsize_t n = 0;
        H5Sget_simple_extent_dims(space, &n, nullptr);
        if (n * sizeof(T) > fileBytes)
            fail("dataset '" + name + "' claims more data than the file holds");
        std::vector<T> v(static_cast<std::size_t>(n));
        if (n > 0 && H5Dread(ds, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
            fail("dataset '" + name + "' cannot be read (cut short?)");
        return v;
    }
    H5T_class_t classOf(hid_t where, const std::string& name) const
    {
        Handle ds(H5Dopen2(where, name.c_str(), H5P_DEFAULT), H5Dclose);
        if (!ds.valid()) fail("dataset '" + name + "' is unreadable");
        Handle t(H5Dget_type(ds), H5Tclose);
        return t.valid() ? H5Tget_class(t) : H5T_NO_CLASS;
    }
    std::vector<std::string> members(hid_t group) const
    {
        std::vector<std::string> names;
        H5G_info_t info;
        if (H5Gget_info(group, &info) < 0) fail("a group cannot be read");
        for (hsize_t k = 0; k < info.nlinks; ++k)
        {
            char buf[256];
            const ssize_t len = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, buf,
                                                   sizeof buf, H5P_DEFAULT);
            if (len < 0 || len >= static_cast<ssize_t>(sizeof buf)) fail("a member name is unreadable");
            names.emplace_back(buf, static_cast<std::size_t>(len));
        }
        return names;
    }
    // What a group holds, for messages: its first few members and attributes.
    std::string contents(hid_t group) const
    {
        std::string s;
        const auto add = [&](const std::string& what) { s += (s.empty() ? "" : ", ") + what; };
        H5G_info_t info;
        const hsize_t shown = 6;
        if (H5Gget_info(group, &info) >= 0)
            for (hsize_t k = 0; k < info.nlinks && k < shown; ++k)
            {
                char buf[128];
                if (H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, buf, sizeof buf,
                                       H5P_DEFAULT) > 0)
                    add("/" + std::string(buf));
            }
        for (hsize_t k = 0; k < shown; ++k)
        {
            char buf[128];
            if (H5Aget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, buf, sizeof buf,
                                   H5P_DEFAULT) <= 0)
                break;  // no more attributes
            add("attribute '" + std::string(buf) + "'");
        }
        return s.empty() ? "nothing" : s;
    }
    hid_t group(hid_t where, const char* name) const
    {
        if (H5Lexists(where, name, H5P_DEFAULT) <= 0) fail(std::string("group '") + name + "' is missing");
        const hid_t g = H5Gopen2(where, name, H5P_DEFAULT);
        if (g < 0) fail(std::string("group '") + name + "' is unreadable");
        return g;
    }
};

void syncFile(const fs::path& path)
{
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd >= 0)
    {
        ::fsync(fd);
        ::close(fd);
    }
}

} // namespace

const std::vector<double>& CheckpointState::get(const std::string& key, std::size_t expectedSize) const
{
    auto it = values.find(key);
    if (it == values.end())
        throw FatalError(file, 0, key,
                         "the checkpoint holds no controller state '" + key +
                             "' (written by another version or another application?)");
    if (expectedSize > 0 && it->second.size() != expectedSize)
        throw FatalError(file, 0, key,
                         "controller state '" + key + "' has " + std::to_string(it->second.size()) +
                             " values, expected " + std::to_string(expectedSize));
    return it->second;
}

void CheckpointState::unpackScalars(const std::string& key, const std::vector<double*>& into) const
{
    const auto& v = get(key, into.size());
    std::size_t k = 0;
    for (double* x : into) *x = v[k++];
}

std::vector<double> packScalars(const std::vector<double*>& from)
{
    std::vector<double> v;
    for (const double* x : from) v.push_back(*x);
    return v;
}

const std::vector<double>& CheckpointData::doubleField(const std::string& name, int components) const
{
    auto it = doubles.find(name);
    if (it == doubles.end())
        throw FatalError(source, 0, name, "the checkpoint has no particle field '" + name + "'");
    if (it->second.size() != particleCount * static_cast<std::size_t>(components))
        throw FatalError(source, 0, name,
                         "particle field '" + name + "' has " + std::to_string(it->second.size()) +
                             " values for " + std::to_string(particleCount) + " particles x " +
                             std::to_string(components) + " components");
    return it->second;
}

const std::vector<std::int64_t>& CheckpointData::integerField(const std::string& name) const
{
    auto it = integers.find(name);
    if (it == integers.end())
        throw FatalError(source, 0, name, "the checkpoint has no particle field '" + name + "'");
    if (it->second.size() != particleCount)
        throw FatalError(source, 0, name,
                         "particle field '" + name + "' has " + std::to_string(it->second.size()) +
                             " values for " + std::to_string(particleCount) + " particles");
    return it->second;
}

void CheckpointData::write(const fs::path& file) const
{
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const fs::path tmp =
        file.parent_path() / ("." + file.filename().string() + ".tmp" + std::to_string(::getpid()));
    try
    {
        Handle f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
        if (!f.valid()) throw FatalError("cannot create checkpoint file " + tmp.string());
        // No modification times in the file: the same state gives the same bytes.
        Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        H5Pset_obj_track_times(dcpl, 0);
        Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
        H5Pset_obj_track_times(gcpl, 0);
        Writer w{tmp.string(), dcpl};

        w.attribute(f, "format", std::string(formatName));
        w.attribute(f, "version", H5T_NATIVE_INT, formatVersion);
        w.attribute(f, "application", application);
        w.attribute(f, "dim", H5T_NATIVE_INT, dim);
        w.attribute(f, "time", H5T_NATIVE_DOUBLE, time);
        w.attribute(f, "step", H5T_NATIVE_LONG, step);
        w.attribute(f, "deltaT", H5T_NATIVE_DOUBLE, deltaT);
        w.attribute(f, "writeIndex", H5T_NATIVE_LONG, writeIndex);
        w.attribute(f, "writeInterval", H5T_NATIVE_DOUBLE, writeInterval);
        w.attribute(f, "checkpointIndex", H5T_NATIVE_LONG, checkpointIndex);
        w.attribute(f, "particleCount", H5T_NATIVE_ULLONG,
                    static_cast<unsigned long long>(particleCount));
        w.attribute(f, "checksum", H5T_NATIVE_ULLONG,
                    static_cast<unsigned long long>(checksumOf(*this)));
        {
            Handle g(w.group(f, "particles", gcpl), H5Gclose);
            for (const auto& [name, v] : doubles) w.dataset(g, name, H5T_NATIVE_DOUBLE, v.data(), v.size());
            for (const auto& [name, v] : integers) w.dataset(g, name, H5T_NATIVE_INT64, v.data(), v.size());
        }
        {
            Handle g(w.group(f, "state", gcpl), H5Gclose);
            for (const auto& [name, v] : state) w.dataset(g, name, H5T_NATIVE_DOUBLE, v.data(), v.size());
        }
        {
            Handle g(w.group(f, "output", gcpl), H5Gclose);
            w.dataset(g, "times", H5T_NATIVE_DOUBLE, writtenTimes.data(), writtenTimes.size());
            std::string files;
            for (const auto& s : writtenFiles) files += s + "\n";
            w.dataset(g, "files", H5T_NATIVE_UCHAR, files.data(), files.size());
        }
        if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) w.fail("flush");
    }
    catch (...)
    {
        std::error_code ec;
        fs::remove(tmp, ec);  // the previous checkpoint, if any, is untouched
        throw;
    }
    syncFile(tmp);
    std::error_code ec;
    fs::rename(tmp, file, ec);
    if (ec)
    {
        fs::remove(tmp, ec);
        throw FatalError("cannot move checkpoint " + tmp.string() + " to " + file.string());
    }
    syncFile(file.parent_path());
}

CheckpointData CheckpointData::read(const fs::path& file)
{
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    Reader r{file.string()};
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw FatalError(file.string(), 0, "", "checkpoint file does not exist");
    r.fileBytes = fs::file_size(file, ec);
    if (H5Fis_hdf5(file.c_str()) <= 0) r.fail("it is not an HDF5 file");
    Handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!f.valid()) r.fail("HDF5 cannot open it (truncated?)");
    // Another program's HDF5 file: say what is missing and what it holds instead.
    if (H5Aexists(f, "format") <= 0)
        r.fail("it is an HDF5 file of another program: the root attribute 'format' = \"" +
               std::string(formatName) + "\" is missing (the file holds " + r.contents(f) + ")");
    if (const auto format = r.stringAttribute(f, "format"); format != formatName)
        r.fail("it is an HDF5 file of another program: its root attribute 'format' is \"" +
               format + "\", not \"" + formatName + "\"");
    const int version = r.attribute<int>(f, "version", H5T_NATIVE_INT);
    if (version != formatVersion)
        r.fail("format version " + std::to_string(version) + ", this build reads version " +
               std::to_string(formatVersion));

    CheckpointData d;
    d.source = file.string();
    d.application = r.stringAttribute(f, "application");
    d.dim = r.attribute<int>(f, "dim", H5T_NATIVE_INT);
    d.time = r.attribute<double>(f, "time", H5T_NATIVE_DOUBLE);
    d.step = r.attribute<long>(f, "step", H5T_NATIVE_LONG);
    d.deltaT = r.attribute<double>(f, "deltaT", H5T_NATIVE_DOUBLE);
    d.writeIndex = r.attribute<long>(f, "writeIndex", H5T_NATIVE_LONG);
    d.writeInterval = r.attribute<double>(f, "writeInterval", H5T_NATIVE_DOUBLE);
    d.checkpointIndex = r.attribute<long>(f, "checkpointIndex", H5T_NATIVE_LONG);
    d.particleCount = static_cast<std::size_t>(
        r.attribute<unsigned long long>(f, "particleCount", H5T_NATIVE_ULLONG));
    const auto checksum = r.attribute<unsigned long long>(f, "checksum", H5T_NATIVE_ULLONG);
    {
        Handle g(r.group(f, "particles"), H5Gclose);
        for (const auto& name : r.members(g))
        {
            const auto c = r.classOf(g, name);
            if (c == H5T_FLOAT) d.doubles[name] = r.dataset<double>(g, name, H5T_NATIVE_DOUBLE);
            else if (c == H5T_INTEGER) d.integers[name] = r.dataset<std::int64_t>(g, name, H5T_NATIVE_INT64);
            else r.fail("particles/" + name + " is neither float nor integer");
        }
    }
    {
        Handle g(r.group(f, "state"), H5Gclose);
        for (const auto& name : r.members(g))
        {
            if (r.classOf(g, name) != H5T_FLOAT) r.fail("state/" + name + " is not float");
            d.state[name] = r.dataset<double>(g, name, H5T_NATIVE_DOUBLE);
        }
    }
    {
        Handle g(r.group(f, "output"), H5Gclose);
        d.writtenTimes = r.dataset<double>(g, "times", H5T_NATIVE_DOUBLE);
        const auto bytes = r.dataset<unsigned char>(g, "files", H5T_NATIVE_UCHAR);
        std::string s(bytes.begin(), bytes.end()), line;
        for (char c : s)
        {
            if (c == '\n')
            {
                d.writtenFiles.push_back(line);
                line.clear();
            }
            else line += c;
        }
        if (!line.empty() || d.writtenFiles.size() != d.writtenTimes.size())
            r.fail("the list of written .vtp files is inconsistent");
    }
    if (checksumOf(d) != checksum) r.fail("checksum mismatch (the contents were altered or damaged)");
    return d;
}

CheckpointSeries::CheckpointSeries(fs::path caseDir) : folder_(std::move(caseDir) / "checkpoints") {}

std::vector<fs::path> CheckpointSeries::list() const
{
    std::vector<std::pair<long, fs::path>> found;
    std::error_code ec;
    if (!fs::is_directory(folder_, ec)) return {};
    for (const auto& e : fs::directory_iterator(folder_, ec))
    {
        const std::string name = e.path().filename().string();
        const std::string prefix = "checkpoint_", suffix = ".h5";
        if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
            continue;
        const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
        if (digits.empty() || digits.size() > 18 ||
            !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
            continue;
        found.emplace_back(std::stol(digits), e.path());
    }
    std::sort(found.begin(), found.end());
    std::vector<fs::path> out;
    for (auto& f : found) out.push_back(f.second);
    return out;
}

std::optional<fs::path> CheckpointSeries::latest() const
{
    auto all = list();
    if (all.empty()) return std::nullopt;
    return all.back();
}

fs::path CheckpointSeries::write(const CheckpointData& data, int keep) const
{
    std::error_code ec;
    fs::create_directories(folder_, ec);
    if (ec) throw FatalError("cannot create " + folder_.string() + ": " + ec.message());
    char name[64];
    std::snprintf(name, sizeof name, "checkpoint_%09ld.h5", data.step);
    const fs::path file = folder_ / name;
    data.write(file);  // the older ones are removed only once this one is complete
    auto all = list();
    for (std::size_t k = 0; k + keep < all.size(); ++k)
        if (all[k] != file) fs::remove(all[k], ec);
    return file;
}

std::optional<CheckpointData> startingCheckpoint(const fs::path& caseDir, const RunControl& rc)
{
    fs::path file;
    std::error_code ec;
    if (!rc.restartFile.empty())
    {
        file = rc.restartFile;
        if (file.is_relative() && fs::exists(caseDir / file, ec)) file = caseDir / file;
        if (!fs::exists(file, ec))
            throw FatalError(rc.restartFile, 0, "", "-restartFrom: checkpoint file does not exist");
    }
    else if (rc.restartRequired || rc.startFrom == RunControl::StartFrom::LatestTime)
    {
        const CheckpointSeries series(caseDir);
        const auto latest = series.latest();
        if (!latest)
        {
            if (rc.restartRequired)
                throw FatalError("-restart: there is no checkpoint to continue from (no " +
                                 (series.folder() / "checkpoint_*.h5").string() +
                                 "); set checkpointInterval in system/controlDict and run from "
                                 "the start first");
            return std::nullopt;  // startFrom latestTime on a fresh case: from t = 0
        }
        file = *latest;
    }
    else
        return std::nullopt;
    auto data = CheckpointData::read(file);
    if (data.application != rc.application)
        throw FatalError(file.string(), 0, "",
                         "this checkpoint was written by " + data.application + ", not by " +
                             rc.application);
    return data;
}

} // namespace sph::io
