/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "picinParticles.H"
#include "faceVelocity.H"
#include "latticeJitter.H"
#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// 2^3: the seeding fills the lowest N points of an m^3 sub-cell lattice
// (subCellPositions), so fewer than 8 in 3D fill the lower half of each
// cell only; the particles then settle into a uniform packing, and the still
// water level of a tank fell and rose again by 2 cm with 4 per cell (issue
// 13). In 2D 4 = 2^2 is a full lattice.
const Foam::label Foam::picinParticles::minPerCell3D = 8;

// Round-off of a field written in ASCII or interpolated (mapFields, a
// result of interFoam, whose MULES bounds alpha to about its solver
// tolerance): nothing to report
const Foam::scalar Foam::picinParticles::alphaRoundOff = 1e-6;

// Below half a particle at the largest particlesPerCell accepted (0.5/64):
// the seeding rounds alpha N to whole particles, so clipping a departure
// this small changes the count of no cell and the seeded volume is that of
// the field. A larger one is a wrong value (a percentage, a -1 for
// "unset"): the water seeded would not be the water asked for
const Foam::scalar Foam::picinParticles::alphaTolerance = 0.005;

// A refilled particle is drawn uniformly over its cell less this gap at
// every face: never on a face, where round-off could give it to the
// neighbour, which may be a solid's cut cell or outside the domain
const Foam::scalar Foam::picinParticles::refillFaceGap = 0.05;

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::picinParticles::picinParticles
(
    const uniformGrid& grid,
    const dictionaryReader& dict
)
:
    grid_(grid),
    cloudName_(dict.getOrDefault<word>("cloudName", "particles")),
    nPerCell_
    (
        dict.getOrDefault<label>
        (
            "particlesPerCell",
            grid.nDim() == 3 ? 8 : 4
        )
    ),
    jitter_(dict.getOrDefault<scalar>("jitter", 0.5)),
    minPerCell_(dict.getOrDefault<label>("minParticlesPerCell", -1)),
    maxPerCell_(dict.getOrDefault<label>("maxParticlesPerCell", -1)),
    reseed_(dict.getOrDefault<bool>("reseed", false)),
    rnd_(dict.getOrDefault<label>("seed", 1234)),
    affine_(false),
    nextId_(0),
    nClamped_(0),
    nAdded_(0),
    nRemoved_(0)
{
    if (nPerCell_ < 1 || nPerCell_ > 64)
    {
        FatalIOErrorInFunction(dict)
            << "particlesPerCell " << nPerCell_ << " out of range [1, 64]"
            << exit(FatalIOError);
    }
    if (grid.nDim() == 3 && nPerCell_ < minPerCell3D)
    {
        FatalIOErrorInFunction(dict)
            << "particlesPerCell " << nPerCell_ << " is too few for a 3D"
            << " grid: " << minPerCell3D << " is the smallest count that"
            << " keeps the still water level (with fewer it drifts)" << nl
            << "    Set particlesPerCell " << minPerCell3D << " (the 3D"
            << " default) or more, or leave the entry out"
            << exit(FatalIOError);
    }
    if (jitter_ < 0 || jitter_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "jitter " << jitter_ << " out of range [0, 1]"
            << exit(FatalIOError);
    }
    if (minPerCell_ < 0) minPerCell_ = max(label(1), nPerCell_/4);
    if (maxPerCell_ < 0) maxPerCell_ = 2*nPerCell_;
    if (minPerCell_ > nPerCell_ || maxPerCell_ < nPerCell_)
    {
        FatalIOErrorInFunction(dict)
            << "need minParticlesPerCell (" << minPerCell_
            << ") <= particlesPerCell (" << nPerCell_
            << ") <= maxParticlesPerCell (" << maxPerCell_ << ")"
            << exit(FatalIOError);
    }
    count_.setSize(grid_.nIndex(), 0);
    start_.setSize(grid_.nIndex() + 1, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::picinParticles::subCellsPerDirection() const
{
    label m = 1;
    while (pow(scalar(m), scalar(grid_.nDim())) < nPerCell_ - SMALL) ++m;
    return m;
}


Foam::List<Foam::point> Foam::picinParticles::subCellPositions
(
    const vector& g
) const
{
    // m sub-cells per solved direction with m^nDim >= N, then the N lowest
    // (along g) of them
    const label m = subCellsPerDirection();

    DynamicList<point> pts;
    const label mx = grid_.solved(0) ? m : 1;
    const label my = grid_.solved(1) ? m : 1;
    const label mz = grid_.solved(2) ? m : 1;
    for (label k = 0; k < mz; ++k)
    {
        for (label j = 0; j < my; ++j)
        {
            for (label i = 0; i < mx; ++i)
            {
                pts.append
                (
                    point
                    (
                        grid_.solved(0) ? (i + 0.5)/m : 0.5,
                        grid_.solved(1) ? (j + 0.5)/m : 0.5,
                        grid_.solved(2) ? (k + 0.5)/m : 0.5
                    )
                );
            }
        }
    }

    // Height along -g, lowest first; ties keep lattice order
    const vector up(mag(g) > SMALL ? -g/mag(g) : vector(0, 0, 1));
    labelList order(identity(pts.size()));
    std::stable_sort
    (
        order.begin(),
        order.end(),
        [&](const label a, const label b)
        {
            return (pts[a] & up) < (pts[b] & up);
        }
    );

    List<point> result(pts.size());
    forAll(result, i)
    {
        result[i] = pts[order[i]];
    }
    return result;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::picinParticles::setAffine(const bool on)
{
    affine_ = on;
    if (affine_)
    {
        C_.setSize(x_.size());
        C_ = tensor::zero;
    }
    else
    {
        C_.clear();
    }
}


void Foam::picinParticles::seed
(
    const volScalarField& alpha,
    const volVectorField& U,
    const vector& g,
    const scalarField& cellFraction
)
{
    const List<point> sub(subCellPositions(g));
    const label nSub = sub.size();
    const vector& h = grid_.spacing();
    const scalar m = pow(scalar(nSub), 1.0/grid_.nDim());

    x_.clear();
    u_.clear();
    C_.clear();
    cell_.clear();
    id_.clear();
    nextId_ = 0;

    const scalarField& a = alpha.primitiveField();

    // Values outside [0, 1]: clipped below by the count of particles,
    // above by the sub-cells of a cell
    label nOutside = 0;
    label nRefused = 0;
    forAll(a, celli)
    {
        const scalar excess = max(-a[celli], a[celli] - 1);
        if (excess > alphaRoundOff) ++nOutside;
        if (excess > alphaTolerance) ++nRefused;
    }
    reduce(nOutside, sumOp<label>());
    reduce(nRefused, sumOp<label>());
    if (nOutside)
    {
        const fileName file(alpha.instance()/alpha.name());
        const scalar aMin = gMin(a);
        const scalar aMax = gMax(a);
        if (nRefused)
        {
            FatalErrorInFunction
                << file.c_str() << " is outside [0, 1] in " << nOutside
                << " cells (range [" << aMin << ", " << aMax << "]), in "
                << nRefused << " of them by more than " << alphaTolerance
                << ": the particles seeded would not hold the water of the"
                << " field" << nl
                << "    Write a volume fraction in [0, 1] (e.g. setFields"
                << " with volScalarFieldValue " << alpha.name()
                << " 1 for water)" << exit(FatalError);
        }
        WarningInFunction
            << file.c_str() << " is outside [0, 1] in " << nOutside
            << " cells (range [" << aMin << ", " << aMax
            << "]): clipped to [0, 1] for seeding" << endl;
    }

    // Particles per cell, and the cells seeded with the whole lattice
    labelList nSeed(a.size());
    List<bool> full(grid_.nIndex(), false);
    forAll(a, celli)
    {
        nSeed[celli] = min(nSub, label(a[celli]*nPerCell_ + 0.5));
        const label c = grid_.cellIndex(celli);
        full[c] = nSeed[celli] == nSub && cellFraction[c] >= 1;
    }

    // A lattice with all its points seeded is jittered in groups that keep
    // its deposit (latticeJitter); with fewer particles than lattice points
    // the particles are jittered one by one (such a filling is not uniform
    // anyway)
    const bool groups = nSub == nPerCell_;
    const latticeJitter groupJitter
    (
        grid_,
        subCellsPerDirection(),
        groups ? jitter_ : 0,
        full,
        rnd_
    );

    forAll(a, celli)
    {
        const label np = nSeed[celli];
        if (np <= 0) continue;

        const labelVector ijk(grid_.cellIJK(celli));
        const point lo(grid_.cellCentre(ijk) - 0.5*h);
        for (label i = 0; i < np; ++i)
        {
            point p(groupJitter.position(ijk, sub[i]));
            for (direction d = 0; d < 3 && !groups; ++d)
            {
                if (!grid_.solved(d)) continue;
                p[d] += jitter_*(rnd_.sample01<scalar>() - 0.5)/m;
            }
            append(lo + cmptMultiply(p, h), U[celli]);
        }
    }
    sortByCell();
}


//- One step of length h from x0, where the velocity is u0: Ralston's
//  third-order method (order 3) or the midpoint method (order 2)
static inline Foam::point rungeKuttaStep
(
    const Foam::faceVelocity& U,
    const Foam::point& x0,
    const Foam::vector& u0,
    const Foam::scalar h,
    const Foam::label order
)
{
    if (order >= 3)
    {
        const Foam::vector u1(U.interpolate(x0 + 0.5*h*u0));
        const Foam::vector u2(U.interpolate(x0 + 0.75*h*u1));
        return x0 + h*((2.0/9.0)*u0 + (1.0/3.0)*u1 + (4.0/9.0)*u2);
    }
    return x0 + h*U.interpolate(x0 + 0.5*h*u0);
}


void Foam::picinParticles::advect
(
    const faceVelocity& U,
    const scalar dt,
    const label order,
    const scalar maxSubCo
)
{
    nClamped_ = 0;
    const vector& rh = grid_.rSpacing();
    const label n = x_.size();
    for (label i = 0; i < n; ++i)
    {
        point x0(x_[i]);
        vector u0(U.interpolate(x0));
        label nSub = 1;
        if (maxSubCo > 0)
        {
            const scalar Co = cmptMax(cmptMultiply(cmptMag(u0), rh))*dt;
            nSub = max(label(1), label(std::ceil(Co/maxSubCo)));
        }
        if (nSub == 1)
        {
            // One step (the common case, kept apart from the sub-step
            // loop: the particle work of a wave flume was 34% dearer
            // through it)
            point x1(rungeKuttaStep(U, x0, u0, dt, order));
            cell_[i] = locate(x1, x0);
            x_[i] = x1;
            continue;
        }
        const scalar h = dt/nSub;
        for (label s = 0; s < nSub; ++s)
        {
            if (s) u0 = U.interpolate(x0);
            point x1(rungeKuttaStep(U, x0, u0, h, order));
            cell_[i] = locate(x1, x0);
            x0 = x1;
        }
        x_[i] = x0;
    }
}


void Foam::picinParticles::displace
(
    const faceVelocity& D,
    const FixedList<scalarField, 3>* u,
    const vector& uMax
)
{
    forAll(x_, i)
    {
        point x(x_[i] + D.interpolate(x_[i]));
        cell_[i] = locate(x, x_[i]);
        if (u)
        {
            vector& ui = u_[i];
            const vector u0(ui);
            ui += D.interpolate(*u, x) - D.interpolate(*u, x_[i]);
            for (direction d = 0; d < 3; ++d)
            {
                const scalar lim = max(uMax[d], mag(u0[d]));
                ui[d] = min(max(ui[d], -lim), lim);
            }
        }
        x_[i] = x;
    }
}


void Foam::picinParticles::updateCells()
{
    forAll(x_, i)
    {
        point x(x_[i]);
        cell_[i] = locate(x, x_[i]);
        x_[i] = x;
    }
}


void Foam::picinParticles::sortByCell()
{
    const label n = x_.size();
    count_ = 0;
    for (label i = 0; i < n; ++i)
    {
        ++count_[cell_[i]];
    }
    start_[0] = 0;
    forAll(count_, c)
    {
        start_[c + 1] = start_[c] + count_[c];
    }

    xTmp_.setSize(n);
    uTmp_.setSize(n);
    cellTmp_.setSize(n);
    idTmp_.setSize(n);
    if (affine_) CTmp_.setSize(n);

    // Scatter using a running insertion point per cell (reuse count_)
    labelList& pos = count_;
    forAll(pos, c)
    {
        pos[c] = start_[c];
    }
    for (label i = 0; i < n; ++i)
    {
        const label j = pos[cell_[i]]++;
        xTmp_[j] = x_[i];
        uTmp_[j] = u_[i];
        cellTmp_[j] = cell_[i];
        idTmp_[j] = id_[i];
        if (affine_) CTmp_[j] = C_[i];
    }
    x_.swap(xTmp_);
    u_.swap(uTmp_);
    cell_.swap(cellTmp_);
    id_.swap(idTmp_);
    if (affine_) C_.swap(CTmp_);

    forAll(count_, c)
    {
        count_[c] = start_[c + 1] - start_[c];
    }
}


void Foam::picinParticles::reseed
(
    const List<bool>& interior,
    const faceVelocity& U
)
{
    nAdded_ = 0;
    nRemoved_ = 0;
    if (!reseed_)
    {
        return;
    }

    const vector& h = grid_.spacing();
    const label nOld = x_.size();

    // Thin out overfull interior cells: drop the last particles of the cell
    // (never at the surface, where the particles carry its position)
    List<bool> drop;
    forAll(count_, c)
    {
        if (interior[c] && count_[c] > maxPerCell_)
        {
            if (drop.empty()) drop.setSize(nOld, false);
            for (label i = start_[c] + maxPerCell_; i < start_[c + 1]; ++i)
            {
                drop[i] = true;
                ++nRemoved_;
            }
        }
    }

    // Refill depleted interior cells up to half of particlesPerCell (or
    // minParticlesPerCell if larger): enough to keep the transfer
    // well-posed without inflating the particle count where the particle
    // density merely fluctuates
    const label nFill = max(minPerCell_, max(label(1), nPerCell_/2));
    forAll(count_, c)
    {
        if (!interior[c] || count_[c] >= minPerCell_) continue;
        const point lo(grid_.cellCentre(grid_.ijk(c)) - 0.5*h);
        for (label k = count_[c]; k < nFill; ++k)
        {
            point p(lo);
            for (direction d = 0; d < 3; ++d)
            {
                if (grid_.solved(d))
                {
                    p[d] +=
                        h[d]
                       *(
                            refillFaceGap
                          + (1 - 2*refillFaceGap)*rnd_.sample01<scalar>()
                        );
                }
                else
                {
                    p[d] += 0.5*h[d];
                }
            }
            append(p, U.interpolate(p));
            ++nAdded_;
        }
    }

    if (nRemoved_)
    {
        drop.setSize(x_.size(), false);
        remove(drop);
    }
    if (nAdded_ || nRemoved_)
    {
        sortByCell();
    }
}


void Foam::picinParticles::remove(const List<bool>& mask)
{
    label j = 0;
    forAll(x_, i)
    {
        if (mask[i]) continue;
        if (j != i)
        {
            x_[j] = x_[i];
            u_[j] = u_[i];
            cell_[j] = cell_[i];
            id_[j] = id_[i];
            if (affine_) C_[j] = C_[i];
        }
        ++j;
    }
    x_.setSize(j);
    u_.setSize(j);
    cell_.setSize(j);
    id_.setSize(j);
    if (affine_) C_.setSize(j);
}


void Foam::picinParticles::courantRates
(
    scalar& maxRate,
    scalar& meanRate
) const
{
    const vector& rh = grid_.rSpacing();
    maxRate = 0;
    scalar sum = 0;
    // max() drops a NaN (every comparison with it is false): the plain sum
    // of the components carries one through, for checkStep()
    scalar all = 0;
    forAll(u_, i)
    {
        const vector& u = u_[i];
        const scalar r =
            max(max(mag(u.x())*rh.x(), mag(u.y())*rh.y()), mag(u.z())*rh.z());
        maxRate = max(maxRate, r);
        sum += r;
        all += u.x() + u.y() + u.z();
    }
    label n = u_.size();
    reduce(maxRate, maxOp<scalar>());
    reduce(sum, sumOp<scalar>());
    reduce(all, sumOp<scalar>());
    reduce(n, sumOp<label>());
    meanRate = n ? sum/n : 0;
    if (!std::isfinite(all))
    {
        meanRate = all;
    }
}


void Foam::picinParticles::checkFinite(const word& where) const
{
    forAll(u_, i)
    {
        const vector& u = u_[i];
        const point& x = x_[i];
        if
        (
            !std::isfinite(u.x()) || !std::isfinite(u.y())
         || !std::isfinite(u.z()) || !std::isfinite(x.x())
         || !std::isfinite(x.y()) || !std::isfinite(x.z())
        )
        {
            FatalErrorInFunction
                << "Particle " << id_[i] << " (cell "
                << grid_.cellLabel(cell_[i]) << ") has a non-finite "
                << "position " << x << " or velocity " << u
                << " after " << where << nl
                << "    The solution has diverged: reduce maxCo or maxDeltaT"
                << " in system/controlDict" << exit(FatalError);
        }
    }
}


// ************************************************************************* //
