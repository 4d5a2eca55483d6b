// Cell list against brute force: every pair closer than the cut-off is found exactly once,
// with and without a periodic axis, also when the periodic axis holds only two cells.
#define BOOST_TEST_MODULE testCellList
#include <boost/test/unit_test.hpp>

#include "sph/neighbour/CellList.hpp"
#include "sph/neighbour/PairLoop.hpp"

#include <cmath>
#include <random>
#include <set>

using namespace sph;

namespace
{
using PairSet = std::set<std::pair<std::size_t, std::size_t>>;

PairSet bruteForce(const std::vector<Vec<2>>& x, const Domain<2>& d, double cut)
{
    PairSet s;
    for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = 0; j < x.size(); ++j)
            if (i != j && d.separation(x[i], x[j]).norm() < cut) s.insert({i, j});
    return s;
}

PairSet fromCells(const std::vector<Vec<2>>& x, const Domain<2>& d, double cut, std::size_t& dup)
{
    CellList<2> cl;
    cl.build(x, x.size(), d, cut);
    PairSet s;
    dup = 0;
    // The one pair loop (neighbour/PairLoop.hpp) over support-sized cells.
    forEachNeighbourhood(cl, x.size(), [&](std::size_t i, const auto& near) {
        near.forEachWithin(x.data(), d, x[i], cut * cut, [&](std::size_t j, const Vec<2>&, double) {
            if (!s.insert({i, j}).second) ++dup;
        });
    }, /*parallel=*/false);
    return s;
}

// The same through the neighbour loop's path: CellList<2, Reach>::neighbourRanges (rows of
// cells merged into ranges of the sorted index, the scenes' loop).
template <int Reach>
PairSet fromRanges(const std::vector<Vec<2>>& x, const Domain<2>& d, double cut, std::size_t& dup)
{
    CellList<2, Reach> cl;
    cl.build(x, x.size(), d, cut);
    PairSet s;
    dup = 0;
    std::array<std::pair<std::size_t, std::size_t>, CellList<2, Reach>::stencilSize()> ranges;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        const int n = cl.neighbourRanges(cl.cellOf(i), ranges);
        for (int r = 0; r < n; ++r)
            for (std::size_t k = ranges[r].first; k < ranges[r].second; ++k)
            {
                const std::size_t j = cl.sortedIndex()[k];
                if (i != j && d.separation(x[i], x[j]).norm() < cut)
                    if (!s.insert({i, j}).second) ++dup;
            }
    }
    return s;
}

std::vector<Vec<2>> randomCloud(std::size_t n, const Domain<2>& d, unsigned seed)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> ux(d.lower[0], d.upper[0]), uy(d.lower[1], d.upper[1]);
    std::vector<Vec<2>> x(n);
    for (auto& p : x) p = Vec<2>(ux(gen), uy(gen));
    return x;
}
} // namespace

BOOST_AUTO_TEST_CASE(matchesBruteForceWithoutPeriodicity)
{
    Domain<2> d;
    d.upper = Vec<2>(1.0, 0.6);
    const auto x = randomCloud(800, d, 1);
    std::size_t dup = 0;
    const auto cells = fromCells(x, d, 0.07, dup);
    BOOST_TEST(dup == 0u);
    BOOST_TEST((cells == bruteForce(x, d, 0.07)));
    BOOST_TEST(cells.size() > 1000u);  // the test is not vacuous
}

BOOST_AUTO_TEST_CASE(matchesBruteForceWithPeriodicX)
{
    Domain<2> d;
    d.lower = Vec<2>(-0.2, 0.0);
    d.upper = Vec<2>(0.8, 0.5);
    d.periodic = {true, false};
    const auto x = randomCloud(700, d, 2);
    std::size_t dup = 0;
    const auto cells = fromCells(x, d, 0.09, dup);
    BOOST_TEST(dup == 0u);
    BOOST_TEST((cells == bruteForce(x, d, 0.09)));
    // Pairs across the periodic seam exist and were found.
    bool seam = false;
    for (const auto& [i, j] : cells) seam |= std::abs(x[i][0] - x[j][0]) > 0.5;
    BOOST_TEST(seam);
}

BOOST_AUTO_TEST_CASE(periodicAxisWithTwoCellsCountsEachNeighbourOnce)
{
    Domain<2> d;
    d.upper = Vec<2>(0.25, 1.0);
    d.periodic = {true, true};
    const auto x = randomCloud(300, d, 3);
    std::size_t dup = 0;
    const auto cells = fromCells(x, d, 0.1, dup);  // 2 cells along x, 10 along y
    BOOST_TEST(dup == 0u);
    BOOST_TEST((cells == bruteForce(x, d, 0.1)));
}

BOOST_AUTO_TEST_CASE(countingSortKeepsEveryParticleOnce)
{
    Domain<2> d;
    d.upper = Vec<2>(1.0, 1.0);
    const auto x = randomCloud(1000, d, 4);
    CellList<2> cl;
    cl.build(x, x.size(), d, 0.05);
    std::vector<int> seen(x.size(), 0);
    for (std::size_t c = 0; c < cl.cellCount(); ++c)
        for (std::size_t k = cl.cellStart(c); k < cl.cellStart(c + 1); ++k)
        {
            ++seen[cl.sortedIndex()[k]];
            BOOST_TEST(cl.cellOf(cl.sortedIndex()[k]) == c);
        }
    for (int s : seen) BOOST_TEST(s == 1);
}

BOOST_AUTO_TEST_CASE(nonFinitePositionIsAnError)
{
    Domain<2> d;
    d.upper = Vec<2>(1.0, 1.0);
    std::vector<Vec<2>> x{Vec<2>(0.1, 0.1), Vec<2>(0.2, std::nan(""))};
    CellList<2> cl;
    BOOST_CHECK_THROW(cl.build(x, x.size(), d, 0.1), sph::FatalError);
}

// Reach 1 and 2, every kind of axis: non-periodic, periodic with room (the stencil wraps at
// the seam: two ranges a row), periodic narrower than the stencil (duplicates removed).
BOOST_AUTO_TEST_CASE(neighbourRangesMatchBruteForce)
{
    struct Case { Vec<2> hi; std::array<bool, 2> periodic; double cut; };
    const Case cases[] = {{Vec<2>(1.0, 0.6), {false, false}, 0.07},
                          {Vec<2>(1.0, 0.5), {true, false}, 0.09},
                          {Vec<2>(0.8, 0.7), {true, true}, 0.08},
                          {Vec<2>(0.25, 1.0), {true, true}, 0.1},   // 2 (reach 1) / 5 cells along x
                          {Vec<2>(0.18, 0.5), {true, false}, 0.1}}; // 1 / 3 cells along x
    unsigned seed = 10;
    for (const auto& c : cases)
    {
        Domain<2> d;
        d.upper = c.hi;
        d.periodic = c.periodic;
        const auto x = randomCloud(600, d, seed++);
        const auto exact = bruteForce(x, d, c.cut);
        std::size_t dup1 = 0, dup2 = 0;
        BOOST_TEST((fromRanges<1>(x, d, c.cut, dup1) == exact));
        BOOST_TEST((fromRanges<2>(x, d, c.cut, dup2) == exact));
        BOOST_TEST(dup1 == 0u);
        BOOST_TEST(dup2 == 0u);
        BOOST_TEST(exact.size() > 100u);
    }
}

// sumWithin adds exactly the neighbours forEachWithin visits, in the same order (the scenes'
// rates are sums made this way): the sum of j * |r_ij| over each particle's neighbours,
// compared bit for bit, with a periodic axis.
BOOST_AUTO_TEST_CASE(sumWithinAddsTheNeighboursOfForEachWithinInOrder)
{
    Domain<2> d;
    d.upper = Vec<2>(1.0, 0.6);
    d.periodic = {true, false};
    const auto x = randomCloud(500, d, 7);
    const double cut = 0.08;
    CellList<2, 2> cl;
    cl.build(x, x.size(), d, cut);
    std::vector<double> visited(x.size()), summed(x.size(), -1.0);
    std::size_t withNeighbours = 0;
    forEachNeighbourhood(cl, x.size(), [&](std::size_t i, const auto& near) {
        near.forEachWithin(x.data(), d, x[i], cut * cut,
                           [&](std::size_t j, const Vec<2>&, double r2) {
                               visited[i] += double(j) * std::sqrt(r2);
                           });
        summed[i] = near.sumWithin(x.data(), d, x[i], cut * cut, 0.0,
                                   [](double& s, std::size_t j, const Vec<2>&, double r2) {
                                       s += double(j) * std::sqrt(r2);
                                   });
        if (summed[i] > 0) ++withNeighbours;
    }, /*parallel=*/false);
    BOOST_TEST(withNeighbours > 400u);
    for (std::size_t i = 0; i < x.size(); ++i) BOOST_TEST(summed[i] == visited[i]);
}
