/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::compactMatrix

Description
    A symmetric system on a subset of unknowns (the liquid cells of the
    pressure and density solves, the liquid faces of the implicit viscous
    term), solved with OpenFOAM's lduMatrix solvers on an lduPrimitiveMesh
    of its own: rows 0 .. nRows - 1, couplings (lower[i], upper[i]) in
    upper-triangular order with off-diagonal coefficient coeff[i].

    The one place that builds such a matrix (pressureProjection::solveLiquid
    and viscousDiffusion both solve through it). Serial: no interfaces.

SourceFiles
    compactMatrix.C

\*---------------------------------------------------------------------------*/

#ifndef compactMatrix_H
#define compactMatrix_H

#include "lduMatrix.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class compactMatrix Declaration
\*---------------------------------------------------------------------------*/

class compactMatrix
{
public:

    //- Solve diag x + sum coeff x_nb = b for x (x holds the initial
    //  guess) with the solver of settings; lower, upper and coeff are
    //  taken over
    static solverPerformance solve
    (
        const word& name,
        labelList& lower,
        labelList& upper,
        scalarField& coeff,
        const scalarField& diag,
        const scalarField& b,
        scalarField& x,
        const dictionary& settings
    );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
