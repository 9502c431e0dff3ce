/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "faceVelocity.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::faceVelocity::faceVelocity(const solidGeometry& solids)
:
    grid_(solids.grid()),
    solids_(solids)
{
    for (direction d = 0; d < 3; ++d)
    {
        const label n = grid_.solved(d) ? grid_.nFaceIndex(d) : 0;
        u_[d].setSize(n, 0);
        weight_[d].setSize(n, 0);
        valid_[d].setSize(n, false);
    }

    // Corners of the multilinear stencil in the solved directions
    DynamicList<labelVector> cs;
    for (label k = 0; k <= (grid_.solved(2) ? 1 : 0); ++k)
    {
        for (label j = 0; j <= (grid_.solved(1) ? 1 : 0); ++j)
        {
            for (label i = 0; i <= (grid_.solved(0) ? 1 : 0); ++i)
            {
                cs.append(labelVector(i, j, k));
            }
        }
    }
    corners_.transfer(cs);

    for (direction d = 0; d < 3; ++d)
    {
        if (grid_.solved(d))
        {
            stencil_[d] = gridStencil::faces(grid_, d);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::faceVelocity::clear()
{
    for (direction d = 0; d < 3; ++d)
    {
        u_[d] = 0;
        weight_[d] = 0;
        valid_[d] = false;
    }
}


void Foam::faceVelocity::normalise()
{
    for (direction d = 0; d < 3; ++d)
    {
        scalarField& ud = u_[d];
        const scalarField& wd = weight_[d];
        List<bool>& vd = valid_[d];
        forAll(ud, idx)
        {
            if (wd[idx] > VSMALL)
            {
                ud[idx] /= wd[idx];
                vd[idx] = true;
            }
            else
            {
                ud[idx] = 0;
                vd[idx] = false;
            }
        }
    }
}


bool Foam::faceVelocity::neighbourMean
(
    const direction d,
    const labelVector& nf,
    const label idx,
    const labelVector& c
)
{
    // The mean of the valid neighbours of face idx at (i,j,k) = c, same
    // direction (nf faces per direction), into the scratch weight_[d]
    const scalarField& ud = u_[d];
    const List<bool>& vd = valid_[d];
    const label stride[3] = {1, nf.x(), nf.x()*nf.y()};
    scalar sum = 0;
    label cnt = 0;
    for (direction e = 0; e < 3; ++e)
    {
        if (!grid_.solved(e)) continue;
        if (c[e] > 0 && vd[idx - stride[e]])
        {
            sum += ud[idx - stride[e]];
            ++cnt;
        }
        if (c[e] < nf[e] - 1 && vd[idx + stride[e]])
        {
            sum += ud[idx + stride[e]];
            ++cnt;
        }
    }
    if (cnt)
    {
        weight_[d][idx] = sum/cnt;
        return true;
    }
    return false;
}


Foam::label Foam::faceVelocity::firstFront(const direction d)
{
    // Every invalid face next to a valid one: a scan of the grid
    const List<bool>& vd = valid_[d];
    const labelVector nf(grid_.nFaces(d));
    label nFront = 0;
    labelVector c;
    label idx = 0;
    for (c.z() = 0; c.z() < nf.z(); ++c.z())
    {
        for (c.y() = 0; c.y() < nf.y(); ++c.y())
        {
            for (c.x() = 0; c.x() < nf.x(); ++c.x(), ++idx)
            {
                queued_[idx] = false;
                if (!vd[idx] && neighbourMean(d, nf, idx, c))
                {
                    front_[nFront++] = idx;
                }
            }
        }
    }
    return nFront;
}


Foam::label Foam::faceVelocity::nextFront(const direction d, const label nFront)
{
    // The invalid neighbours of the front (each once: queued_) that have
    // a valid neighbour now
    const List<bool>& vd = valid_[d];
    const labelVector nf(grid_.nFaces(d));
    const label stride[3] = {1, nf.x(), nf.x()*nf.y()};
    label nNext = 0;
    auto queue = [&](const label j)
    {
        if (!vd[j] && !queued_[j])
        {
            queued_[j] = true;
            next_[nNext++] = j;
        }
    };
    for (label fi = 0; fi < nFront; ++fi)
    {
        const label i = front_[fi];
        const labelVector ci(grid_.faceIJK(d, i));
        for (direction e = 0; e < 3; ++e)
        {
            if (!grid_.solved(e)) continue;
            if (ci[e] > 0) queue(i - stride[e]);
            if (ci[e] < nf[e] - 1) queue(i + stride[e]);
        }
    }

    label n = 0;
    for (label ni = 0; ni < nNext; ++ni)
    {
        const label j = next_[ni];
        queued_[j] = false;
        if (neighbourMean(d, nf, j, grid_.faceIJK(d, j)))
        {
            front_[n++] = j;
        }
    }
    return n;
}


void Foam::faceVelocity::extrapolate(const label nLayers)
{
    // Layer by layer, an invalid face next to valid ones takes the mean of
    // its valid neighbours (same direction). The first layer scans the
    // grid; later layers visit only the neighbours of the previous front.
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d) || nLayers < 1) continue;

        scalarField& ud = u_[d];
        List<bool>& vd = valid_[d];
        const scalarField& values = weight_[d];   // reused as scratch
        front_.setSize(ud.size());
        next_.setSize(ud.size());
        queued_.setSize(ud.size());

        label nFront = firstFront(d);
        for (label layer = 0; layer < nLayers && nFront; ++layer)
        {
            for (label fi = 0; fi < nFront; ++fi)
            {
                const label i = front_[fi];
                ud[i] = values[i];
                vd[i] = true;
            }
            if (layer == nLayers - 1) break;
            nFront = nextFront(d, nFront);
        }
    }
}


bool Foam::faceVelocity::submergedCell
(
    const List<bool>& liquid,
    const label c
) const
{
    if (!liquid[c])
    {
        return false;
    }
    const scalarField& cf = solids_.cellFraction();
    const labelVector n(grid_.n());
    const labelVector ijk(grid_.ijk(c));
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;
        const label s = grid_.cellStride(d);
        if (ijk[d] > 0 && !liquid[c - s] && cf[c - s] > 0)
        {
            return false;
        }
        if (ijk[d] < n[d] - 1 && !liquid[c + s] && cf[c + s] > 0)
        {
            return false;
        }
    }
    return true;
}


void Foam::faceVelocity::constrain(const List<bool>& liquid)
{
    // Closed faces carry the solid's velocity. Partly open faces between
    // liquid cells keep the fluid's: the projection's flux is
    // A u + (1 - A) uSolid, and blending the face velocity as well slowed
    // the fluid in cut cells (a standing wave 0.1 m deep over a cut-cell
    // bed ran as over 0.0957 m, its period 2.7% long, and lost half its
    // height in 10 periods). At a fixed solid within a cell of the
    // surface, where the level set of a cut cell is its neighbours', the
    // velocity is blended, u = A u + (1 - A) uSolid: with the fluid's
    // velocity the water at rest against a steep beach through the surface
    // was stirred to 0.038 m/s (0.015 m/s blending the faces that touch a
    // cell not liquid, 0.0024 m/s blending every partly open face, 0.0033
    // m/s as here). The faces a moving solid cuts keep the fluid's velocity
    // at any depth: blended near the surface (as at fixed solids), the
    // water around a light box rising in a tank (applications/test/bodies,
    // momentum) took 4.2 to 6.4 times the momentum that continuity allows
    // it, (rho V - M) times the box's velocity, against 1.07 times
    // unblended. Faces inside a fixed solid keep the fluid's velocity
    // extrapolated into them, so that the interpolation next to the solid
    // sees free slip as at the mesh's own walls
    const bool anyLiquid = liquid.size();
    for (direction d = 0; d < 3; ++d)
    {
        scalarField& ud = u_[d];
        const scalarField& A = solids_.open(d);
        const scalarField& A0 = solids_.openStatic(d);
        const scalarField& us = solids_.uSolid(d);
        const List<bool>& inside = solids_.fixedInterior(d);
        const bool anyInside = inside.size();
        const labelVector n(grid_.n());
        const label stride = grid_.cellStride(d);
        forAll(ud, idx)
        {
            if (A[idx] >= 1)
            {
                continue;
            }
            if (A[idx] <= 0)
            {
                if (!(anyInside && inside[idx])) ud[idx] = us[idx];
                continue;
            }
            if (A0[idx] >= 1)
            {
                // Partly closed by a moving solid only
                continue;
            }
            const labelVector f(grid_.faceIJK(d, idx));
            const label hi = grid_.index(f);
            const bool submerged =
                anyLiquid && f[d] > 0 && f[d] < n[d]
             && submergedCell(liquid, hi)
             && submergedCell(liquid, hi - stride);
            if (!submerged)
            {
                ud[idx] = A[idx]*ud[idx] + (1 - A[idx])*us[idx];
            }
        }
    }
}


void Foam::faceVelocity::closeSolids()
{
    for (direction d = 0; d < 3; ++d)
    {
        scalarField& ud = u_[d];
        const scalarField& A = solids_.open(d);
        forAll(ud, idx)
        {
            if (A[idx] < 1) ud[idx] *= A[idx];
        }
    }
}


void Foam::faceVelocity::closeOpen()
{
    const boundaryConditions& bcs = solids_.boundaries();
    for (direction d = 0; d < 3; ++d)
    {
        for (const label idx : bcs.openFaces(d))
        {
            u_[d][idx] = 0;
        }
    }
}


void Foam::faceVelocity::addAcceleration(const vector& a, const scalar dt)
{
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d) || a[d] == 0) continue;
        const scalar du = a[d]*dt;
        scalarField& ud = u_[d];
        const List<bool>& vd = valid_[d];
        forAll(ud, idx)
        {
            if (vd[idx]) ud[idx] += du;
        }
    }
}


void Foam::faceVelocity::diffuse(const scalar nu, const scalar dt)
{
    if (nu <= 0) return;

    const vector& h = grid_.spacing();
    scalar rate = 0;
    for (direction e = 0; e < 3; ++e)
    {
        if (grid_.solved(e)) rate += 2/sqr(h[e]);
    }
    // Explicit stability: nu dts rate <= 1/2 (a noSlip wall raises a
    // face's diagonal from 2/h^2 to 3/h^2 in its direction: nu dts diag
    // stays below 3/4 in 2D, 2/3 in 3D, within the monotone bound 1)
    const label nSub = max(label(1), label(ceil(2*nu*dt*rate)));
    const scalar dts = dt/nSub;

    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;
        scalarField& ud = u_[d];
        const List<bool>& vd = valid_[d];
        const labelVector nf(grid_.nFaces(d));
        const label stride[3] = {1, nf.x(), nf.x()*nf.y()};
        scalarField& lap = weight_[d];   // scratch
        const boundaryConditions& bcs = solids_.boundaries();
        const labelList& wf = bcs.wallFaces(d);
        const scalarField& wc = bcs.wallCoeffs(d);
        const scalarField& ws = bcs.wallSources(d);

        for (label sub = 0; sub < nSub; ++sub)
        {
            forAll(ud, idx)
            {
                lap[idx] = 0;
                if (!vd[idx]) continue;
                const labelVector c(grid_.faceIJK(d, idx));
                for (direction e = 0; e < 3; ++e)
                {
                    if (!grid_.solved(e)) continue;
                    const scalar r2 = 1/sqr(h[e]);
                    if (c[e] > 0 && vd[idx - stride[e]])
                    {
                        lap[idx] += r2*(ud[idx - stride[e]] - ud[idx]);
                    }
                    if (c[e] < nf[e] - 1 && vd[idx + stride[e]])
                    {
                        lap[idx] += r2*(ud[idx + stride[e]] - ud[idx]);
                    }
                }
            }
            // noSlip and moving walls: the wall's velocity half a cell away
            // (a slip wall adds nothing: no flux through it)
            forAll(wf, i)
            {
                const label idx = wf[i];
                if (vd[idx]) lap[idx] += ws[i] - wc[i]*ud[idx];
            }
            forAll(ud, idx)
            {
                ud[idx] += nu*dts*lap[idx];
            }
        }
    }
}


void Foam::faceVelocity::reconstruct(volVectorField& U) const
{
    vectorField& Ui = U.primitiveFieldRef();
    Ui = Zero;
    forAll(Ui, celli)
    {
        const labelVector c(grid_.cellIJK(celli));
        for (direction d = 0; d < 3; ++d)
        {
            if (!grid_.solved(d)) continue;
            labelVector cHi(c);
            cHi[d] += 1;
            Ui[celli][d] =
                0.5
               *(
                    u_[d][grid_.faceIndex(d, c)]
                  + u_[d][grid_.faceIndex(d, cHi)]
                );
        }
    }
    U.correctBoundaryConditions();
}


Foam::scalar Foam::faceVelocity::maxCourantRate() const
{
    scalar rate = 0;
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;
        const scalarField& ud = u_[d];
        const List<bool>& vd = valid_[d];
        const scalar rh = grid_.rSpacing()[d];
        forAll(ud, idx)
        {
            if (vd[idx]) rate = max(rate, mag(ud[idx])*rh);
        }
    }
    return rate;
}


// ************************************************************************* //
