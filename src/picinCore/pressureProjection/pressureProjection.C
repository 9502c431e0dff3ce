/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "pressureProjection.H"
#include "compactMatrix.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    //- Relative tolerance of the density correction's solve when
    //  fvSolution has no entry for q: a correction relaxed by a few percent
    //  per step needs no tighter solve
    static const scalar densityRelTol = 0.05;
}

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


void Foam::pressureProjection::assemble
(
    fvScalarMatrix& eqn,
    const faceVelocity& U,
    const freeSurface& surface,
    const bool openDirichlet
) const
{
    const fvMesh& mesh = grid_.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const List<bool>& liquid = surface.liquid();
    const vector& rh = grid_.rSpacing();

    scalarField& diag = eqn.diag();
    scalarField& upper = eqn.upper();
    diag = 0;
    upper = 0;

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
            // Ghost fluid: p = 0 at the fraction theta towards the air
            diag[own[facei]] += c/surface.theta(o, n);
        }
        else if (ln)
        {
            diag[nei[facei]] += c/surface.theta(n, o);
        }
    }

    // Open patches: p = 0 at the face, half a cell from the centre
    const boundaryConditions& bcs = U.solids().boundaries();
    for (direction d = 0; d < 3 && openDirichlet; ++d)
    {
        const labelList& faces = bcs.openFaces(d);
        const labelList& cells = bcs.openCells(d);
        forAll(faces, i)
        {
            if (liquid[cells[i]])
            {
                diag[grid_.cellLabel(cells[i])] +=
                    2*U.open(d)[faces[i]]*sqr(rh[d]);
            }
        }
    }

    // Unknowns outside the liquid (and liquid cells without any open face)
    // are fixed at zero by a unit diagonal
    forAll(diag, celli)
    {
        if (!liquid[grid_.cellIndex(celli)] || diag[celli] <= 0)
        {
            diag[celli] = 1;
            eqn.source()[celli] = 0;
        }
    }
}


Foam::solverPerformance Foam::pressureProjection::solveLiquid
(
    fvScalarMatrix& eqn,
    const dictionary& settings
) const
{
    volScalarField& psi = const_cast<volScalarField&>(eqn.psi());
    scalarField& x = psi.primitiveFieldRef();
    const scalarField& diag = eqn.diag();
    const scalarField& upper = eqn.upper();
    const scalarField& source = eqn.source();
    const labelUList& own = eqn.lduAddr().lowerAddr();
    const labelUList& nei = eqn.lduAddr().upperAddr();

    // The coupled rows (the liquid cells with a liquid neighbour), in mesh
    // order so that the faces stay in upper-triangular order
    compact_.setSize(diag.size());
    compact_ = -1;
    label nFaces = 0;
    forAll(upper, facei)
    {
        if (upper[facei] != 0)
        {
            compact_[own[facei]] = 0;
            compact_[nei[facei]] = 0;
            ++nFaces;
        }
    }
    label nRows = 0;
    forAll(compact_, celli)
    {
        if (compact_[celli] == 0)
        {
            compact_[celli] = nRows++;
        }
        else
        {
            // A row of its own (air, solid, a liquid cell among air): one
            // equation, solved as it stands
            x[celli] = source[celli]/diag[celli];
        }
    }

    labelList lower(nFaces);
    labelList upperAddr(nFaces);
    scalarField coeffs(nFaces);
    nFaces = 0;
    forAll(upper, facei)
    {
        if (upper[facei] != 0)
        {
            lower[nFaces] = compact_[own[facei]];
            upperAddr[nFaces] = compact_[nei[facei]];
            coeffs[nFaces] = upper[facei];
            ++nFaces;
        }
    }

    scalarField d(nRows);
    scalarField b(nRows);
    scalarField xc(nRows);
    forAll(compact_, celli)
    {
        const label r = compact_[celli];
        if (r >= 0)
        {
            d[r] = diag[celli];
            b[r] = source[celli];
            xc[r] = x[celli];
        }
    }
    const solverPerformance perf = compactMatrix::solve
    (
        psi.name(), lower, upperAddr, coeffs, d, b, xc, settings
    );

    forAll(compact_, celli)
    {
        const label r = compact_[celli];
        if (r >= 0) x[celli] = xc[r];
    }
    psi.correctBoundaryConditions();
    return perf;
}


Foam::solverPerformance Foam::pressureProjection::solveMatrix
(
    fvScalarMatrix& eqn,
    const volScalarField& psi,
    const word& fallback,
    const scalar minRelTol
) const
{
    const fvMesh& mesh = grid_.mesh();

    // Solver settings in system/fvSolution: those of psi, else fallback
    // (picinFoam's p), else p_rgh (an interFoam case)
    const dictionary& solvers = mesh.solutionDict().subDict("solvers");
    word solverName(psi.name());
    dictionary settings;
    if (solvers.found(solverName))
    {
        settings = mesh.solverDict(solverName);
    }
    else
    {
        if (solvers.found(fallback)) solverName = fallback;
        else if (solvers.found("p_rgh")) solverName = "p_rgh";
        settings = mesh.solverDict(solverName);
        if (minRelTol > 0)
        {
            settings.set
            (
                "relTol",
                max(settings.getOrDefault<scalar>("relTol", 0), minRelTol)
            );
        }
    }
    solverPerformance perf =
        settings.get<word>("solver") == "GAMG" || Pstream::parRun()
      ? eqn.solve(settings)
      : solveLiquid(eqn, settings);

    if
    (
        !std::isfinite(perf.initialResidual())
     || !std::isfinite(gSum(psi.primitiveField()))
    )
    {
        FatalErrorInFunction
            << "The solution of " << psi.name() << " is not finite (initial"
            << " residual " << perf.initialResidual() << ") at time "
            << mesh.time().timeName() << nl
            << "    The solution has diverged: reduce maxCo or maxDeltaT in"
            << " system/controlDict" << exit(FatalError);
    }
    return perf;
}


void Foam::pressureProjection::correctFaces
(
    faceVelocity& U,
    const freeSurface& surface,
    const volScalarField& psi,
    const scalar factor,
    const bool openDirichlet
)
{
    const List<bool>& liquid = surface.liquid();
    const vector& rh = grid_.rSpacing();

    // Structured values; zero outside the liquid
    const scalarField& pi = psi.primitiveField();
    forAll(pS_, c)
    {
        const label celli = grid_.cellLabel(c);
        pS_[c] = (celli >= 0 && liquid[c]) ? pi[celli] : 0;
    }

    // u -= factor grad(psi) on open faces next to liquid, ghost fluid at
    // the surface
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;
        scalarField& u = U.u(d);
        List<bool>& valid = U.valid(d);
        const scalarField& A = U.open(d);
        const labelVector nf(grid_.nFaces(d));
        const label cs = grid_.cellStride(d);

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

            scalar grad;
            if (lLo && lHi)
            {
                grad = (pS_[hi] - pS_[lo])*rh[d];
            }
            else if (lLo)
            {
                grad = -pS_[lo]*rh[d]/surface.theta(lo, hi);
            }
            else
            {
                grad = pS_[hi]*rh[d]/surface.theta(hi, lo);
            }
            u[idx] -= factor*grad;
            valid[idx] = true;
        }
    }

    // Open faces next to liquid: psi = 0 at the face
    const boundaryConditions& bcs = U.solids().boundaries();
    for (direction d = 0; d < 3 && openDirichlet; ++d)
    {
        const labelList& faces = bcs.openFaces(d);
        const labelList& cells = bcs.openCells(d);
        const List<bool>& upper = bcs.openUpper(d);
        scalarField& u = U.u(d);
        forAll(faces, i)
        {
            if (!liquid[cells[i]]) continue;
            const scalar grad = 2*pS_[cells[i]]*rh[d];
            u[faces[i]] -= factor*(upper[i] ? -grad : grad);
            U.valid(d)[faces[i]] = true;
        }
    }
}


void Foam::pressureProjection::liquidSource
(
    const faceVelocity& U,
    const freeSurface& surface,
    const scalar rho,
    const scalar dt,
    scalarField& source
)
{
    const List<bool>& liquid = surface.liquid();
    divergence(U, div_);
    const scalar rhoByDt = rho/dt;
    forAll(source, celli)
    {
        const label c = grid_.cellIndex(celli);
        source[celli] = liquid[c] ? -rhoByDt*div_[c] : 0;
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
    fvScalarMatrix pEqn(p, p.dimensions()/dimArea);
    liquidSource(U, surface, rho, dt, pEqn.source());
    assemble(pEqn, U, surface);

    const solverPerformance perf = solveMatrix(pEqn, p, "p");

    correctFaces(U, surface, p, dt/rho);

    return perf;
}


Foam::solverPerformance Foam::pressureProjection::solveDensity
(
    faceVelocity& D,
    const freeSurface& surface,
    volScalarField& q,
    const scalar relax,
    const scalar maxShift
)
{
    // Laplacian(q) = relax (alpha - 1) in the liquid, q = 0 at the surface:
    // the displacement grad(q) spreads overfull cells and fills depleted
    // ones (Kugelstadt et al. 2019). Surface cells are only relieved of
    // excess: their partial filling is the surface itself.
    const List<bool>& liquid = surface.liquid();
    const List<bool>& interior = surface.interior();
    const scalarField& alpha = surface.alpha();

    const faceVelocity& U = D;
    const List<bool>& nearSolid = surface.nearSolid();
    const scalar nPerCell = surface.particlesPerCell();
    fvScalarMatrix qEqn(q, q.dimensions()/dimArea);
    scalarField& source = qEqn.source();
    forAll(source, celli)
    {
        const label c = grid_.cellIndex(celli);
        scalar s = 0;
        if (nearSolid.size() && nearSolid[c])
        {
            // Cut cells, and the cells whose kernel reaches into one: a
            // uniform filling does not give alpha = 1 there, so the density
            // is taken against the reference filling, and only its excess
            // is relieved: filling up would pump particles against the
            // solid. (Left alone, the particles the paddle overtakes piled
            // up at its face in a layer that grew with every stroke, and
            // the level fell.)
            //
            // A cut cell holds a whole number of particles, not f N: the
            // excess of up to one particle is that rounding, not a
            // compression, and relieving it only pushes the particle to a
            // neighbour and back (still water over a 1:20 slope stirred at
            // 1 cm/s). So one particle's volume of excess is let be.
            const scalar f = U.cellFraction()[c];
            const scalar ref = surface.reference(c);
            if (f > 0 && liquid[c] && ref > SMALL)
            {
                const scalar slack = f < 1 ? 1/(nPerCell*f*ref) : 0;
                s = max(alpha[c]/ref - 1 - slack, scalar(0));
            }
        }
        else if (interior[c])
        {
            s = alpha[c] - 1;
        }
        else if (liquid[c])
        {
            s = max(alpha[c] - 1, scalar(0));
        }
        source[celli] = -relax*s;
    }
    // The open patches are walls for the particles' spreading: nothing
    // is pushed out through them
    assemble(qEqn, D, surface, false);

    // A correction needs no tight convergence: unless fvSolution has an
    // entry for q, the settings of p with relTol densityRelTol. On the
    // liquid rows like p: tutorials/damBreak spent more on this solve over
    // the whole mesh than on the pressure
    const solverPerformance perf =
        solveMatrix(qEqn, q, "p", densityRelTol);

    // D holds the displacement grad(q): u - (-1) grad(q) from zero
    for (direction d = 0; d < 3; ++d)
    {
        D.u(d) = 0;
    }
    correctFaces(D, surface, q, -1, false);

    // At most maxShift cells per correction
    for (direction d = 0; d < 3; ++d)
    {
        const scalar dMax = maxShift*grid_.spacing()[d];
        scalarField& dd = D.u(d);
        forAll(dd, idx)
        {
            dd[idx] = min(max(dd[idx], -dMax), dMax);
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
