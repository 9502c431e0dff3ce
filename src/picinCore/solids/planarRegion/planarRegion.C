/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "planarRegion.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- Points closer to the boundary than this fraction of the region's size
//  count as on it: round-off of the same vertices read from a polygon or
//  an STL (1e-16 relative) stays far below, a cell (1e-3 relative at
//  least) far above
static const scalar onBoundaryTol = 1e-10;

} // End namespace Foam


Foam::scalar Foam::planarRegion::signedArea(const UList<vector2D>& P)
{
    scalar a = 0;
    const label n = P.size();
    for (label i = 0; i < n; ++i)
    {
        const vector2D& p = P[i];
        const vector2D& q = P[(i + 1) % n];
        a += p.x()*q.y() - q.x()*p.y();
    }
    return 0.5*a;
}


namespace Foam
{


//- Sutherland-Hodgman: keep the part of in on the side s*(x_c - v) >= 0
static void clipHalfPlane
(
    const DynamicList<vector2D>& in,
    DynamicList<vector2D>& out,
    const label c,
    const scalar v,
    const scalar s
)
{
    out.clear();
    const label n = in.size();
    if (!n) return;
    vector2D p = in[n - 1];
    bool pIn = s*(p[c] - v) >= 0;
    for (label i = 0; i < n; ++i)
    {
        const vector2D& q = in[i];
        const bool qIn = s*(q[c] - v) >= 0;
        if (qIn != pIn)
        {
            const scalar t = (v - p[c])/(q[c] - p[c]);
            out.append(p + t*(q - p));
        }
        if (qIn) out.append(q);
        p = q;
        pIn = qIn;
    }
}


static scalar isLeft(const vector2D& a, const vector2D& b, const vector2D& p)
{
    return (b.x() - a.x())*(p.y() - a.y()) - (p.x() - a.x())*(b.y() - a.y());
}


//- Do segments ab and cd cross at a point interior to both?
static bool properCross
(
    const vector2D& a,
    const vector2D& b,
    const vector2D& c,
    const vector2D& d
)
{
    const scalar d1 = isLeft(c, d, a), d2 = isLeft(c, d, b);
    const scalar d3 = isLeft(a, b, c), d4 = isLeft(a, b, d);
    return
        ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0))
     && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::planarRegion::calcBounds()
{
    lo_ = vector2D(GREAT, GREAT);
    hi_ = vector2D(-GREAT, -GREAT);
    for (const List<vector2D>& L : loops_)
    {
        for (const vector2D& p : L)
        {
            lo_ = min(lo_, p);
            hi_ = max(hi_, p);
        }
    }
    onTol_ = onBoundaryTol*max(cmptMax(hi_ - lo_), VSMALL);
}


Foam::label Foam::planarRegion::winding(const vector2D& p) const
{
    label wn = 0;
    for (const List<vector2D>& L : loops_)
    {
        const label n = L.size();
        for (label i = 0; i < n; ++i)
        {
            const vector2D& a = L[i];
            const vector2D& b = L[(i + 1) % n];
            if (a.y() <= p.y())
            {
                if (b.y() > p.y() && isLeft(a, b, p) > 0) ++wn;
            }
            else if (b.y() <= p.y() && isLeft(a, b, p) < 0)
            {
                --wn;
            }
        }
    }
    return wn;
}


Foam::scalar Foam::planarRegion::nearest
(
    const vector2D& p,
    vector2D& q,
    vector2D& t
) const
{
    scalar d2Min = GREAT;
    for (const List<vector2D>& L : loops_)
    {
        const label n = L.size();
        for (label i = 0; i < n; ++i)
        {
            const vector2D& a = L[i];
            const vector2D e(L[(i + 1) % n] - a);
            const scalar ee = magSqr(e);
            const scalar s =
                ee > 0 ? min(max(((p - a) & e)/ee, scalar(0)), scalar(1)) : 0;
            const vector2D c(a + s*e);
            const scalar d2 = magSqr(p - c);
            if (d2 < d2Min)
            {
                d2Min = d2;
                q = c;
                t = ee > 0 ? e/Foam::sqrt(ee) : vector2D(1, 0);
            }
        }
    }
    return Foam::sqrt(d2Min);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::planarRegion::planarRegion()
:
    loops_(),
    lo_(Zero),
    hi_(Zero),
    onTol_(0)
{}


Foam::planarRegion::planarRegion(const List<List<vector2D>>& loops)
:
    loops_(loops)
{
    scalar total = 0;
    for (const List<vector2D>& L : loops_) total += signedArea(L);
    if (total < 0)
    {
        for (List<vector2D>& L : loops_)
        {
            List<vector2D> r(L.size());
            forAll(L, i) r[i] = L[L.size() - 1 - i];
            L.transfer(r);
        }
    }
    calcBounds();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::planarRegion::area() const
{
    scalar a = 0;
    for (const List<vector2D>& L : loops_) a += signedArea(L);
    return a;
}


Foam::scalar Foam::planarRegion::area
(
    const vector2D& lo,
    const vector2D& hi
) const
{
    if
    (
        hi.x() <= lo_.x() || lo.x() >= hi_.x()
     || hi.y() <= lo_.y() || lo.y() >= hi_.y()
    )
    {
        return 0;
    }

    scalar a = 0;
    for (const List<vector2D>& L : loops_)
    {
        clipA_.clear();
        clipA_.append(L);
        clipHalfPlane(clipA_, clipB_, 0, lo.x(), 1);
        clipHalfPlane(clipB_, clipA_, 0, hi.x(), -1);
        clipHalfPlane(clipA_, clipB_, 1, lo.y(), 1);
        clipHalfPlane(clipB_, clipA_, 1, hi.y(), -1);
        a += signedArea(clipA_);
    }
    // Round-off can leave a covered rectangle a hair above its own area
    return min(max(a, scalar(0)), (hi.x() - lo.x())*(hi.y() - lo.y()));
}


Foam::scalar Foam::planarRegion::length
(
    const label c,
    const scalar a,
    const scalar b,
    const scalar s
) const
{
    const label o = 1 - c;
    if
    (
        b <= lo_[c] || a >= hi_[c]
     || s < lo_[o] - onTol_ || s > hi_[o] + onTol_
    )
    {
        return 0;
    }

    cuts_.clear();
    cuts_.append(a);
    for (const List<vector2D>& L : loops_)
    {
        const label n = L.size();
        for (label i = 0; i < n; ++i)
        {
            const vector2D& p = L[i];
            const vector2D& q = L[(i + 1) % n];
            if ((p[o] > s) != (q[o] > s))
            {
                const scalar t = p[c] + (s - p[o])*(q[c] - p[c])/(q[o] - p[o]);
                if (t > a && t < b) cuts_.append(t);
            }
        }
    }
    cuts_.append(b);
    std::sort(cuts_.begin() + 1, cuts_.end() - 1);

    scalar len = 0;
    vector2D m;
    m[o] = s;
    for (label i = 0; i + 1 < cuts_.size(); ++i)
    {
        const scalar d = cuts_[i + 1] - cuts_[i];
        if (d <= 0) continue;
        m[c] = 0.5*(cuts_[i] + cuts_[i + 1]);
        if (inside(m)) len += d;
    }
    return len;
}


bool Foam::planarRegion::inside(const vector2D& p) const
{
    if
    (
        p.x() < lo_.x() - onTol_ || p.x() > hi_.x() + onTol_
     || p.y() < lo_.y() - onTol_ || p.y() > hi_.y() + onTol_
    )
    {
        return false;
    }
    if (winding(p) > 0)
    {
        return true;
    }
    vector2D q, t;
    return nearest(p, q, t) <= onTol_;
}


Foam::scalar Foam::planarRegion::distance
(
    const vector2D& p,
    vector2D& n
) const
{
    vector2D q, t;
    const scalar d = nearest(p, q, t);
    const bool in = winding(p) > 0;
    if (d > onTol_)
    {
        n = (in ? -1.0 : 1.0)*(p - q)/d;
    }
    else
    {
        // On an edge: the outward normal of a counter-clockwise edge
        n = vector2D(t.y(), -t.x());
    }
    return in ? -d : d;
}


bool Foam::planarRegion::selfIntersects(label& loopi, label& edgei) const
{
    // All edges in one list: (loop, index)
    DynamicList<labelPair> edges;
    forAll(loops_, li)
    {
        forAll(loops_[li], i) edges.append(labelPair(li, i));
    }
    auto pt = [&](const labelPair& e, const label k) -> const vector2D&
    {
        const List<vector2D>& L = loops_[e.first()];
        return L[(e.second() + k) % L.size()];
    };
    forAll(edges, i)
    {
        for (label j = i + 1; j < edges.size(); ++j)
        {
            if
            (
                properCross
                (
                    pt(edges[i], 0), pt(edges[i], 1),
                    pt(edges[j], 0), pt(edges[j], 1)
                )
            )
            {
                loopi = edges[i].first();
                edgei = edges[i].second();
                return true;
            }
        }
    }
    return false;
}


void Foam::planarRegion::translate(const vector2D& d)
{
    for (List<vector2D>& L : loops_)
    {
        for (vector2D& p : L) p += d;
    }
    calcBounds();
}


// ************************************************************************* //
