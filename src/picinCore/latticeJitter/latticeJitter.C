/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "latticeJitter.H"
#include "transform.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// A particle half a sub-cell from the vertex on its diagonal reaches the
// cell face turned by 45 degrees
const Foam::scalar Foam::latticeJitter::maxAngle =
    0.25*Foam::constant::mathematical::pi;

// Of the order of the rotation's displacement at the same jitter
const Foam::scalar Foam::latticeJitter::maxStretch = 0.5;

// 2^-8 of the amplitude: a group that needs more is an exception, left be
const Foam::label Foam::latticeJitter::maxHalvings = 8;

// Lattice coordinates this close to a cell's centre line lie on it (odd
// rows per cell): the kernel has its kink there, such a particle stays
static const Foam::scalar centreLineTol = 1e-9;

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::latticeJitter::vertexIndex(const labelVector& v) const
{
    return v.x() + nVertices_.x()*(v.y() + nVertices_.y()*v.z());
}


bool Foam::latticeJitter::complete
(
    const labelVector& v,
    const List<bool>& full
) const
{
    for (label corner = 0; corner < 8; ++corner)
    {
        labelVector c(v);
        bool skip = false;
        for (direction d = 0; d < 3; ++d)
        {
            if (!(corner & (1 << d))) continue;
            if (!grid_.solved(d))
            {
                skip = true;
                break;
            }
            --c[d];
        }
        if (skip) continue;
        if (!grid_.inBox(c) || !full[grid_.index(c)]) return false;
    }
    return true;
}


Foam::List<Foam::vector> Foam::latticeJitter::groupPoints() const
{
    // Per direction the lattice's offsets from the nearer face of the cell,
    // off the centre line: +-(k + 1/2)/m
    DynamicList<scalar> offsets;
    for (label k = 0; k < m_; ++k)
    {
        const scalar s = (k + 0.5)/m_;
        if (mag(s - 0.5) < centreLineTol) continue;
        offsets.append(s < 0.5 ? s : s - 1);
    }
    const label n = offsets.size();
    const label nx = grid_.solved(0) ? n : 1;
    const label ny = grid_.solved(1) ? n : 1;
    const label nz = grid_.solved(2) ? n : 1;

    List<vector> points(nx*ny*nz);
    label i = 0;
    for (label a = 0; a < nx; ++a)
    {
        for (label b = 0; b < ny; ++b)
        {
            for (label c = 0; c < nz; ++c)
            {
                points[i++] = vector
                (
                    grid_.solved(0) ? offsets[a] : 0,
                    grid_.solved(1) ? offsets[b] : 0,
                    grid_.solved(2) ? offsets[c] : 0
                );
            }
        }
    }
    return points;
}


Foam::tensor Foam::latticeJitter::randomMap
(
    Random& rnd,
    const List<vector>& points
) const
{
    vector axis(Zero);
    if (grid_.nDim() == 3)
    {
        do
        {
            for (direction d = 0; d < 3; ++d)
            {
                axis[d] = 2*rnd.sample01<scalar>() - 1;
            }
        } while (magSqr(axis) > 1 || magSqr(axis) < SMALL);
        axis /= mag(axis);
    }
    else
    {
        axis[grid_.emptyDir()] = 1;
    }
    const scalar turn = 2*rnd.sample01<scalar>() - 1;
    vector stretch(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        if (grid_.solved(d)) stretch[d] = 2*rnd.sample01<scalar>() - 1;
    }

    // The bound of a particle jittered on its own, per axis
    const scalar bound = 0.5*jitter_/m_;
    scalar f = jitter_;
    for (label i = 0; i <= maxHalvings; ++i, f *= 0.5)
    {
        tensor D(tensor::I);
        D.xx() += f*maxStretch*stretch.x();
        D.yy() += f*maxStretch*stretch.y();
        D.zz() += f*maxStretch*stretch.z();
        const tensor L(D & Ra(axis, f*maxAngle*turn));

        bool within = true;
        forAll(points, pi)
        {
            const vector shift(cmptMag((L & points[pi]) - points[pi]));
            if (cmptMax(shift) > bound)
            {
                within = false;
                break;
            }
        }
        if (within) return L;
    }
    return tensor::I;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::latticeJitter::latticeJitter
(
    const uniformGrid& grid,
    const label rowsPerCell,
    const scalar jitter,
    const List<bool>& full,
    Random& rnd
)
:
    grid_(grid),
    m_(rowsPerCell),
    jitter_(jitter),
    nVertices_
    (
        grid.n().x() + (grid.solved(0) ? 1 : 0),
        grid.n().y() + (grid.solved(1) ? 1 : 0),
        grid.n().z() + (grid.solved(2) ? 1 : 0)
    ),
    map_(cmptProduct(nVertices_), tensor::I),
    nMoved_(0)
{
    if (jitter_ <= 0) return;

    const List<vector> points(groupPoints());
    for (label k = 0; k < nVertices_.z(); ++k)
    {
        for (label j = 0; j < nVertices_.y(); ++j)
        {
            for (label i = 0; i < nVertices_.x(); ++i)
            {
                const labelVector v(i, j, k);
                if (!complete(v, full)) continue;
                const label vi = vertexIndex(v);
                map_[vi] = randomMap(rnd, points);
                if (map_[vi] != tensor::I) ++nMoved_;
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::point Foam::latticeJitter::position
(
    const labelVector& ijk,
    const point& s
) const
{
    // The vertex on the particle's side of the cell centre, and its offset
    // from it
    labelVector v(ijk);
    vector side(Zero);
    vector offset(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;
        if (mag(s[d] - 0.5) < centreLineTol) return s;
        side[d] = s[d] > 0.5 ? 1 : 0;
        v[d] += label(side[d]);
        offset[d] = s[d] - side[d];
    }
    const tensor& L = map_[vertexIndex(v)];
    if (L == tensor::I) return s;

    const vector moved(L & offset);
    point p(s);
    for (direction d = 0; d < 3; ++d)
    {
        if (grid_.solved(d)) p[d] = side[d] + moved[d];
    }
    return p;
}


// ************************************************************************* //
