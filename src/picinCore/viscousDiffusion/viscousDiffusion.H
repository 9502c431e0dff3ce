/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::viscousDiffusion

Description
    The viscous term of the liquid, du/dt = nu laplacian(u), on the face
    velocities of the liquid (the valid faces; a face next to an invalid
    one sees no flux across that side, as at the free surface), each
    velocity component on its own staggered lattice. At noSlip and moving
    walls (boundaryConditions) the wall's velocity is the value half a cell
    from the tangential faces next to it, in both schemes.

    Two schemes:
    - explicit: faceVelocity::diffuse, forward Euler in as many sub-steps
      as keep nu dts sum(2/h^2) <= 1/2;
    - implicit: backward Euler, (1 - nu dt L) u' = u, one symmetric
      solve per component on the valid faces (an lduMatrix of their own,
      solved by the settings of U in system/fvSolution, else PCG with DIC
      to a tolerance of 1e-10).
    `auto` (the default) takes the explicit scheme up to 32 sub-steps and
    the implicit one beyond: on the 3D shear decay of
    applications/test/viscosity (nu = 1 m2/s, 0.025 m cells, 0.002 s
    steps: 39 sub-steps) both cost the same, and with water's
    nu = 1e-6 m2/s the explicit step is a single sweep, far cheaper than
    any solve.

    Cost: nothing when nu = 0. The implicit scheme builds its addressing
    every step (it follows the valid faces).

Usage
    In constant/picinProperties:
    \table
        Property        | Description                      | Required | Default
        viscousScheme   | explicit, implicit or auto       | no       | auto
    \endtable

SourceFiles
    viscousDiffusion.C

\*---------------------------------------------------------------------------*/

#ifndef viscousDiffusion_H
#define viscousDiffusion_H

#include "faceVelocity.H"
#include "Enum.H"
#include "dictionaryReader.H"
#include "solverPerformance.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class viscousDiffusion Declaration
\*---------------------------------------------------------------------------*/

class viscousDiffusion
{
public:

    //- The time schemes
    enum class scheme { EXPLICIT, IMPLICIT, AUTO };

    static const Enum<scheme> schemeNames;


private:

    // Private Data

        const uniformGrid& grid_;

        //- The chosen scheme
        scheme scheme_;

        //- Solver settings of the implicit solve
        dictionary settings_;

        //- Implicit solves and explicit steps taken (for the log)
        label nImplicit_;
        label nExplicit_;


    // Private Member Functions

        //- Explicit sub-steps the step dt needs at viscosity nu
        label explicitSubSteps(const scalar nu, const scalar dt) const;

        //- Backward Euler on the valid faces of direction d
        solverPerformance solveImplicit
        (
            faceVelocity& U,
            const direction d,
            const scalar nu,
            const scalar dt
        ) const;


public:

    // Constructors

        //- From constant/picinProperties and system/fvSolution
        viscousDiffusion(const uniformGrid& grid, const dictionaryReader& dict);


    // Member Functions

        //- Apply the viscous term over dt
        void apply(faceVelocity& U, const scalar nu, const scalar dt);

        scheme schemeType() const { return scheme_; }
        label nImplicit() const { return nImplicit_; }
        label nExplicit() const { return nExplicit_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
