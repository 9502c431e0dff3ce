/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::pressureProjection

Description
    Pressure projection of the face velocities onto a divergence-free field
    in the liquid (Chorin splitting on the MAC grid), with

      - the pressure Poisson equation in every liquid cell
            sum_f A_f (p_i - p_nb)/(h_f^2 theta_f)
          = -(rho/dt) sum_f (+-)(A_f u*_f + (1 - A_f) u_solid,f)/h_f
        (Batty, Bertails & Bridson 2007 face weights A_f),
      - Dirichlet p = 0 on the free surface by the ghost-fluid method: a
        face from liquid cell i to air has p_nb = 0 at the fraction theta_f
        of the distance (Gibou et al. 2002), which adds to the diagonal only,
      - Dirichlet p = 0 on the faces of open patches (boundaryConditions):
        half a cell from the centre of the liquid cell inside, 2 A_f/h_f^2
        on its diagonal (the density correction's potential takes them as
        walls: no particle is pushed out),
      - air cells and cells outside the liquid fixed at p = 0.

    The matrix is an OpenFOAM fvScalarMatrix on the mesh's face addressing,
    symmetric positive definite, solved with the solver of p in
    system/fvSolution, so the log shows the usual residuals. GAMG solves it
    on the whole mesh; any other solver (PCG, PBiCGStab, smoothSolver) on
    the coupled liquid rows only, gathered into an lduMatrix of their own,
    the air and solid rows (diagonal only) solved as they stand: for a
    mostly dry domain PCG is the choice (the containment dike, 5% water:
    6.7 times less CPU than GAMG over the whole mesh), for a mostly wet one
    GAMG (tutorials/waveFlume/picinFoamShort to 3 s: 14.0 s of CPU with
    GAMG, 20.7 s with PCG).

    The velocity of every open face next to a liquid cell is then corrected,
        u_f = u*_f - (dt/rho)(p_hi - p_lo)/(h_f theta_f),
    and marked valid; the others are left to extrapolation.

SourceFiles
    pressureProjection.C

\*---------------------------------------------------------------------------*/

#ifndef pressureProjection_H
#define pressureProjection_H

#include "faceVelocity.H"
#include "freeSurface.H"
#include "fvMatrices.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class pressureProjection Declaration
\*---------------------------------------------------------------------------*/

class pressureProjection
{
    // Private Data

        const uniformGrid& grid_;

        //- Per internal mesh face: its direction and structured face index
        labelList faceDir_;
        labelList faceIdx_;

        //- Pressure per structured cell (0 outside the liquid)
        scalarField pS_;

        //- Divergence per structured cell of the last projection
        scalarField div_;

        //- Per mesh cell its row in the liquid-only matrix (-1: a row of
        //  its own)
        mutable labelList compact_;


public:

    // Constructors

        explicit pressureProjection(const uniformGrid& grid);


    // Member Functions

        //- Divergence of the face flux per structured cell
        void divergence(const faceVelocity& U, scalarField& div) const;

        //- The source of the pressure equation, -(rho/dt) div(u*) on the
        //  liquid rows, zero elsewhere (per mesh cell)
        void liquidSource
        (
            const faceVelocity& U,
            const freeSurface& surface,
            const scalar rho,
            const scalar dt,
            scalarField& source
        );

        //- The matrix of the Poisson equation on the liquid (couplings,
        //  ghost-fluid diagonal, unit rows outside); the source must be
        //  set before (it is zeroed outside the liquid)
        void assemble
        (
            fvScalarMatrix& eqn,
            const faceVelocity& U,
            const freeSurface& surface,
            const bool openDirichlet = true
        ) const;

        //- Solve the coupled rows only (the liquid with a liquid
        //  neighbour) with the solver of settings; every other row has its
        //  diagonal only and is solved as it stands. The air and the solid
        //  cost nothing: the containment dike at dx = 0.01 m is 5% liquid.
        //  Not for GAMG (its agglomeration lives on the mesh)
        solverPerformance solveLiquid
        (
            fvScalarMatrix& eqn,
            const dictionary& settings
        ) const;

        //- Solve with the settings of psi in fvSolution, else those of
        //  fallback (else p_rgh) with relTol at least minRelTol; on the
        //  liquid rows (solveLiquid) unless the solver is GAMG or the run
        //  parallel. FatalError on a non-finite solution
        solverPerformance solveMatrix
        (
            fvScalarMatrix& eqn,
            const volScalarField& psi,
            const word& fallback,
            const scalar minRelTol = 0
        ) const;

        //- u -= factor grad(psi) on the open faces next to liquid (ghost
        //  fluid at the surface; with openDirichlet psi = 0 on the faces
        //  of open patches as well); those faces become valid, others not
        void correctFaces
        (
            faceVelocity& U,
            const freeSurface& surface,
            const volScalarField& psi,
            const scalar factor,
            const bool openDirichlet = true
        );

        //- Assemble and solve for p, then correct U. Returns the solver
        //  performance.
        solverPerformance solve
        (
            faceVelocity& U,
            const freeSurface& surface,
            volScalarField& p,
            const scalar rho,
            const scalar dt
        );

        //- Particle density correction: solve Laplacian(q) = relax
        //  (alpha - 1) with q = 0 at the surface and put the displacement
        //  grad(q), at most maxShift cells, on the faces of D (valid next
        //  to liquid)
        solverPerformance solveDensity
        (
            faceVelocity& D,
            const freeSurface& surface,
            volScalarField& q,
            const scalar relax,
            const scalar maxShift
        );

        //- Largest |div u| h over liquid cells (after projection: ~ the
        //  solver tolerance)
        scalar maxDivergence
        (
            const faceVelocity& U,
            const freeSurface& surface
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
