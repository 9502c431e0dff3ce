/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Application
    Test-guard

Description
    The end-of-step guard (picinSolver::checkStep) on a case as picinFoam
    builds it, with one particle made what a diverged step leaves: a
    non-finite velocity (nan), or a velocity beyond the runaway limit
    (runaway: twice it). Prints "GUARD stopped: <message>" when the guard
    stops the step, "GUARD passed" when it lets it through; with "none"
    nothing is changed and the guard must pass.

    No honest case diverges on demand (a damBreak at a fixed deltaT of
    0.05 s, Courant 17, runs to the end with the warning), so the state a
    diverged step leaves is made here.

Usage
    Test-guard [-case dir] nan|runaway|none

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "picinSolver.H"

#include <limits>

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addArgument("what");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    picinSolver picin(runTime, mesh);
    const word what(args[1]);

    DynamicList<vector>& u = picin.particles().u();
    if (u.empty())
    {
        FatalErrorInFunction << "the case has no particles" << exit(FatalError);
    }
    // The particle in the middle of the list
    const label i = u.size()/2;
    if (what == "nan")
    {
        u[i].x() = std::numeric_limits<scalar>::quiet_NaN();
    }
    else if (what == "runaway")
    {
        u[i].x() = 2*picinSolver::runawayFactor*picin.velocityScale();
    }
    else if (what != "none")
    {
        FatalErrorInFunction
            << "unknown test " << what << "; use nan, runaway or none"
            << exit(FatalError);
    }
    Info<< "GUARD particle id " << picin.particles().id()[i] << " cell "
        << picin.grid().cellLabel(picin.particles().cell()[i]) << endl;

    FatalError.throwExceptions();
    try
    {
        picin.checkStep();
        Info<< "GUARD passed" << endl;
    }
    catch (const Foam::error& err)
    {
        string msg(err.message());
        msg.replaceAll("\n", " ");
        Info<< "GUARD stopped: " << msg.c_str() << endl;
    }
    return 0;
}


// ************************************************************************* //
