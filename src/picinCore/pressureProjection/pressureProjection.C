/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "pressureProjection.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::pressureProjection::pressureProjection(const uniformGrid& grid)
:
    grid_(grid),
    faceDir_(grid.mesh().nInternalFaces()),
    faceIdx_(grid.mesh().nInternalFaces()),
    pS_(grid.nIndex(), 0),
    div_(grid.nIndex(), 0)
{
    forAll(faceDir_, facei)
    {
        faceDir_[facei] = grid_.faceDir(facei);
        faceIdx_[facei] = grid_.faceIndexOf(facei);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pressureProjection::divergence
(
    const faceVelocity& U,
    scalarField& div
) const
{
    div.setSize(grid_.nIndex());
    div = 0;
    const labelVector n(grid_.n());
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;
        const scalarField& u = U.u(d);
        const scalarField& A = U.open(d);
        const scalarField& us = U.uSolid(d);
        const scalar rh = grid_.rSpacing()[d];
        const labelVector nf(grid_.nFaces(d));
        const label fs = (d == 0 ? 1 : (d == 1 ? nf.x() : nf.x()*nf.y()));

        for (label k = 0; k < n.z(); ++k)
        {
            for (label j = 0; j < n.y(); ++j)
            {
                for (label i = 0; i < n.x(); ++i)
                {
                    const label c = grid_.index(i, j, k);
                    const label lo = grid_.faceIndex(d, i, j, k);
                    const label hi = lo + fs;
                    div[c] +=
                        rh
                       *(
                            A[hi]*u[hi] + (1 - A[hi])*us[hi]
                          - A[lo]*u[lo] - (1 - A[lo])*us[lo]
                        );
                }
            }
        }
    }
}


Foam::solverPerformance Foam::pressureProjection::solve
(
    faceVelocity& U,
    const freeSurface& surface,
    volScalarField& p,
    const scalar rho,
    const scalar dt
)
{
    const fvMesh& mesh = grid_.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const List<bool>& liquid = surface.liquid();
    const vector& rh = grid_.rSpacing();

    divergence(U, div_);

    fvScalarMatrix pEqn(p, p.dimensions()/dimArea);
    scalarField& diag = pEqn.diag();
    scalarField& upper = pEqn.upper();
    scalarField& source = pEqn.source();
    diag = 0;
    upper = 0;
    source = 0;

    // Face couplings
    forAll(own, facei)
    {
        const label d = faceDir_[facei];
        const scalar A = U.open(d)[faceIdx_[facei]];
        if (A <= 0) continue;

        const label o = grid_.cellIndex(own[facei]);
        const label n = grid_.cellIndex(nei[facei]);
        const bool lo = liquid[o];
        const bool ln = liquid[n];
        const scalar c = A*sqr(rh[d]);

        if (lo && ln)
        {
            upper[facei] = -c;
            diag[own[facei]] += c;
            diag[nei[facei]] += c;
        }
        else if (lo)
        {
            diag[own[facei]] += c/surface.theta(o, n);
        }
        else if (ln)
        {
            diag[nei[facei]] += c/surface.theta(n, o);
        }
    }

    // Sources; p = 0 outside the liquid
    const scalar rhoByDt = rho/dt;
    forAll(diag, celli)
    {
        const label c = grid_.cellIndex(celli);
        if (liquid[c] && diag[celli] > 0)
        {
            source[celli] = -rhoByDt*div_[c];
        }
        else
        {
            diag[celli] = 1;
            source[celli] = 0;
        }
    }

    // Liquid cells whose every coupling was removed (e.g. a liquid cell
    // boxed in by walls) keep p = 0 by the unit diagonal above.

    // Solver settings of p in system/fvSolution; an interFoam case's p_rgh
    // settings are used when there are none for p
    const dictionary& solvers = mesh.solutionDict().subDict("solvers");
    const word solverName
    (
        !solvers.found(p.name()) && solvers.found("p_rgh")
      ? word("p_rgh")
      : p.name()
    );
    solverPerformance perf = pEqn.solve(mesh.solverDict(solverName));

    if (!std::isfinite(perf.initialResidual()) || !std::isfinite(gSum(p)))
    {
        FatalErrorInFunction
            << "The pressure solution is not finite (initial residual "
            << perf.initialResidual() << ")" << nl
            << "    The solution has diverged: reduce maxCo or maxDeltaT in"
            << " system/controlDict" << exit(FatalError);
    }

    // Structured pressure; zero outside the liquid
    const scalarField& pi = p.primitiveField();
    forAll(pS_, c)
    {
        const label celli = grid_.cellLabel(c);
        pS_[c] = (celli >= 0 && liquid[c]) ? pi[celli] : 0;
    }

    // Velocity correction on open faces next to liquid
    const labelVector n(grid_.n());
    const scalar dtByRho = dt/rho;
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;
        scalarField& u = U.u(d);
        List<bool>& valid = U.valid(d);
        const scalarField& A = U.open(d);
        const labelVector nf(grid_.nFaces(d));
        const label cs = (d == 0 ? 1 : (d == 1 ? n.x() : n.x()*n.y()));

        forAll(u, idx)
        {
            valid[idx] = false;
            if (A[idx] <= 0) continue;

            const labelVector f(grid_.faceIJK(d, idx));
            if (f[d] == 0 || f[d] == nf[d] - 1) continue;   // box boundary

            const label hi = grid_.index(f);
            const label lo = hi - cs;
            const bool lLo = liquid[lo];
            const bool lHi = liquid[hi];
            if (!lLo && !lHi) continue;

            scalar gradp;
            if (lLo && lHi)
            {
                gradp = (pS_[hi] - pS_[lo])*rh[d];
            }
            else if (lLo)
            {
                gradp = -pS_[lo]*rh[d]/surface.theta(lo, hi);
            }
            else
            {
                gradp = pS_[hi]*rh[d]/surface.theta(hi, lo);
            }
            u[idx] -= dtByRho*gradp;
            valid[idx] = true;
        }
    }

    return perf;
}


Foam::scalar Foam::pressureProjection::maxDivergence
(
    const faceVelocity& U,
    const freeSurface& surface
)
{
    divergence(U, div_);
    const List<bool>& liquid = surface.liquid();
    const scalar h = cmptMin(grid_.spacing());
    scalar m = 0;
    forAll(div_, c)
    {
        if (liquid[c]) m = max(m, mag(div_[c])*h);
    }
    return returnReduce(m, maxOp<scalar>());
}


// ************************************************************************* //
