/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "picinModel.H"
#include "picinSolver.H"

// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::picinModel::~picinModel()
{
    if (solver_)
    {
        solver_->removeModel(*this);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::picinModel::attach(picinSolver& solver)
{
    if (solver_)
    {
        solver_->removeModel(*this);
    }
    solver_ = &solver;
    solver.addModel(*this);
}


// ************************************************************************* //
