// libFuzzer target: the dictionary parser and every typed look-up on whatever it accepted.
// Bad input must end in a FatalError (the user-facing error); anything else that escapes (another
// exception type, a crash, a sanitizer report, a hang, unbounded memory) is a finding.
// Built by tests/fuzz/CMakeLists.txt with clang -fsanitize=fuzzer,address,undefined; run by
// tests/fuzz/runFuzz.sh (CTest 'fuzzDictionary') with the tutorials' dictionaries as seeds.
#include "sph/core/FatalError.hpp"
#include "sph/io/Dictionary.hpp"
#include "sph/io/RunControl.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace
{
template <class F>
void tryIt(F&& f)
{
    try
    {
        f();
    }
    catch (const sph::FatalError&)
    {
    }
}

void exercise(const sph::io::Dictionary& d, int depth)
{
    using namespace sph;
    if (depth > 120) __builtin_trap();  // the parser bounds nesting at 100
    for (const auto& key : d.keys())
    {
        if (d.isDict(key))
        {
            tryIt([&] { exercise(d.subDict(key), depth + 1); });
            continue;
        }
        tryIt([&] { (void)d.get<double>(key); });
        tryIt([&] { (void)d.get<int>(key); });
        tryIt([&] { (void)d.get<long>(key); });
        tryIt([&] { (void)d.get<bool>(key); });
        tryIt([&] { (void)d.get<std::string>(key); });
        tryIt([&] { (void)d.get<Vec<2>>(key); });
        tryIt([&] { (void)d.get<Vec<3>>(key); });
        tryIt([&] { (void)d.get<std::vector<double>>(key); });
        tryIt([&] { (void)d.get<std::vector<std::string>>(key); });
        tryIt([&] { (void)d.get<std::vector<Vec<2>>>(key); });
        tryIt([&] { (void)d.get<std::vector<Vec<3>>>(key); });
        tryIt([&] { (void)d.getPositive(key); });
        tryIt([&] { (void)d.getNonNegative(key); });
        tryIt([&] { (void)d.getInRange(key, -1, 1); });
        tryIt([&] { (void)d.getWord(key, {"yes", "no", "latestTime"}); });
        tryIt([&] { (void)d.tokens(key); });
        (void)d.lineOf(key);
    }
    tryIt([&] { d.allowKeys({"application", "endTime", "nu", "rho0", "width"}); });
    tryIt([&] { (void)d.get<double>("missing"); });
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    try
    {
        // A folder that does not exist: #include "relative" fails cleanly, never reads the disk.
        const auto d = sph::io::Dictionary::fromString(text, "/nonexistent/fuzz/controlDict");
        exercise(d, 0);
        tryIt([&] { (void)sph::io::RunControl::read(d, "couetteSPH"); });
        sph::io::Dictionary copy = d;  // copies and moves of what was parsed
        sph::io::Dictionary moved = std::move(copy);
        tryIt([&] { moved.set("endTime", "(1 2"); });
        tryIt([&] { moved.set("deltaT", "1e-3"); });
        exercise(moved, 0);
    }
    catch (const sph::FatalError&)
    {
    }
    return 0;
}
