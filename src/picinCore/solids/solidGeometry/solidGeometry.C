/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "solidGeometry.H"
#include "picinParticles.H"
#include "IOdictionary.H"
#include "Time.H"

// * * * * * * * * * * * * * * * Local Constants * * * * * * * * * * * * * * //

namespace Foam
{

//- A particle closer to a solid than this fraction of a cell counts as on
//  it and is moved out: the interpolated velocity lets the particles creep
//  onto a face, and one exactly on it would deposit into the solid
static const scalar solidGapFraction = 1e-3;

//- At most this many moves per particle and step (two solids meeting)
static const label maxKeepOutMoves = 2;

//- Fractions this close to 0 or 1 are round-off of a whole cell or face:
//  clipped areas carry an error of about 1e-16 times the coordinates over
//  the cell size (a 1e-16 sliver of 'fluid' left a wholly solid cell of
//  a 1:20 slope counted as cut, with p = 0 in it)
static const scalar fractionSnap = 1e-9;

//- A cut cell with less fluid than this share of its volume is taken as
//  solid: its particle count cannot follow so small a share (a 1e-5 sliver
//  on a steep beach read as air in the middle of the water and, through the
//  ghost-fluid condition on its faces, stirred still water at 5 mm/s); the
//  volume given up is below 1% of a cell per cut cell
static const scalar minFluidFraction = 0.01;

static inline scalar snapFraction(const scalar f)
{
    return f < fractionSnap ? 0 : (f > 1 - fractionSnap ? 1 : f);
}

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::solidGeometry::calcWalls()
{
    const fvMesh& mesh = grid_.mesh();
    const label nInternal = mesh.nInternalFaces();

    for (direction d = 0; d < 3; ++d)
    {
        const label n = grid_.solved(d) ? grid_.nFaceIndex(d) : 0;
        open_[d].setSize(n, 0);
        uSolid_[d].setSize(n, 0);
        if (!grid_.solved(d)) continue;

        // Internal faces are open; boundary faces are walls, except
        // coupled (processor) faces and those of open patches
        const labelList& fl = grid_.faceLabels(d);
        scalarField& A = open_[d];
        forAll(fl, idx)
        {
            const label facei = fl[idx];
            if (facei < 0)
            {
                A[idx] = 0;
            }
            else if (facei < nInternal)
            {
                A[idx] = 1;
            }
            else
            {
                const label patchi = mesh.boundaryMesh().whichPatch(facei);
                A[idx] =
                    mesh.boundaryMesh()[patchi].coupled()
                 || boundaries_.openMeshFace(facei)
                  ? 1
                  : 0;
            }
        }
    }

    cellFraction_.setSize(grid_.nIndex());
    forAll(cellFraction_, c)
    {
        cellFraction_[c] = grid_.cellLabel(c) >= 0 ? 1 : 0;
    }
}


void Foam::solidGeometry::readFixed(const word& dictName)
{
    const fvMesh& mesh = grid_.mesh();
    IOobject io
    (
        dictName,
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return;
    }
    const IOdictionary dict(io);

    const point gLo(grid_.origin());
    const point gHi(gLo + cmptMultiply(vector(grid_.globalN()), grid_.spacing()));

    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "entry " << e.keyword() << ": each solid is a dictionary"
                << " with its type, e.g. " << e.keyword()
                << " { type polygon; points (...); }" << exit(FatalIOError);
        }
        const dictionaryReader sd(e.dict());
        fixed_.append(solidShape::New(e.keyword(), sd, grid_));
        sd.warn();
        const solidShape& s = fixed_.last();

        const boundBox bb(s.bounds());
        bool outside = false;
        for (direction d = 0; d < 3; ++d)
        {
            if (!grid_.solved(d)) continue;
            if (bb.max()[d] <= gLo[d] || bb.min()[d] >= gHi[d]) outside = true;
        }
        if (outside)
        {
            FatalIOErrorInFunction(sd)
                << "solid " << s.name() << " (bounds " << bb.min() << " "
                << bb.max() << ") lies outside the mesh (" << gLo << " "
                << gHi << ")" << exit(FatalIOError);
        }
        cut(s, -1);
    }

    // Report the volume each solid takes, for the user to check
    scalar solidVolume = 0;
    label nCut = 0;
    forAll(cellFraction_, c)
    {
        if (grid_.cellLabel(c) < 0) continue;
        solidVolume += 1 - cellFraction_[c];
        if (cellFraction_[c] > 0 && cellFraction_[c] < 1) ++nCut;
    }
    Info<< "Solids: " << fixed_.size() << " fixed in " << io.objectPath()
        << ", solid volume " << returnReduce(solidVolume, sumOp<scalar>())
          *grid_.cellVolume()
        << ", cut cells " << returnReduce(nCut, sumOp<label>()) << endl;
}


bool Foam::solidGeometry::cellRange
(
    const boundBox& bb,
    labelVector& lo,
    labelVector& hi
) const
{
    const point o(grid_.localOrigin());
    const vector& rh = grid_.rSpacing();
    const labelVector& n = grid_.n();
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d))
        {
            lo[d] = 0;
            hi[d] = n[d] - 1;
            continue;
        }
        // In scalars first: a half-space reaches to GREAT
        const scalar a = min(max((bb.min()[d] - o[d])*rh[d], scalar(-1)), scalar(n[d]));
        const scalar b = min(max((bb.max()[d] - o[d])*rh[d], scalar(-1)), scalar(n[d]));
        if (b < 0 || a > n[d]) return false;
        lo[d] = max(label(floor(a)), label(0));
        hi[d] = min(label(floor(b)), n[d] - 1);
        if (hi[d] < lo[d]) return false;
    }
    return true;
}


Foam::boundBox Foam::solidGeometry::cellBox(const labelVector& c) const
{
    const point o(grid_.localOrigin());
    const vector& h = grid_.spacing();
    const point lo(o + cmptMultiply(vector(c), h));
    return boundBox(lo, lo + h);
}


Foam::boundBox Foam::solidGeometry::faceBox
(
    const direction d,
    const labelVector& c
) const
{
    const point o(grid_.localOrigin());
    const vector& h = grid_.spacing();
    const point lo(o + cmptMultiply(vector(c), h));
    point hi(lo + h);
    hi[d] = lo[d];
    return boundBox(lo, hi);
}


void Foam::solidGeometry::cut(const solidShape& s, const label owner)
{
    labelVector lo, hi;
    if (!cellRange(s.bounds(), lo, hi))
    {
        return;
    }

    labelVector c;
    for (c.z() = lo.z(); c.z() <= hi.z(); ++c.z())
    {
        for (c.y() = lo.y(); c.y() <= hi.y(); ++c.y())
        {
            for (c.x() = lo.x(); c.x() <= hi.x(); ++c.x())
            {
                const label idx = grid_.index(c);
                if (grid_.cellLabel(idx) < 0 || cellFraction_[idx] <= 0)
                {
                    continue;
                }
                const scalar f = snapFraction(s.solidFraction(cellBox(c)));
                if (f > 0)
                {
                    cellFraction_[idx] =
                        snapFraction(max(cellFraction_[idx] - f, scalar(0)));
                }
            }
        }
    }

    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;
        scalarField& A = open_[d];
        scalarField& us = uSolid_[d];
        labelVector hiF(hi);
        hiF[d] += 1;
        for (c.z() = lo.z(); c.z() <= hiF.z(); ++c.z())
        {
            for (c.y() = lo.y(); c.y() <= hiF.y(); ++c.y())
            {
                for (c.x() = lo.x(); c.x() <= hiF.x(); ++c.x())
                {
                    const label idx = grid_.faceIndex(d, c);
                    if (A[idx] <= 0) continue;
                    const scalar fs =
                        snapFraction(s.faceSolidFraction(d, faceBox(d, c)));
                    if (fs > 0)
                    {
                        A[idx] = snapFraction(max(A[idx] - fs, scalar(0)));
                        us[idx] =
                            rigidVelocity(owner, faceBox(d, c).centre())[d];
                        if (owner_[d].size()) owner_[d][idx] = owner;
                    }
                }
            }
        }
    }

    closeSolidCells(lo, hi, owner);
}


void Foam::solidGeometry::closeSolidCells
(
    const labelVector& lo,
    const labelVector& hi,
    const label owner
)
{
    // A face of a wholly solid cell is closed and moves with the solid,
    // whatever its own fraction says (a sampled surface may leave a sliver
    // open, and slivers of fluid are taken as solid): no water may flow
    // into a cell that has no room for it
    labelVector c;
    for (c.z() = lo.z(); c.z() <= hi.z(); ++c.z())
    {
        for (c.y() = lo.y(); c.y() <= hi.y(); ++c.y())
        {
            for (c.x() = lo.x(); c.x() <= hi.x(); ++c.x())
            {
                const label idx = grid_.index(c);
                if
                (
                    grid_.cellLabel(idx) < 0
                 || cellFraction_[idx] >= minFluidFraction
                )
                {
                    continue;
                }
                cellFraction_[idx] = 0;
                for (direction d = 0; d < 3; ++d)
                {
                    if (!grid_.solved(d)) continue;
                    labelVector cHi(c);
                    cHi[d] += 1;
                    for (const labelVector& f : {c, cHi})
                    {
                        const label fi = grid_.faceIndex(d, f);
                        if (open_[d][fi] > 0)
                        {
                            open_[d][fi] = 0;
                            uSolid_[d][fi] =
                                rigidVelocity(owner, faceBox(d, f).centre())[d];
                            if (owner_[d].size()) owner_[d][fi] = owner;
                        }
                    }
                }
            }
        }
    }
}


void Foam::solidGeometry::markFixedInterior()
{
    if (fixed_.empty())
    {
        return;
    }
    const labelVector n(grid_.n());
    for (direction d = 0; d < 3; ++d)
    {
        List<bool>& inside = fixedInterior_[d];
        inside.setSize(open_[d].size(), false);
        if (!grid_.solved(d)) continue;
        const labelVector nf(grid_.nFaces(d));
        labelVector f;
        for (f.z() = 0; f.z() < nf.z(); ++f.z())
        {
            for (f.y() = 0; f.y() < nf.y(); ++f.y())
            {
                for (f.x() = 0; f.x() < nf.x(); ++f.x())
                {
                    const label fi = grid_.faceIndex(d, f);
                    if (open_[d][fi] > 0) continue;
                    // The cells either side: f and f - e_d
                    labelVector lo(f);
                    lo[d] -= 1;
                    bool fluid = false;
                    for (const labelVector& c : {lo, f})
                    {
                        if (c[d] >= 0 && c[d] < n[d])
                        {
                            fluid =
                                fluid || cellFraction_[grid_.index(c)] > 0;
                        }
                    }
                    inside[fi] = !fluid;
                }
            }
        }
    }
}


Foam::vector Foam::solidGeometry::rigidVelocity
(
    const label i,
    const point& x
) const
{
    if (i < 0)
    {
        return Zero;
    }
    const vector& omega = movingOmega_[i];
    if (omega == vector::zero)
    {
        return movingU_[i];
    }
    return movingU_[i] + (omega ^ (x - movingCentre_[i]));
}


Foam::label Foam::solidGeometry::nearestSolid
(
    const point& p,
    const scalar gap,
    scalar& dist,
    vector& n,
    vector& U
) const
{
    label found = -1;
    dist = gap;
    auto test = [&](const solidShape& s, const label id)
    {
        const boundBox bb(s.bounds());
        for (direction d = 0; d < 3; ++d)
        {
            if (!grid_.solved(d)) continue;
            if (p[d] < bb.min()[d] - gap || p[d] > bb.max()[d] + gap) return;
        }
        vector ns;
        const scalar ds = s.distance(p, ns);
        if (ds < dist)
        {
            dist = ds;
            n = ns;
            found = id;
        }
    };
    forAll(fixed_, i) test(fixed_[i], i);
    forAll(moving_, i) test(*moving_[i], fixed_.size() + i);
    U = rigidVelocity(found - fixed_.size(), p);
    return found;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidGeometry::solidGeometry
(
    const uniformGrid& grid,
    const word& dictName
)
:
    grid_(grid),
    boundaries_(grid),
    nMoved_(0)
{
    calcWalls();
    readFixed(dictName);
    openStatic_ = open_;
    cellFractionStatic_ = cellFraction_;
    markFixedInterior();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::solidGeometry::attach(const solidShape& s)
{
    moving_.append(&s);
    movingU_.append(Zero);
    movingOmega_.append(Zero);
    movingCentre_.append(Zero);
    movingCount_.append(0);
    movingPush_.append(Zero);
    movingPushMoment_.append(Zero);
}


void Foam::solidGeometry::detach(const solidShape& s)
{
    forAll(moving_, i)
    {
        if (moving_[i] == &s)
        {
            moving_.remove(i);
            movingU_.remove(i);
            movingOmega_.remove(i);
            movingCentre_.remove(i);
            movingCount_.remove(i);
            movingPush_.remove(i);
            movingPushMoment_.remove(i);
            return;
        }
    }
}


void Foam::solidGeometry::setVelocity
(
    const solidShape& s,
    const vector& U,
    const vector& omega,
    const point& centre
)
{
    forAll(moving_, i)
    {
        if (moving_[i] == &s)
        {
            movingU_[i] = U;
            movingOmega_[i] = omega;
            movingCentre_[i] = centre;
        }
    }
}


Foam::label Foam::solidGeometry::nMoved(const solidShape& s) const
{
    forAll(moving_, i)
    {
        if (moving_[i] == &s) return movingCount_[i];
    }
    return 0;
}


void Foam::solidGeometry::pushed
(
    const solidShape& s,
    vector& dU,
    vector& dMoment
) const
{
    dU = Zero;
    dMoment = Zero;
    forAll(moving_, i)
    {
        if (moving_[i] == &s)
        {
            dU = returnReduce(movingPush_[i], sumOp<vector>());
            dMoment = returnReduce(movingPushMoment_[i], sumOp<vector>());
        }
    }
}


void Foam::solidGeometry::update()
{
    if (moving_.empty())
    {
        return;
    }
    for (direction d = 0; d < 3; ++d)
    {
        open_[d] = openStatic_[d];
        uSolid_[d] = 0;
    }
    cellFraction_ = cellFractionStatic_;
    for (direction d = 0; d < 3; ++d)
    {
        owner_[d] = -1;
    }
    forAll(moving_, i)
    {
        cut(*moving_[i], i);
    }
}


void Foam::solidGeometry::trackOwners()
{
    for (direction d = 0; d < 3; ++d)
    {
        if (owner_[d].size() != open_[d].size())
        {
            owner_[d].setSize(open_[d].size(), -1);
        }
    }
}


Foam::label Foam::solidGeometry::movingIndex(const solidShape& s) const
{
    forAll(moving_, i)
    {
        if (moving_[i] == &s) return i;
    }
    return -1;
}


void Foam::solidGeometry::resetVelocity
(
    const solidShape& s,
    const vector& U,
    const vector& omega,
    const point& centre
)
{
    const label id = movingIndex(s);
    if (id < 0) return;
    setVelocity(s, U, omega, centre);
    for (direction d = 0; d < 3; ++d)
    {
        const labelList& own = owner_[d];
        scalarField& us = uSolid_[d];
        forAll(own, idx)
        {
            if (own[idx] != id) continue;
            us[idx] =
                omega == vector::zero
              ? U[d]
              : rigidVelocity(id, faceBox(d, grid_.faceIJK(d, idx)).centre())[d];
        }
    }
}


Foam::scalar Foam::solidGeometry::overlapVolume
(
    const solidShape& s,
    const bool moving
) const
{
    const scalarField& fluid = moving ? cellFraction_ : cellFractionStatic_;

    // Beyond the grid's box in a solved direction: overlaps the walls
    const boundBox bb(s.bounds());
    const point gLo(grid_.origin());
    const point gHi
    (
        gLo + cmptMultiply(vector(grid_.globalN()), grid_.spacing())
    );
    scalar outside = 0;
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;
        outside += max(gLo[d] - bb.min()[d], scalar(0));
        outside += max(bb.max()[d] - gHi[d], scalar(0));
    }
    if (outside > 0)
    {
        return GREAT;
    }

    labelVector lo, hi;
    if (!cellRange(bb, lo, hi))
    {
        return 0;
    }
    scalar v = 0;
    labelVector c;
    for (c.z() = lo.z(); c.z() <= hi.z(); ++c.z())
    {
        for (c.y() = lo.y(); c.y() <= hi.y(); ++c.y())
        {
            for (c.x() = lo.x(); c.x() <= hi.x(); ++c.x())
            {
                const scalar f = snapFraction(s.solidFraction(cellBox(c)));
                if (f <= 0) continue;
                const label idx = grid_.index(c);
                const scalar room =
                    grid_.cellLabel(idx) < 0 ? 0 : fluid[idx];
                v += max(f - room, scalar(0));
            }
        }
    }
    return v*grid_.cellVolume();
}


bool Foam::solidGeometry::inside(const point& p) const
{
    scalar dist;
    vector n, U;
    return nearestSolid(p, 0, dist, n, U) >= 0 && dist < 0;
}


Foam::label Foam::solidGeometry::removeInside
(
    picinParticles& particles,
    const solidShape* only
) const
{
    if (!any())
    {
        return 0;
    }
    const DynamicList<point>& x = particles.x();
    List<bool> inside(x.size(), false);
    label n = 0;
    forAll(x, i)
    {
        scalar dist;
        vector nrm, U;
        if (only)
        {
            inside[i] = only->distance(x[i], nrm) < 0;
        }
        else
        {
            inside[i] = nearestSolid(x[i], 0, dist, nrm, U) >= 0 && dist < 0;
        }
        if (inside[i]) ++n;
    }
    if (n)
    {
        particles.remove(inside);
        particles.sortByCell();
    }
    return n;
}


Foam::label Foam::solidGeometry::thinCutCells(picinParticles& particles)
const
{
    if (!any())
    {
        return 0;
    }
    // A cell's particles are contiguous, in seeding order, after the
    // (stable) sort
    particles.sortByCell();
    const labelList& count = particles.count();
    const labelList& start = particles.start();
    const scalar N = particles.particlesPerCell();
    List<bool> drop(particles.size(), false);
    label n = 0;
    forAll(cellFraction_, c)
    {
        const scalar f = cellFraction_[c];
        const label k = count[c];
        const label keep = thinnedCount(f, N);
        if (f <= 0 || f >= 1 || k <= keep) continue;
        for (label j = 0; j < k; ++j)
        {
            drop[start[c] + j] = true;
        }
        for (label j = 0; j < keep; ++j)
        {
            drop[start[c] + thinnedIndex(j, k, keep)] = false;
        }
        n += k - keep;
    }
    if (n)
    {
        particles.remove(drop);
        particles.sortByCell();
    }
    return n;
}


Foam::label Foam::solidGeometry::keepOut(picinParticles& particles)
{
    nMoved_ = 0;
    movingCount_ = 0;
    movingPush_ = Zero;
    movingPushMoment_ = Zero;
    if (!any())
    {
        return 0;
    }

    scalar hMin = GREAT;
    for (direction d = 0; d < 3; ++d)
    {
        if (grid_.solved(d)) hMin = min(hMin, grid_.spacing()[d]);
    }
    const scalar gap = solidGapFraction*hMin;

    DynamicList<point>& x = particles.x();
    DynamicList<vector>& u = particles.u();
    const DynamicList<label>& cell = particles.cell();
    forAll(x, i)
    {
        // Only a particle in a cut or solid cell can be in a solid
        if (cellFraction_[cell[i]] >= 1) continue;

        bool moved = false;
        for (label k = 0; k < maxKeepOutMoves; ++k)
        {
            scalar dist;
            vector n, Us;
            const label id = nearestSolid(x[i], gap, dist, n, Us);
            if (id < 0) break;
            if (!moved && id >= fixed_.size())
            {
                ++movingCount_[id - fixed_.size()];
            }

            // Mirrored at the surface, at most a cell deep: particles a
            // moving solid overtakes keep their spacing (put on the
            // surface, they piled up at a paddle in a sheet that grew with
            // every stroke)
            const scalar depth = gap - dist;
            particles.moveTo(i, x[i] + (depth + min(depth, hMin))*n);

            // No velocity into the solid relative to the solid's; a
            // moving solid gives the particle that momentum (its body
            // takes it back: rigidBodies::endStep)
            const scalar un = u[i] & n;
            const scalar Un = Us & n;
            if (un < Un)
            {
                const vector du((Un - un)*n);
                u[i] += du;
                if (id >= fixed_.size())
                {
                    const label j = id - fixed_.size();
                    movingPush_[j] += du;
                    movingPushMoment_[j] += x[i] ^ du;
                }
            }
            moved = true;
        }
        if (moved) ++nMoved_;
    }
    return nMoved_;
}


// ************************************************************************* //
