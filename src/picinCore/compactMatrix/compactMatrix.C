/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "compactMatrix.H"
#include "lduPrimitiveMesh.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::solverPerformance Foam::compactMatrix::solve
(
    const word& name,
    labelList& lower,
    labelList& upper,
    scalarField& coeff,
    const scalarField& diag,
    const scalarField& b,
    scalarField& x,
    const dictionary& settings
)
{
    lduPrimitiveMesh rows(diag.size(), lower, upper, Pstream::worldComm, true);
    lduMatrix matrix(rows);
    matrix.diag() = diag;
    matrix.upper().transfer(coeff);

    const FieldField<Field, scalar> noCoeffs(0);
    const lduInterfaceFieldPtrsList noInterfaces(0);
    const solverPerformance perf =
        lduMatrix::solver::New
        (
            name, matrix, noCoeffs, noCoeffs, noInterfaces, settings
        )->solve(x, b);
    if (lduMatrix::debug || solverPerformance::debug)
    {
        perf.print(Info.masterStream(Pstream::worldComm));
    }
    return perf;
}


// ************************************************************************* //
