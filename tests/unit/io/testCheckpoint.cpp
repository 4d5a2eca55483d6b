// Checkpoint files: a round trip keeps every bit (NaN payloads, signed zeros, denormals,
// int64 extremes, controller state); a truncated, foreign, altered or absent file is refused with
// a FatalError naming it; the series keeps the newest two; CsvWriter resumes after a restart
// time, trimming later rows; the particle restore refuses a geometry that changed.
#define BOOST_TEST_MODULE testCheckpoint
#include <boost/test/unit_test.hpp>

#include "sph/io/Checkpoint.hpp"
#include "sph/io/CsvWriter.hpp"
#include "sph/scene/ParticleCheckpoint.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <unistd.h>

using namespace sph;
namespace fs = std::filesystem;

namespace
{
fs::path scratch(const std::string& name)
{
    const fs::path d = fs::temp_directory_path() / ("sphCheckpointTest" + std::to_string(::getpid())) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

io::CheckpointData sample()
{
    ParticleSet<2> ps;
    ps.addReal(Vec<2>(0.1, 0.2), Vec<2>(-0.0, 1e-310), 1000.5, 1e-6, ParticleType::Fluid);
    ps.addReal(Vec<2>(std::nextafter(1.0, 2.0), 3), Vec<2>(5, 6), 999.25, 2e-6, ParticleType::Wall);
    ps.addReal(Vec<2>(7, 8), Vec<2>(9, 10), 1001, 3e-6, ParticleType::WallInterface);
    ps.p = {1.5, -2.5, std::numeric_limits<double>::denorm_min()};
    ps.id = {std::numeric_limits<std::int64_t>::max(), 0, 17};
    io::CheckpointData d;
    d.application = "testApp";
    d.time = 0.1 + 0.2;
    d.step = 123456789012L;
    d.deltaT = 1.0 / 3.0;
    d.writeIndex = 4;
    d.writeInterval = 0.25;
    d.checkpointIndex = 2;
    saveParticles(ps, d);
    d.state["bodyForce"] = {1.0 / 7.0, -0.0};
    d.state["empty"] = {};
    d.writtenTimes = {0, 0.25};
    d.writtenFiles = {"VTK/c_000000.vtp", "VTK/c_000001.vtp"};
    return d;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

template <class F>
std::string errorOf(F&& f)
{
    try
    {
        f();
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}
} // namespace

BOOST_AUTO_TEST_CASE(roundTripKeepsEveryBit)
{
    const auto dir = scratch("roundTrip");
    auto d = sample();
    d.doubles["x"][0] = std::numeric_limits<double>::quiet_NaN();  // any bit pattern survives
    d.write(dir / "c.h5");
    const auto r = io::CheckpointData::read(dir / "c.h5");
    BOOST_TEST(r.application == "testApp");
    BOOST_TEST(r.dim == 2);
    BOOST_TEST(r.step == d.step);
    BOOST_TEST(std::memcmp(&r.time, &d.time, sizeof d.time) == 0);
    BOOST_TEST(r.deltaT == d.deltaT);
    BOOST_TEST(r.writeIndex == 4);
    BOOST_TEST(r.checkpointIndex == 2);
    BOOST_TEST(r.particleCount == 3u);
    for (const auto& [name, v] : d.doubles) BOOST_TEST(sameBits(v, r.doubles.at(name)), name);
    BOOST_TEST(r.integers.at("id") == d.integers.at("id"));
    BOOST_TEST(r.integers.at("type") == d.integers.at("type"));
    BOOST_TEST(sameBits(r.state.at("bodyForce"), d.state.at("bodyForce")));
    BOOST_TEST(r.state.at("empty").empty());
    BOOST_TEST(r.writtenFiles == d.writtenFiles);
    BOOST_TEST(r.writtenTimes == d.writtenTimes);
    // The same state writes the same bytes (no time stamps in the file).
    d.write(dir / "again.h5");
    std::ifstream a(dir / "c.h5", std::ios::binary), b(dir / "again.h5", std::ios::binary);
    std::stringstream sa, sb;
    sa << a.rdbuf();
    sb << b.rdbuf();
    BOOST_TEST((sa.str() == sb.str()));
    // No temporary file is left behind.
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
    BOOST_TEST(files == 2);
}

BOOST_AUTO_TEST_CASE(damagedFilesAreRefusedByName)
{
    const auto dir = scratch("damaged");
    const auto d = sample();
    d.write(dir / "good.h5");
    std::ifstream in(dir / "good.h5", std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();
    auto writeBytes = [&](const std::string& name, const std::string& content) {
        std::ofstream(dir / name, std::ios::binary) << content;
        return dir / name;
    };
    // Cut short at several places, and a file of foreign bytes.
    for (std::size_t cut : {std::size_t(0), std::size_t(7), std::size_t(100), bytes.size() / 2, bytes.size() - 1})
    {
        const auto f = writeBytes("cut" + std::to_string(cut) + ".h5", bytes.substr(0, cut));
        const auto msg = errorOf([&] { io::CheckpointData::read(f); });
        BOOST_TEST(msg.find(f.string()) != std::string::npos, "cut at " << cut << ": " << msg);
        BOOST_TEST(msg.find("not a usable sphSuite checkpoint") != std::string::npos, msg);
    }
    const auto foreign = writeBytes("foreign.h5", "FoamFile { version 2.0; }\n" + std::string(3000, 'x'));
    BOOST_TEST(errorOf([&] { io::CheckpointData::read(foreign); }).find("not an HDF5 file") != std::string::npos);
    BOOST_TEST(errorOf([&] { io::CheckpointData::read(dir / "absent.h5"); }).find("does not exist") != std::string::npos);
    // One flipped bit in the data: the checksum catches it.
    std::string flipped = bytes;
    const std::size_t at = flipped.find(std::string(reinterpret_cast<const char*>(&d.doubles.at("rho")[0]), 8));
    BOOST_REQUIRE(at != std::string::npos);
    flipped[at] ^= 1;
    const auto altered = writeBytes("altered.h5", flipped);
    BOOST_TEST(errorOf([&] { io::CheckpointData::read(altered); }).find("checksum") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(seriesKeepsTheNewestTwo)
{
    const auto dir = scratch("series");
    io::CheckpointSeries series(dir);
    BOOST_TEST(!series.latest());
    auto d = sample();
    for (long step : {10L, 20L, 30L})
    {
        d.step = step;
        series.write(d);
    }
    const auto all = series.list();
    BOOST_REQUIRE(all.size() == 2u);
    BOOST_TEST(all[0].filename() == "checkpoint_000000020.h5");
    BOOST_TEST(all[1].filename() == "checkpoint_000000030.h5");
    BOOST_TEST(io::CheckpointData::read(*series.latest()).step == 30);
}

BOOST_AUTO_TEST_CASE(restoreChecksTheGeometry)
{
    auto d = sample();
    d.source = "x.h5";
    ParticleSet<2> expected;
    for (int k = 0; k < 3; ++k) expected.addReal(Vec<2>::Zero(), Vec<2>::Zero(), 1, 1, ParticleType::Fluid);
    BOOST_TEST(errorOf([&] { restoreParticles<2>(d, expected); }).find("the geometry or dx changed") != std::string::npos);
    ParticleSet<2> same;
    same.addReal(Vec<2>::Zero(), Vec<2>::Zero(), 1, 1, ParticleType::Fluid);
    same.addReal(Vec<2>::Zero(), Vec<2>::Zero(), 1, 1, ParticleType::Wall);
    same.addReal(Vec<2>::Zero(), Vec<2>::Zero(), 1, 1, ParticleType::WallInterface);
    const auto ps = restoreParticles<2>(d, same);
    BOOST_TEST(ps.realCount() == 3u);
    BOOST_TEST(ps.id[0] == std::numeric_limits<std::int64_t>::max());
    BOOST_TEST(ps.x[1][0] == std::nextafter(1.0, 2.0));
    d.doubles["rho"].pop_back();
    BOOST_TEST(errorOf([&] { restoreParticles<2>(d, same); }).find("'rho' has 2 values for 3 particles") != std::string::npos);
    io::CheckpointState state{{{"f", {1, 2}}}, "x.h5"};
    BOOST_TEST(state.get("f", 2).size() == 2u);
    BOOST_TEST(errorOf([&] { state.get("f", 3); }).find("x.h5") != std::string::npos);
    BOOST_TEST(errorOf([&] { state.get("g"); }).find("no controller state 'g'") != std::string::npos);
    // A monitor's running scalars: packed in order, unpacked into the same variables.
    double a = 1.0 / 3.0, b = -0.0, c = 0, e = 0;
    io::CheckpointState packed{{{"monitor", io::packScalars({&a, &b})}}, "x.h5"};
    packed.unpackScalars("monitor", {&c, &e});
    BOOST_TEST(c == a);
    BOOST_TEST(std::signbit(e));
    BOOST_TEST(errorOf([&] { packed.unpackScalars("monitor", {&c}); }).find("has 2 values, expected 1") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(csvResumesAfterTheRestartTime)
{
    const auto dir = scratch("csv");
    const auto file = dir / "m.csv";
    {
        io::CsvWriter w(file, {"time", "a"});
        for (int k = 0; k <= 5; ++k) w.row({0.1 * k, double(k)});
    }
    {
        std::ofstream(file, std::ios::app) << "0.6,6";  // a half row left by a killed run
        io::CsvWriter w(file, {"time", "a"}, 0.1 * 3);
        w.row({0.4, 40});
    }
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    BOOST_TEST(ss.str() == "time,a\n0,0\n0.1,1\n0.2,2\n0.3,3\n0.4,40\n");
    // Another header: refused; a missing file: started afresh.
    BOOST_TEST(errorOf([&] { io::CsvWriter(file, {"time", "b"}, 0.3); }).find("other columns") != std::string::npos);
    io::CsvWriter fresh(dir / "new.csv", {"time"}, 1.0);
    fresh.row({2});
    std::ifstream n(dir / "new.csv");
    std::stringstream sn;
    sn << n.rdbuf();
    BOOST_TEST(sn.str() == "time\n2\n");
}

BOOST_AUTO_TEST_CASE(csvFullDiskKeepsCompleteRows)
{
    // /dev/full accepts the open and fails every write with ENOSPC.
    if (!fs::exists("/dev/full")) return;
    const std::string msg = errorOf([] { io::CsvWriter w("/dev/full", {"time"}); });
    BOOST_TEST(msg.find("/dev/full") != std::string::npos, msg);
    BOOST_TEST(msg.find("failed") != std::string::npos, msg);
}
