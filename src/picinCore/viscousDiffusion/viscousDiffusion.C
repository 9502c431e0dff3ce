/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "viscousDiffusion.H"
#include "compactMatrix.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::viscousDiffusion::scheme>
Foam::viscousDiffusion::schemeNames
({
    { scheme::EXPLICIT, "explicit" },
    { scheme::IMPLICIT, "implicit" },
    { scheme::AUTO, "auto" },
});


namespace Foam
{
    //- Explicit sub-steps up to which the automatic choice stays explicit:
    //  about where the sub-steps cost as much as one implicit solve per
    //  component (applications/test/viscosity's 3D shear decay); the solve
    //  grows as the square root of the sub-steps, the sub-steps linearly,
    //  and the sub-stepped scheme is the more accurate in time
    static const label maxAutoSubSteps = 32;

    //- Tolerance of the implicit solve without an fvSolution entry for U:
    //  the velocities are of order 1 m/s, so 1e-10 m/s is round-off next
    //  to the step's change
    static const scalar implicitTolerance = 1e-10;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscousDiffusion::viscousDiffusion
(
    const uniformGrid& grid,
    const dictionaryReader& dict
)
:
    grid_(grid),
    scheme_(dict.getOrDefault("viscousScheme", schemeNames, scheme::AUTO)),
    nImplicit_(0),
    nExplicit_(0)
{
    const dictionary& solvers =
        grid.mesh().solutionDict().subDict("solvers");
    if (solvers.found("U"))
    {
        settings_ = grid.mesh().solverDict("U");
    }
    else
    {
        settings_.add("solver", "PCG");
        settings_.add("preconditioner", "DIC");
        settings_.add("tolerance", implicitTolerance);
        settings_.add("relTol", 0);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::viscousDiffusion::explicitSubSteps
(
    const scalar nu,
    const scalar dt
) const
{
    // The same bound as faceVelocity::diffuse: nu dts sum(2/h^2) <= 1/2
    const vector& h = grid_.spacing();
    scalar rate = 0;
    for (direction e = 0; e < 3; ++e)
    {
        if (grid_.solved(e)) rate += 2/sqr(h[e]);
    }
    return max(label(1), label(ceil(2*nu*dt*rate)));
}


Foam::solverPerformance Foam::viscousDiffusion::solveImplicit
(
    faceVelocity& U,
    const direction d,
    const scalar nu,
    const scalar dt
) const
{
    scalarField& u = U.u(d);
    const List<bool>& valid = U.valid(d);
    const labelVector nf(grid_.nFaces(d));
    const label stride[3] = {1, nf.x(), nf.x()*nf.y()};
    const vector& rh = grid_.rSpacing();

    // Rows: the valid faces, in index order
    labelList row(u.size(), -1);
    label nRows = 0;
    forAll(valid, idx)
    {
        if (valid[idx]) row[idx] = nRows++;
    }

    // Couplings to the next valid face in each direction, in index order
    // of the lower face and then of the upper (upper-triangular order)
    DynamicList<label> lower(nRows*grid_.nDim());
    DynamicList<label> upper(nRows*grid_.nDim());
    DynamicList<scalar> coeff(nRows*grid_.nDim());
    scalarField diag(nRows, 1);
    labelVector c(Zero);
    label idx = 0;
    for (c.z() = 0; c.z() < nf.z(); ++c.z())
    {
        for (c.y() = 0; c.y() < nf.y(); ++c.y())
        {
            for (c.x() = 0; c.x() < nf.x(); ++c.x(), ++idx)
            {
                if (!valid[idx]) continue;
                for (direction e = 0; e < 3; ++e)
                {
                    if (!grid_.solved(e) || c[e] == nf[e] - 1) continue;
                    const label nb = idx + stride[e];
                    if (!valid[nb]) continue;
                    const scalar a = nu*dt*sqr(rh[e]);
                    lower.append(row[idx]);
                    upper.append(row[nb]);
                    coeff.append(-a);
                    diag[row[idx]] += a;
                    diag[row[nb]] += a;
                }
            }
        }
    }

    scalarField b(nRows);
    forAll(row, i)
    {
        if (row[i] >= 0) b[row[i]] = u[i];
    }

    // noSlip and moving walls: the wall's velocity half a cell away, as in
    // faceVelocity::diffuse (a slip wall adds nothing)
    const boundaryConditions& bcs = U.solids().boundaries();
    const labelList& wf = bcs.wallFaces(d);
    const scalarField& wc = bcs.wallCoeffs(d);
    const scalarField& ws = bcs.wallSources(d);
    forAll(wf, i)
    {
        const label r = row[wf[i]];
        if (r >= 0)
        {
            diag[r] += nu*dt*wc[i];
            b[r] += nu*dt*ws[i];
        }
    }
    scalarField x(b);

    labelList lo;
    labelList up;
    scalarField cf;
    lo.transfer(lower);
    up.transfer(upper);
    cf.transfer(coeff);
    const solverPerformance perf = compactMatrix::solve
    (
        "U" + word(vector::componentNames[d]), lo, up, cf, diag, b, x,
        settings_
    );

    forAll(row, i)
    {
        if (row[i] >= 0) u[i] = x[row[i]];
    }
    return perf;
}


void Foam::viscousDiffusion::apply
(
    faceVelocity& U,
    const scalar nu,
    const scalar dt
)
{
    if (nu <= 0) return;

    const bool implicit =
        scheme_ == scheme::IMPLICIT
     || (scheme_ == scheme::AUTO && explicitSubSteps(nu, dt) > maxAutoSubSteps);

    if (!implicit)
    {
        U.diffuse(nu, dt);
        ++nExplicit_;
        return;
    }
    for (direction d = 0; d < 3; ++d)
    {
        if (grid_.solved(d))
        {
            solveImplicit(U, d, nu, dt);
        }
    }
    ++nImplicit_;
}


// ************************************************************************* //
