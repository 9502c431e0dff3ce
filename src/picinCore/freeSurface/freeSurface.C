/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "freeSurface.H"
#include "picinParticles.H"
#include "faceVelocity.H"
#include "solidGeometry.H"

// * * * * * * * * * * * * * * * Local Constants * * * * * * * * * * * * * * //

namespace Foam
{

//- Samples per direction per cell of the reference lattice (2D, 3D): the
//  midpoint rule of the kernel moments over a cut cell's fluid part errs
//  by up to about 1/(2 n) of the boundary's share of a cell (above a 1:20
//  slope 1.7% at 8 per direction)
static const label referenceSamples2D = 16;
static const label referenceSamples3D = 8;

//- A cut cell's level set comes from its own filling against the reference
//  when a uniform filling would give it at least this much kernel weight
//  (in cells' volume); below, the kernel barely reaches its fluid
static const scalar minReferenceWeight = 0.1;

//- ... and when at least this share of it is fluid: a smaller cut cell
//  holds too few particles for its filling to mean anything (one with 8%
//  fluid on a 1:20 slope read half full, so air 0.34 m under the surface,
//  and its ghost-fluid faces threw water at 1.7 m/s)
static const scalar minRatioFraction = 0.25;

//- A cut cell whose neighbours put it deeper than this share of a cell
//  under the surface is liquid whatever its own particles say
static const scalar deepFraction = 0.25;



} // End namespace Foam

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::freeSurface::freeSurface
(
    const uniformGrid& grid,
    const dictionaryReader& dict
)
:
    grid_(grid),
    thetaMin_(dict.getOrDefault<scalar>("thetaMin", 0.01)),
    invertKernel_(dict.getOrDefault<bool>("invertKernel", true)),
    alpha_(grid.nIndex(), 0),
    phi_(grid.nIndex(), 0),
    liquid_(grid.nIndex(), false),
    interior_(grid.nIndex(), false),
    nLiquid_(0),
    nPerCell_(1),
    cellFraction_(nullptr),
    cellStencil_(gridStencil::cells(grid)),
    up_(1),
    upSign_(1),
    nSamples_(1)
{

    if (thetaMin_ <= 0 || thetaMin_ > 0.5)
    {
        FatalIOErrorInFunction(dict)
            << "thetaMin " << thetaMin_ << " out of range (0, 0.5]"
            << exit(FatalIOError);
    }
}




// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::freeSurface::kernelStencil Foam::freeSurface::stencil
(
    const scalarField& cellFraction
) const
{
    kernelStencil k;
    k.cells = cellStencil_;
    k.cellLabels = grid_.cellLabels().cdata();
    k.fraction = cellFraction.cdata();
    return k;
}


template<class Add>
inline void Foam::freeSurface::spread
(
    const kernelStencil& k,
    const point& x,
    const label own,
    const Add& add
)
{
    // Multilinear weights on the cell centres; weight that would land on a
    // cell that does not exist, or lies wholly in a solid, goes to the
    // point's own cell: next to a wall on a grid line a regular lattice
    // then still gives alpha = 1
    scalar w[8];
    const label base = k.cells.weights(x, w);
    const label* off = k.cells.offsets();
    scalar lost = 0;
    for (label c = 0; c < k.cells.nCorners(); ++c)
    {
        const label idx = base + off[c];
        if (k.cellLabels[idx] >= 0 && k.fraction[idx] > 0)
        {
            add(idx, w[c]);
        }
        else
        {
            lost += w[c];
        }
    }
    if (lost > 0)
    {
        add(own, lost);
    }
}


inline void Foam::freeSurface::deposit
(
    const kernelStencil& k,
    const point& x,
    const label own,
    const scalar w0,
    scalar* target
)
{
    spread(k, x, own, [=](const label i, const scalar w) { target[i] += w0*w; });
}


void Foam::freeSurface::markBlock
(
    const labelVector& ijk,
    List<bool>& mark
) const
{
    labelVector o;
    for (o.z() = -1; o.z() <= 1; ++o.z())
    {
        if (!grid_.solved(2) && o.z()) continue;
        for (o.y() = -1; o.y() <= 1; ++o.y())
        {
            if (!grid_.solved(1) && o.y()) continue;
            for (o.x() = -1; o.x() <= 1; ++o.x())
            {
                if (!grid_.solved(0) && o.x()) continue;
                const labelVector m(ijk + o);
                if (grid_.inBox(m)) mark[grid_.index(m)] = true;
            }
        }
    }
}


Foam::label Foam::freeSurface::markNearSolid(const scalarField& cellFraction)
{
    const labelList& cells = grid_.cellLabels();
    nearSolid_.setSize(cells.size());
    nearSolid_ = false;
    label nBoundary = 0;
    forAll(cells, c)
    {
        if (cells[c] < 0 || cellFraction[c] >= 1) continue;
        const labelVector ijk(grid_.ijk(c));

        // A wholly solid cell with no fluid around it is no boundary
        bool touchesFluid = cellFraction[c] > 0;
        for (direction d = 0; d < 3 && !touchesFluid; ++d)
        {
            if (!grid_.solved(d)) continue;
            for (const label s : {-1, 1})
            {
                labelVector m(ijk);
                m[d] += s;
                if (grid_.inBox(m) && cellFraction[grid_.index(m)] > 0)
                {
                    touchesFluid = true;
                }
            }
        }
        if (!touchesFluid) continue;
        ++nBoundary;

        markBlock(ijk, nearSolid_);
    }
    return nBoundary;
}


void Foam::freeSurface::startProfiles(const scalarField& cellFraction)
{
    profileStart_.setSize(nearSolid_.size());
    profileStart_ = -1;
    const label nEdge = 2*nSamples_ + 1;
    label n = 0;
    forAll(nearSolid_, c)
    {
        if (nearSolid_[c] && cellFraction[c] > 0)
        {
            profileStart_[c] = nEdge*n++;
        }
    }
    profile_.setSize(nEdge*n);
    profile_ = 0;
}


void Foam::freeSurface::depositProfile
(
    const kernelStencil& k,
    const point& x,
    const label own,
    const scalar w0
)
{
    const scalar hu = grid_.spacing()[up_];
    const scalar slab = hu/nSamples_;
    const label nSlab = 2*nSamples_;
    spread
    (
        k, x, own,
        [&](const label t, const scalar w)
        {
            if (profileStart_[t] < 0) return;
            const scalar above =
                upSign_*(x[up_] - grid_.cellCentre(grid_.ijk(t))[up_]);
            const label s =
                min(nSlab - 1, max(label(0), label(std::floor((above + hu)/slab))));
            // Slab s ends at edge s + 1 (summed into edges after the pass)
            profile_[profileStart_[t] + s + 1] += w0*w;
        }
    );
}


Foam::scalar Foam::freeSurface::profileLevelSet
(
    const label c,
    const scalar dep
) const
{
    const scalar hu = grid_.spacing()[up_];
    const scalar* S = profile_.cdata() + profileStart_[c];
    const label nSlab = 2*nSamples_;
    if (dep >= S[nSlab]) return -hu;
    if (dep <= 0) return hu;
    label s = 0;
    while (S[s + 1] <= dep) ++s;
    if (s + 1 < nSlab && S[s + 1] >= S[nSlab])
    {
        // The last slab with fluid, under slabs without (a solid above:
        // the underside of a body): a deposit a little short of the full
        // one would put the surface on the fluid's top, against the solid
        // (a floating box's bottom cells, 0.09 m under water, read the
        // surface at their centres and the body fell at 0.036 m/s in a
        // step). The kernel's open-water response to the share of the
        // deposit is smooth there
        return levelSet(dep/S[nSlab], hu);
    }
    const scalar surface =
        -hu + (s + (dep - S[s])/(S[s + 1] - S[s]))*hu/nSamples_;
    return -surface;
}


void Foam::freeSurface::buildProfiles
(
    const solidGeometry& solids,
    const List<point>& lattice,
    const label rows,
    const List<bool>& sampled
)
{
    const scalarField& cf = solids.cellFraction();
    const labelList& cells = grid_.cellLabels();
    const vector& h = grid_.spacing();
    const kernelStencil k(stencil(cf));

    // The profiles: the seeding's lattice of particles in the fluid
    // (lattice: positions in the unit cell, one per particle), deposited.
    // Its deposit is what the seeded particles give, also when jittered
    // (the jitter moves the particles in groups that keep the lattice's
    // deposit, latticeJitter, and leaves the cut cells on it); the
    // fine lattice of the reference is a continuum the particles only
    // approach as they mix: at a tilted box through the water line it
    // put the surface of a cut cell a quarter of a cell too deep
    nSamples_ = rows;
    startProfiles(cf);
    const scalar wl = 1.0/lattice.size();
    DynamicList<point> fluid(lattice.size());
    forAll(sampled, c)
    {
        if (!sampled[c] || cells[c] < 0 || cf[c] <= 0) continue;
        const point lo(grid_.cellCentre(grid_.ijk(c)) - 0.5*h);
        fluid.clear();
        for (const point& l : lattice)
        {
            const point x(lo + cmptMultiply(l, h));
            if (cf[c] >= 1 || !solids.inside(x)) fluid.append(x);
        }
        // The lattice points a cut cell keeps after seeding
        const label nf = fluid.size();
        const label keep =
            cf[c] < 1
          ? min(nf, solidGeometry::thinnedCount(cf[c], lattice.size()))
          : nf;
        for (label j = 0; j < keep; ++j)
        {
            const label i =
                keep < nf ? solidGeometry::thinnedIndex(j, nf, keep) : j;
            depositProfile(k, fluid[i], c, wl);
        }
    }
    const label nEdge = 2*nSamples_ + 1;
    for (label i = 0; i < profile_.size(); i += nEdge)
    {
        for (label e = 1; e < nEdge; ++e)
        {
            profile_[i + e] += profile_[i + e - 1];
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::freeSurface::updateReference
(
    const solidGeometry& solids,
    const vector& g,
    const picinParticles& particles
)
{
    up_ = findMax(cmptMag(g));
    upSign_ = g[up_] < 0 ? 1 : -1;
    const scalarField& cf = solids.cellFraction();
    if (!markNearSolid(cf))
    {
        reference_.clear();
        profile_.clear();
        profileStart_.clear();
        return;
    }

    // The cells whose samples reach a nearSolid cell: its 3^nDim block
    List<bool> sampled(nearSolid_.size(), false);
    forAll(nearSolid_, c)
    {
        if (!nearSolid_[c]) continue;
        markBlock(grid_.ijk(c), sampled);
    }

    // A regular lattice of samples of the fluid, deposited as particles
    const label ns =
        grid_.nDim() == 3 ? referenceSamples3D : referenceSamples2D;
    labelVector nSub(1, 1, 1);
    for (direction d = 0; d < 3; ++d)
    {
        if (grid_.solved(d)) nSub[d] = ns;
    }
    const scalar w = 1.0/(nSub.x()*nSub.y()*nSub.z());
    const vector& h = grid_.spacing();
    const labelList& cells = grid_.cellLabels();

    refDeposit_.setSize(cf.size());
    refDeposit_ = 0;
    const kernelStencil k(stencil(cf));
    forAll(sampled, c)
    {
        if (!sampled[c] || cells[c] < 0 || cf[c] <= 0) continue;
        const point lo(grid_.cellCentre(grid_.ijk(c)) - 0.5*h);
        labelVector s;
        for (s.z() = 0; s.z() < nSub.z(); ++s.z())
        {
            for (s.y() = 0; s.y() < nSub.y(); ++s.y())
            {
                for (s.x() = 0; s.x() < nSub.x(); ++s.x())
                {
                    const point x
                    (
                        lo.x() + (s.x() + 0.5)*h.x()/nSub.x(),
                        lo.y() + (s.y() + 0.5)*h.y()/nSub.y(),
                        lo.z() + (s.z() + 0.5)*h.z()/nSub.z()
                    );
                    if (cf[c] < 1 && solids.inside(x)) continue;
                    deposit(k, x, c, w, refDeposit_.data());
                }
            }
        }
    }

    buildProfiles
    (
        solids,
        particles.subCellPositions(g),
        particles.subCellsPerDirection(),
        sampled
    );

    reference_.setSize(cf.size());
    reference_ = 1;
    forAll(nearSolid_, c)
    {
        if (nearSolid_[c] && cf[c] > 0)
        {
            reference_[c] = refDeposit_[c]/cf[c];
        }
    }
}


void Foam::freeSurface::levelSetCells()
{
    const scalarField& cf = *cellFraction_;
    const scalar h = cmptMin(grid_.spacing());
    const bool ref = reference_.size();
    forAll(alpha_, c)
    {
        // Near a solid the filling is measured against the reference (a
        // uniform filling of the fluid gives 1), so that the kernel's plane
        // response is inverted as in the open. In a cut cell the ratio is
        // that of the deposits (the fluid fraction cancels); where the
        // kernel barely reaches the cell's fluid, it is left to
        // extendLevelSet (GREAT until then)
        const bool near = ref && nearSolid_[c];
        const bool cut = cf[c] > 0 && cf[c] < 1;
        if
        (
            cut
         && !(
                near && refDeposit_[c] >= minReferenceWeight
             && cf[c] >= minRatioFraction
            )
        )
        {
            phi_[c] = GREAT;
        }
        else if (near && invertKernel_ && profileStart_[c] >= 0)
        {
            phi_[c] = profileLevelSet(c, alpha_[c]*cf[c]);
        }
        else
        {
            phi_[c] = levelSet
            (
                near ? alpha_[c]/max(reference_[c], SMALL) : alpha_[c],
                h
            );
        }
    }
}


void Foam::freeSurface::extendLevelSet(const faceVelocity* U)
{
    // Cut cells that their particles cannot tell (GREAT), and those that
    // their face neighbours put under water, take the neighbours' level
    // set, weighted by the open fraction of the face between them: the
    // neighbours with a level set of their own (uncut cells, and cut cells
    // that are mostly fluid). (Tried instead: a least-squares plane
    // through the level set of the open water within two cells; at a
    // steep beach and a tilted box piercing still water it stirred the
    // water at 3-26 mm/s, against 2 mm/s.)
    const scalarField& cf = *cellFraction_;
    const labelVector n(grid_.n());
    const label stride[3] =
        {grid_.cellStride(0), grid_.cellStride(1), grid_.cellStride(2)};
    const scalar h = cmptMin(grid_.spacing());

    // Set after the pass, so that no cell reads a neighbour set in it
    DynamicList<label>& cellsSet = extendCells_;
    DynamicList<scalar>& values = extendValues_;
    cellsSet.clear();
    values.clear();
    forAll(alpha_, c)
    {
        if (!(cf[c] > 0 && cf[c] < 1)) continue;
        const labelVector ijk(grid_.ijk(c));
        // Per kind of neighbour (0: across the vertical, 1: along it):
        // open face weight and weighted level set
        scalar sws[2] = {0, 0}, sphis[2] = {0, 0};
        for (direction d = 0; d < 3 && U; ++d)
        {
            if (!grid_.solved(d)) continue;
            const label s = stride[d];
            const scalarField& A = U->open(d);
            scalar& sw = sws[d == up_];
            scalar& sphi = sphis[d == up_];
            if (ijk[d] > 0 && cf[c - s] > 0 && phi_[c - s] < GREAT)
            {
                const scalar w = A[grid_.faceIndex(d, ijk)];
                sw += w;
                sphi += w*phi_[c - s];
            }
            if (ijk[d] < n[d] - 1 && cf[c + s] > 0 && phi_[c + s] < GREAT)
            {
                labelVector hi(ijk);
                hi[d] += 1;
                const scalar w = A[grid_.faceIndex(d, hi)];
                sw += w;
                sphi += w*phi_[c + s];
            }
        }
        // The neighbours across the vertical give a horizontal surface's
        // level set as it is; those above and below a cell more or less:
        // they count only when no neighbour across the vertical is open.
        // (With all of them, a box tilted through still water stirred it
        // to 1.6e-3 m/s, against 1.4e-4; shifting those above and below
        // by a cell was as calm there, but the noisy deposit under a
        // rising box then read air, and its momentum balance was off by
        // 0.35 of its net weight's impulse, against 0.01)
        const label kind = sws[0] > 0 ? 0 : 1;
        const scalar sw = sws[kind];
        const scalar sphi = sphis[kind];
        if (sw > 0 && (phi_[c] == GREAT || sphi/sw < -deepFraction*h))
        {
            // Under water by the neighbours: liquid, whatever the cell's
            // own particles say. They lag behind a moving solid: a paddle
            // drawing back opens cut cells its particles have not reached
            // yet; read as air 2 m under the surface, the water rushed into
            // them at 9 m/s. (At a water line the neighbours' mean is no
            // guide: a cut cell above the water took -h/200 from a water
            // cell below and an air cell beside it.)
            cellsSet.append(c);
            values.append(sphi/sw);
        }
        else if (phi_[c] == GREAT)
        {
            cellsSet.append(c);
            values.append(levelSet(alpha_[c], h));
        }
    }
    forAll(cellsSet, i)
    {
        phi_[cellsSet[i]] = values[i];
    }
}


void Foam::freeSurface::markLiquid()
{
    const scalarField& cf = *cellFraction_;
    const labelList& cells = grid_.cellLabels();
    const labelVector n(grid_.n());
    const label stride[3] =
        {grid_.cellStride(0), grid_.cellStride(1), grid_.cellStride(2)};

    nLiquid_ = 0;
    forAll(alpha_, c)
    {
        liquid_[c] = cf[c] > 0 && phi_[c] < 0;
        if (liquid_[c]) ++nLiquid_;
    }

    // Interior: liquid, uncut, and every existing face neighbour liquid
    labelVector ijk;
    label c = 0;
    for (ijk.z() = 0; ijk.z() < n.z(); ++ijk.z())
    {
        for (ijk.y() = 0; ijk.y() < n.y(); ++ijk.y())
        {
            for (ijk.x() = 0; ijk.x() < n.x(); ++ijk.x(), ++c)
            {
                interior_[c] = false;
                if (!liquid_[c] || cf[c] < 1) continue;
                bool all = true;
                for (direction d = 0; d < 3 && all; ++d)
                {
                    if (!grid_.solved(d)) continue;
                    const label s = stride[d];
                    if (ijk[d] > 0 && cells[c - s] >= 0 && !liquid_[c - s])
                    {
                        all = false;
                    }
                    if
                    (
                        ijk[d] < n[d] - 1 && cells[c + s] >= 0
                     && !liquid_[c + s]
                    )
                    {
                        all = false;
                    }
                }
                interior_[c] = all;
            }
        }
    }
}


void Foam::freeSurface::update
(
    const picinParticles& particles,
    const scalarField& cellFraction,
    const faceVelocity* U
)
{
    cellFraction_ = &cellFraction;
    nPerCell_ = particles.particlesPerCell();

    // Particle volume fraction: the deposit, per particle volume, relative
    // to the fluid part of cut cells
    alpha_ = 0;
    const DynamicList<point>& x = particles.x();
    const DynamicList<label>& pc = particles.cell();
    const kernelStencil k(stencil(cellFraction));
    scalar* a = alpha_.data();
    const label np = x.size();
    for (label i = 0; i < np; ++i)
    {
        deposit(k, x[i], pc[i], 1, a);
    }
    const scalar vp = 1.0/nPerCell_;
    bool anyCut = false;
    forAll(alpha_, c)
    {
        const scalar f = cellFraction[c];
        alpha_[c] *= (f < 1 ? vp/max(f, SMALL) : vp);
        if (f > 0 && f < 1) anyCut = true;
    }

    levelSetCells();
    if (anyCut)
    {
        extendLevelSet(U);
    }
    markLiquid();
}


template<class CellValue>
Foam::scalar Foam::freeSurface::columnSum
(
    const point& p,
    const direction up,
    const CellValue& value,
    const bool findTop
) const
{
    const labelVector n(grid_.n());
    const scalar zLo = grid_.origin()[up];
    const scalar hUp = grid_.spacing()[up];

    // The lower column and the fractions per direction
    scalar fk[3] = {0, 0, 0};
    const labelVector b(grid_.ijk(cellStencil_.locate(p, fk)));
    vector f(Zero);
    for (label k = 0; k < cellStencil_.nDim(); ++k)
    {
        f[cellStencil_.dim(k)] = fk[k];
    }

    // Horizontal directions: multilinear weights of the 1, 2 or 4 columns
    scalar sum = 0;
    const label m0 = (up == 0 ? 1 : 0);
    const label m1 = (up == 2 ? 1 : 2);
    const label c0 = grid_.solved(m0) ? 1 : 0;
    const label c1 = grid_.solved(m1) && m1 != m0 ? 1 : 0;
    for (label j = 0; j <= c1; ++j)
    {
        for (label i = 0; i <= c0; ++i)
        {
            scalar w = 1;
            labelVector c(b);
            if (c0) { w *= i ? f[m0] : 1 - f[m0]; c[m0] += i; }
            if (c1) { w *= j ? f[m1] : 1 - f[m1]; c[m1] += j; }
            if (w <= 0) continue;
            // The highest interior cell of the column (-1: none, or not
            // asked for)
            label top = -1;
            if (findTop)
            {
                for (c[up] = n[up] - 1; c[up] >= 0 && top < 0; --c[up])
                {
                    if (interior_[grid_.index(c)]) top = c[up];
                }
            }
            scalar col = 0;
            for (c[up] = 0; c[up] < n[up]; ++c[up])
            {
                const label idx = grid_.index(c);
                if (grid_.cellLabel(idx) < 0) continue;
                col += value(idx, zLo + (c[up] + 0.5)*hUp, c[up] < top);
            }
            sum += w*col;
        }
    }
    return sum;
}


Foam::scalar Foam::freeSurface::columnDepth
(
    const point& p,
    const direction up,
    const bool particleVolume
) const
{
    const scalarField* cf = cellFraction_;
    const scalar hUp = grid_.spacing()[up];
    return columnSum
    (
        p,
        up,
        [&](const label idx, const scalar, const bool underInterior)
        {
            const scalar fr = cf ? (*cf)[idx] : 1;
            if (particleVolume)
            {
                return fr*alpha_[idx]*hUp;
            }
            // Under the column's highest interior cell a cell is water, as
            // a wetted-length gauge sees it, whatever its particles say: a
            // cell short of particles there (not interior, its clipped
            // alpha below 1) made single-step dips of up to 0.6 of a cell
            // in the gauges over the Ohyama bar's crest
            return
                (interior_[idx] || underInterior)
              ? fr*hUp
              : fr*min(max(alpha_[idx], scalar(0)), scalar(1))*hUp;
        },
        !particleVolume
    );
}


Foam::scalar Foam::freeSurface::columnSolid
(
    const point& p,
    const direction up,
    const scalar below
) const
{
    if (!cellFraction_)
    {
        return 0;
    }
    const scalarField& cf = *cellFraction_;
    const scalar hUp = grid_.spacing()[up];
    return columnSum
    (
        p,
        up,
        [&](const label idx, const scalar z, const bool)
        {
            return z < below ? (1 - cf[idx])*hUp : scalar(0);
        },
        false
    );
}


void Foam::freeSurface::writeAlpha(volScalarField& alpha) const
{
    scalarField& a = alpha.primitiveFieldRef();
    // Interior liquid cells are full; elsewhere the particle volume
    // fraction, clipped. (Particle-density noise inside the liquid would
    // otherwise show as a volume deficit once clipped.)
    forAll(a, celli)
    {
        const label c = grid_.cellIndex(celli);
        a[celli] =
            interior_[c]
          ? scalar(1)
          : min(max(alpha_[c], scalar(0)), scalar(1));
        if (alpha_[c] > 0 && cellFraction_ && (*cellFraction_)[c] < 1)
        {
            // Water volume of a cut cell, relative to the whole cell
            a[celli] *= (*cellFraction_)[c];
        }
    }
    alpha.correctBoundaryConditions();
}


Foam::scalar Foam::freeSurface::enclosedVolume() const
{
    const scalar h = cmptMin(grid_.spacing());
    scalar v = 0;
    forAll(phi_, c)
    {
        const scalar f = cellFraction_ ? (*cellFraction_)[c] : scalar(1);
        if (f <= 0) continue;
        v += f*min(max(0.5 - phi_[c]/h, scalar(0)), scalar(1));
    }
    return returnReduce(v, sumOp<scalar>())*grid_.cellVolume();
}


// ************************************************************************* //
