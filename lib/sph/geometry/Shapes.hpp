// Shapes of a geometryDict: primitives (box, cylinder, sphere; in 2D rectangle, circle, annulus,
// polygon),
// the booleans union and subtract, and closed STL surfaces (StlSurface.hpp). Each shape is asked
// two things at a lattice point:
//   signedDistance(x)  < 0 inside, > 0 outside, 0 on the surface. Exact for the primitives and
//                      STL surfaces; for the booleans min / max of the parts' (the sign is exact,
//                      the magnitude a bound: Quilez's distance-function algebra);
//   wetDistance(x)     the distance from the surface the fluid wets, which a wall region's
//                      boundary-particle layers are counted from: the whole surface of a
//                      primitive, the surfaces of the subtracted parts of a subtract (the first
//                      part is the wall's outside, e.g. the outer box of a tank), for a union the
//                      parts' wet surfaces where they are not buried inside another part.
// and its bounding box, which limits the lattice a region is filled on.
#pragma once

#include "sph/core/Types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace sph::geometry
{

template <int Dim>
struct Bounds
{
    Vec<Dim> lo, hi;
};

template <int Dim>
class Shape
{
public:
    virtual ~Shape() = default;
    virtual Real signedDistance(const Vec<Dim>& x) const = 0;
    virtual Real wetDistance(const Vec<Dim>& x) const { return std::abs(signedDistance(x)); }
    virtual Bounds<Dim> bounds() const = 0;
};

template <int Dim>
using ShapePtr = std::unique_ptr<Shape<Dim>>;

// Axis-aligned box (3D 'box', 2D 'rectangle'), min < max in every direction.
template <int Dim>
class BoxShape : public Shape<Dim>
{
public:
    BoxShape(const Vec<Dim>& lo, const Vec<Dim>& hi) : lo_(lo), hi_(hi) {}
    Real signedDistance(const Vec<Dim>& x) const override
    {
        const Vec<Dim> q = (x - 0.5 * (lo_ + hi_)).cwiseAbs() - 0.5 * (hi_ - lo_);
        return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    Bounds<Dim> bounds() const override { return {lo_, hi_}; }

private:
    Vec<Dim> lo_, hi_;
};

// Sphere (3D) or circle (2D).
template <int Dim>
class BallShape : public Shape<Dim>
{
public:
    BallShape(const Vec<Dim>& centre, Real radius) : c_(centre), r_(radius) {}
    Real signedDistance(const Vec<Dim>& x) const override { return (x - c_).norm() - r_; }
    Bounds<Dim> bounds() const override
    {
        return {c_ - Vec<Dim>::Constant(r_), c_ + Vec<Dim>::Constant(r_)};
    }

private:
    Vec<Dim> c_;
    Real r_;
};

// Annulus (2D): the ring between two concentric circles, innerRadius < outerRadius.
class AnnulusShape : public Shape<2>
{
public:
    AnnulusShape(const Vec<2>& centre, Real inner, Real outer)
        : c_(centre), inner_(inner), outer_(outer)
    {
    }
    Real signedDistance(const Vec<2>& x) const override
    {
        const Real r = (x - c_).norm();
        return std::max(r - outer_, inner_ - r);
    }
    Bounds<2> bounds() const override
    {
        return {c_ - Vec<2>::Constant(outer_), c_ + Vec<2>::Constant(outer_)};
    }

private:
    Vec<2> c_;
    Real inner_, outer_;
};

// Capped cylinder from point1 to point2 (3D).
class CylinderShape : public Shape<3>
{
public:
    CylinderShape(const Vec<3>& p1, const Vec<3>& p2, Real radius)
        : p1_(p1), p2_(p2), axis_((p2 - p1).normalized()), length_((p2 - p1).norm()), r_(radius)
    {
    }
    Real signedDistance(const Vec<3>& x) const override
    {
        const Real t = (x - p1_).dot(axis_);
        const Real radial = (x - p1_ - t * axis_).norm() - r_;
        const Real axial = std::max(-t, t - length_);
        const Vec<2> q(radial, axial);
        return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    Bounds<3> bounds() const override
    {
        // Each end disc reaches r sqrt(1 - a_k^2) along axis k.
        const Vec<3> reach = r_ * (Vec<3>::Ones() - axis_.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
        return {p1_.cwiseMin(p2_) - reach, p1_.cwiseMax(p2_) + reach};
    }

private:
    Vec<3> p1_, p2_, axis_;
    Real length_, r_;
};

// Simple polygon (2D), either orientation; inside by the winding number of its edges.
class PolygonShape : public Shape<2>
{
public:
    explicit PolygonShape(std::vector<Vec<2>> points) : p_(std::move(points)) {}
    Real signedDistance(const Vec<2>& x) const override
    {
        Real d2 = std::numeric_limits<Real>::max();
        int winding = 0;
        for (std::size_t k = 0; k < p_.size(); ++k)
        {
            const Vec<2>& a = p_[k];
            const Vec<2>& b = p_[(k + 1) % p_.size()];
            const Vec<2> e = b - a, w = x - a;
            const Real t = std::clamp(w.dot(e) / e.squaredNorm(), 0.0, 1.0);
            d2 = std::min(d2, (w - t * e).squaredNorm());
            const Real side = e[0] * w[1] - e[1] * w[0];  // > 0: x left of a->b
            if (a[1] <= x[1] && b[1] > x[1] && side > 0) ++winding;
            if (a[1] > x[1] && b[1] <= x[1] && side < 0) --winding;
        }
        return winding != 0 ? -std::sqrt(d2) : std::sqrt(d2);
    }
    Bounds<2> bounds() const override
    {
        Bounds<2> b{p_[0], p_[0]};
        for (const auto& q : p_)
        {
            b.lo = b.lo.cwiseMin(q);
            b.hi = b.hi.cwiseMax(q);
        }
        return b;
    }

private:
    std::vector<Vec<2>> p_;
};

// union: inside any part.
template <int Dim>
class UnionShape : public Shape<Dim>
{
public:
    explicit UnionShape(std::vector<ShapePtr<Dim>> parts) : parts_(std::move(parts)) {}
    Real signedDistance(const Vec<Dim>& x) const override
    {
        Real d = std::numeric_limits<Real>::max();
        for (const auto& s : parts_) d = std::min(d, s->signedDistance(x));
        return d;
    }
    // A part's wet surface counts only where no other part covers it: buried by -d of another
    // part, its distance is at least that depth.
    Real wetDistance(const Vec<Dim>& x) const override
    {
        Real best = std::numeric_limits<Real>::max();
        for (std::size_t k = 0; k < parts_.size(); ++k)
        {
            Real d = parts_[k]->wetDistance(x);
            for (std::size_t o = 0; o < parts_.size(); ++o)
                if (o != k) d = std::max(d, -parts_[o]->signedDistance(x));
            best = std::min(best, d);
        }
        return best;
    }
    Bounds<Dim> bounds() const override
    {
        Bounds<Dim> b = parts_[0]->bounds();
        for (const auto& s : parts_)
        {
            b.lo = b.lo.cwiseMin(s->bounds().lo);
            b.hi = b.hi.cwiseMax(s->bounds().hi);
        }
        return b;
    }

private:
    std::vector<ShapePtr<Dim>> parts_;
};

// subtract: inside the first part and outside every other.
template <int Dim>
class SubtractShape : public Shape<Dim>
{
public:
    SubtractShape(ShapePtr<Dim> base, std::vector<ShapePtr<Dim>> removed)
        : base_(std::move(base)), removed_(std::move(removed))
    {
    }
    Real signedDistance(const Vec<Dim>& x) const override
    {
        Real d = base_->signedDistance(x);
        for (const auto& s : removed_) d = std::max(d, -s->signedDistance(x));
        return d;
    }
    Real wetDistance(const Vec<Dim>& x) const override
    {
        Real d = std::numeric_limits<Real>::max();
        for (const auto& s : removed_) d = std::min(d, s->wetDistance(x));
        return d;
    }
    Bounds<Dim> bounds() const override { return base_->bounds(); }

private:
    ShapePtr<Dim> base_;
    std::vector<ShapePtr<Dim>> removed_;
};

} // namespace sph::geometry
