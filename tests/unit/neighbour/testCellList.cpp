// Cell list and pair loop against brute force, in 2D and 3D: every pair closer than the cut-off
// is found exactly once, with and without periodic axes, also when a periodic axis holds fewer
// cells than the stencil is wide; rows of cells as ranges; one summation order.
#define BOOST_TEST_MODULE testCellList
#include <boost/test/unit_test.hpp>

#include "sph/neighbour/CellList.hpp"
#include "sph/neighbour/PairLoop.hpp"

#include <omp.h>

#include <cmath>
#include <random>
#include <set>

using namespace sph;

namespace
{
using PairSet = std::set<std::pair<std::size_t, std::size_t>>;

template <int Dim>
PairSet bruteForce(const std::vector<Vec<Dim>>& x, const Domain<Dim>& d, double cut)
{
    PairSet s;
    for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = 0; j < x.size(); ++j)
            if (i != j && d.separation(x[i], x[j]).norm() < cut) s.insert({i, j});
    return s;
}

// The one pair loop (neighbour/PairLoop.hpp) over cells of support / Reach, serially; 'dup'
// counts pairs met twice.
template <int Dim, int Reach = 1>
PairSet fromCells(const std::vector<Vec<Dim>>& x, const Domain<Dim>& d, double cut,
                  std::size_t& dup)
{
    CellList<Dim, Reach> cl;
    cl.build(x, x.size(), d, cut);
    PairSet s;
    dup = 0;
    forEachNeighbourhood(cl, x.size(), [&](std::size_t i, const auto& near) {
        near.forEachWithin(x.data(), d, x[i], cut * cut,
                           [&](std::size_t j, const Vec<Dim>&, double) {
                               if (!s.insert({i, j}).second) ++dup;
                           });
    }, /*parallel=*/false);
    return s;
}

// The same through CellList<Dim, Reach>::neighbourRanges directly (rows of cells merged into
// ranges of the sorted index, the scenes' loop).
template <int Reach, int Dim>
PairSet fromRanges(const std::vector<Vec<Dim>>& x, const Domain<Dim>& d, double cut,
                   std::size_t& dup)
{
    CellList<Dim, Reach> cl;
    cl.build(x, x.size(), d, cut);
    PairSet s;
    dup = 0;
    std::array<std::pair<std::size_t, std::size_t>, CellList<Dim, Reach>::stencilSize()> ranges;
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

template <int Dim>
std::vector<Vec<Dim>> randomCloud(std::size_t n, const Domain<Dim>& d, unsigned seed)
{
    std::mt19937 gen(seed);
    std::vector<Vec<Dim>> x(n);
    for (auto& p : x)
        for (int a = 0; a < Dim; ++a)
            p[a] = std::uniform_real_distribution<double>(d.lower[a], d.upper[a])(gen);
    return x;
}

template <int Dim>
struct BoxCase
{
    Vec<Dim> hi;
    std::array<bool, Dim> periodic;
    double cut;
};

// Each box (from the origin to 'hi'), 'n' random points: the pairs through neighbourRanges
// and through the pair loop, Reach 1 and 2, are the brute-force pairs, each found once.
template <int Dim, std::size_t N>
void checkAgainstBruteForce(const BoxCase<Dim> (&cases)[N], std::size_t n, unsigned seed,
                            std::size_t minPairs)
{
    for (const auto& c : cases)
    {
        Domain<Dim> d;
        d.upper = c.hi;
        d.periodic = c.periodic;
        const auto x = randomCloud(n, d, seed++);
        const auto exact = bruteForce(x, d, c.cut);
        std::size_t dup[4] = {};
        BOOST_TEST((fromRanges<1>(x, d, c.cut, dup[0]) == exact));
        BOOST_TEST((fromRanges<2>(x, d, c.cut, dup[1]) == exact));
        BOOST_TEST((fromCells<Dim, 1>(x, d, c.cut, dup[2]) == exact));
        BOOST_TEST((fromCells<Dim, 2>(x, d, c.cut, dup[3]) == exact));
        for (std::size_t k : dup) BOOST_TEST(k == 0u);
        BOOST_TEST(exact.size() > minPairs);  // the test is not vacuous
    }
}

// The order is fixed by the cell list alone: a sum over each particle's neighbours (of j |r_ij|
// and the last component of r_ij) is the same bit for bit through forEachWithin and sumWithin,
// serially and on two threads (the scenes' rates are sums made this way).
template <int Dim>
void checkOneSummationOrder(const Domain<Dim>& d, std::size_t n, double cut, unsigned seed)
{
    const auto x = randomCloud(n, d, seed);
    CellList<Dim, 2> cl;
    cl.build(x, x.size(), d, cut);
    const auto part = [](std::size_t j, const Vec<Dim>& rij, double r2) {
        return double(j) * std::sqrt(r2) + rij[Dim - 1];
    };
    auto sums = [&](bool parallel) {
        std::vector<double> s(x.size(), -1.0);
        forEachNeighbourhood(cl, x.size(), [&](std::size_t i, const auto& near) {
            s[i] = near.sumWithin(x.data(), d, x[i], cut * cut, 0.0,
                                  [&](double& acc, std::size_t j, const Vec<Dim>& rij, double r2) {
                                      acc += part(j, rij, r2);
                                  });
        }, parallel);
        return s;
    };
    std::vector<double> visited(x.size(), 0.0);
    std::size_t withNeighbours = 0;
    forEachNeighbourhood(cl, x.size(), [&](std::size_t i, const auto& near) {
        near.forEachWithin(x.data(), d, x[i], cut * cut,
                           [&](std::size_t j, const Vec<Dim>& rij, double r2) {
                               visited[i] += part(j, rij, r2);
                           });
        withNeighbours += visited[i] != 0.0;
    }, /*parallel=*/false);
    const int saved = omp_get_max_threads();
    const auto serial = sums(false);
    omp_set_num_threads(2);
    const auto parallel = sums(true);
    omp_set_num_threads(saved);
    BOOST_TEST(withNeighbours > 8 * n / 10);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        BOOST_TEST(serial[i] == visited[i]);
        BOOST_TEST(parallel[i] == serial[i]);
    }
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
    const BoxCase<2> cases[] = {{Vec<2>(1.0, 0.6), {false, false}, 0.07},
                                {Vec<2>(1.0, 0.5), {true, false}, 0.09},
                                {Vec<2>(0.8, 0.7), {true, true}, 0.08},
                                {Vec<2>(0.25, 1.0), {true, true}, 0.1},   // 2 (reach 1) / 5 on x
                                {Vec<2>(0.18, 0.5), {true, false}, 0.1}}; // 1 / 3 cells on x
    checkAgainstBruteForce(cases, 600, 10, 100);
}

// The same in 3D.
BOOST_AUTO_TEST_CASE(neighbourRangesMatchBruteForceIn3D)
{
    const BoxCase<3> cases[] = {{Vec<3>(1.0, 0.6, 0.5), {false, false, false}, 0.12},
                                {Vec<3>(1.0, 0.5, 0.5), {true, false, false}, 0.12},
                                {Vec<3>(0.6, 0.7, 0.8), {true, true, true}, 0.13},
                                {Vec<3>(0.7, 0.5, 0.25), {false, true, true}, 0.1},  // 2 / 5 on z
                                {Vec<3>(0.18, 0.5, 0.6), {true, false, true}, 0.1}}; // 1 / 3 on x
    checkAgainstBruteForce(cases, 900, 20, 500);
}

// In 3D an interior cell's stencil is (2 Reach + 1)^2 rows along axis 0, each one range of the
// sorted index, and the ranges hold exactly the particles of the (2 Reach + 1)^3 cells.
BOOST_AUTO_TEST_CASE(neighbourRangesAreRowsOfCellsIn3D)
{
    Domain<3> d;
    d.upper = Vec<3>(1.0, 1.0, 1.0);
    const auto x = randomCloud(4000, d, 5);
    CellList<3, 2> cl;
    cl.build(x, x.size(), d, 0.2);  // cells of 0.1
    BOOST_TEST(cl.cellsPerAxis()[2] >= 10);  // floor(span / 0.1) + 1 along a bounded axis
    const std::size_t centre = cl.cellIndex(Vec<3>(0.55, 0.55, 0.55));
    std::array<std::pair<std::size_t, std::size_t>, CellList<3, 2>::stencilSize()> ranges;
    const int n = cl.neighbourRanges(centre, ranges);
    BOOST_TEST(n == 25);
    std::size_t inRanges = 0, inCells = 0;
    for (int r = 0; r < n; ++r) inRanges += ranges[r].second - ranges[r].first;
    cl.forEachNeighbourCell(centre, [&](std::size_t c) {
        inCells += cl.cellStart(c + 1) - cl.cellStart(c);
    });
    BOOST_TEST(inRanges == inCells);
    BOOST_TEST(inCells > 300u);
}

BOOST_AUTO_TEST_CASE(sumWithinAddsTheNeighboursOfForEachWithinInOrder)
{
    Domain<2> d;
    d.upper = Vec<2>(1.0, 0.6);
    d.periodic = {true, false};
    checkOneSummationOrder(d, 500, 0.08, 7);
}

BOOST_AUTO_TEST_CASE(oneSummationOrderIn3D)
{
    Domain<3> d;
    d.upper = Vec<3>(0.8, 0.6, 0.5);
    d.periodic = {true, false, true};
    checkOneSummationOrder(d, 1500, 0.11, 9);
}
