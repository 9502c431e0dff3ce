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


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::picinModel::readActiveWindow
(
    const dictionary& dict,
    const bool allowWindow,
    const string& why
)
{
    const word control(dict.getOrDefault<word>("executeControl", "timeStep"));
    const label interval(dict.getOrDefault<label>("executeInterval", 1));
    if (control != "timeStep" || interval != 1)
    {
        FatalIOErrorInFunction(dict)
            << "executeControl " << control << ", executeInterval "
            << interval << ": " << dict.dictName() << " acts inside every"
            << " time step of the solver and cannot skip steps" << nl
            << "    Remove executeControl and executeInterval (timeStart and"
            << " timeEnd set when it acts)" << exit(FatalIOError);
    }

    if (!allowWindow)
    {
        for (const word key : {"timeStart", "timeEnd"})
        {
            if (dict.found(key))
            {
                FatalIOErrorInFunction(dict)
                    << key << " is not used by " << dict.dictName() << ": "
                    << why.c_str() << exit(FatalIOError);
            }
        }
        return;
    }

    timeStart_ = dict.getOrDefault<scalar>("timeStart", -GREAT);
    timeEnd_ = dict.getOrDefault<scalar>("timeEnd", GREAT);
    if (timeEnd_ < timeStart_)
    {
        FatalIOErrorInFunction(dict)
            << "timeEnd " << timeEnd_ << " is before timeStart " << timeStart_
            << exit(FatalIOError);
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
