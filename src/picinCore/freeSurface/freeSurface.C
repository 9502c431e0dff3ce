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

// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::freeSurface::keywords()
{
    return wordList({"thetaMin", "invertKernel"});
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::freeSurface::freeSurface(const uniformGrid& grid, const dictionary& dict)
:
    grid_(grid),
    thetaMin_(dict.getOrDefault<scalar>("thetaMin", 0.01)),
    invertKernel_(dict.getOrDefault<bool>("invertKernel", true)),
    alpha_(grid.nIndex(), 0),
    phi_(grid.nIndex(), 0),
    liquid_(grid.nIndex(), false),
    interior_(grid.nIndex(), false),
    nLiquid_(0),
    cellFraction_(nullptr)
{
    if (thetaMin_ <= 0 || thetaMin_ > 0.5)
    {
        FatalIOErrorInFunction(dict)
            << "thetaMin " << thetaMin_ << " out of range (0, 0.5]"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::freeSurface::update
(
    const picinParticles& particles,
    const scalarField& cellFraction,
    const faceVelocity* U
)
{
    const labelVector n(grid_.n());
    const label sx = 1, sy = n.x(), sz = n.x()*n.y();
    const scalar vp = 1.0/particles.particlesPerCell();
    const labelList& cells = grid_.cellLabels();

    // Multilinear deposit on the cell centres; weight that would land on a
    // cell that does not exist, or lies wholly in a solid (a paddle moving
    // through the grid), goes to the particle's own cell: next to a wall
    // on a grid line a regular lattice then still gives alpha = 1
    const label nDim = grid_.nDim();
    label dims[3] = {0, 1, 2};
    {
        label k = 0;
        for (direction d = 0; d < 3; ++d) if (grid_.solved(d)) dims[k++] = d;
    }
    const label stride[3] = {sx, sy, sz};
    const label nC = nDim == 3 ? 8 : 4;
    label off[8];
    for (label ci = 0; ci < nC; ++ci)
    {
        off[ci] =
            (ci & 1)*stride[dims[0]] + ((ci >> 1) & 1)*stride[dims[1]]
          + (nDim == 3 ? ((ci >> 2) & 1)*stride[dims[2]] : 0);
    }
    const point o(grid_.localOrigin());
    const vector& rh = grid_.rSpacing();

    alpha_ = 0;
    const DynamicList<point>& x = particles.x();
    const DynamicList<label>& pc = particles.cell();
    scalar w[8];
    forAll(x, i)
    {
        scalar f[3] = {0, 0, 0};
        label base = 0;
        for (label k = 0; k < nDim; ++k)
        {
            const label e = dims[k];
            const scalar se = (x[i][e] - o[e])*rh[e] - 0.5;
            const label nMax = n[e] - 2;
            label b = label(floor(se));
            b = b < 0 ? 0 : (b > nMax ? nMax : b);
            const scalar fe = se - b;
            f[k] = fe < 0 ? 0 : (fe > 1 ? 1 : fe);
            base += b*stride[e];
        }
        uniformGrid::multilinearWeights(nDim, f, w);
        scalar lost = 0;
        for (label ci = 0; ci < nC; ++ci)
        {
            const label idx = base + off[ci];
            if (cells[idx] >= 0 && cellFraction[idx] > 0)
            {
                alpha_[idx] += w[ci];
            }
            else
            {
                lost += w[ci];
            }
        }
        if (lost > 0)
        {
            alpha_[pc[i]] += lost;
        }
    }

    cellFraction_ = &cellFraction;
    const scalar h = cmptMin(grid_.spacing());
    nLiquid_ = 0;
    bool anyCut = false;
    forAll(alpha_, c)
    {
        const scalar f = cellFraction[c];
        alpha_[c] *= (f < 1 ? vp/max(f, 1e-3) : vp);
        phi_[c] = levelSet(alpha_[c], h);
        if (f < 1 && f > 0) anyCut = true;
    }

    // Cut cells (0 < f < 1): the kernel does not see their fluid part
    // well (the centre may lie in the solid), so they take the level set
    // of their uncut neighbours, weighted by the open fraction of the face
    // between them
    if (anyCut && U)
    {
        forAll(alpha_, c)
        {
            const scalar f = cellFraction[c];
            if (!(f < 1 && f > 0)) continue;
            const labelVector ijk(grid_.ijk(c));
            scalar sw = 0, sphi = 0;
            for (direction d = 0; d < 3; ++d)
            {
                if (!grid_.solved(d)) continue;
                const label s = d == 0 ? sx : (d == 1 ? sy : sz);
                const scalarField& A = U->open(d);
                // Low neighbour through face (ijk), high through ijk + e_d
                if (ijk[d] > 0 && cellFraction[c - s] >= 1)
                {
                    const scalar w = A[grid_.faceIndex(d, ijk)];
                    sw += w;
                    sphi += w*phi_[c - s];
                }
                if (ijk[d] < n[d] - 1 && cellFraction[c + s] >= 1)
                {
                    labelVector hi(ijk);
                    hi[d] += 1;
                    const scalar w = A[grid_.faceIndex(d, hi)];
                    sw += w;
                    sphi += w*phi_[c + s];
                }
            }
            if (sw > 0)
            {
                phi_[c] = sphi/sw;
            }
        }
    }

    forAll(alpha_, c)
    {
        liquid_[c] = cellFraction[c] > 0 && phi_[c] < 0;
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
                if (!liquid_[c] || cellFraction[c] < 1) continue;
                bool all = true;
                for (direction d = 0; d < 3 && all; ++d)
                {
                    if (!grid_.solved(d)) continue;
                    const label s = d == 0 ? sx : (d == 1 ? sy : sz);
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


Foam::scalar Foam::freeSurface::columnDepth
(
    const point& p,
    const direction up,
    const bool particleVolume
) const
{
    const labelVector n(grid_.n());
    const scalar hUp = grid_.spacing()[up];

    labelVector b;
    vector f;
    grid_.cellStencil(p, b, f);

    // Horizontal directions: multilinear weights of the 1, 2 or 4 columns
    scalar depth = 0;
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
            scalar col = 0;
            for (c[up] = 0; c[up] < n[up]; ++c[up])
            {
                const label idx = grid_.index(c);
                if (grid_.cellLabel(idx) < 0) continue;
                const scalar fr = cellFraction_ ? (*cellFraction_)[idx] : 1;
                if (particleVolume)
                {
                    col += fr*alpha_[idx];
                }
                else
                {
                    col +=
                        interior_[idx]
                      ? fr
                      : fr*min(max(alpha_[idx], scalar(0)), scalar(1));
                }
            }
            depth += w*col*hUp;
        }
    }
    return depth;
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
