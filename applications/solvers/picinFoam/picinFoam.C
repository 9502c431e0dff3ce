/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Application
    picinFoam

Group
    grpMultiphaseSolvers

Description
    Incompressible free-surface flow by the full-particle PIC/FLIP method of
    PICIN (Kelly et al. 2015; Chen, Kelly, Dimakopoulos & Zang 2016): the
    particles carry the liquid, the uniform Cartesian fvMesh carries the
    pressure projection on its faces (the staggered MAC grid), with
    Dirichlet p = 0 at the free surface by the ghost-fluid method.

    Each step is one named function of Foam::picinSolver (src/picinCore).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "picinSolver.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Full-particle PIC/FLIP solver for incompressible free-surface flow"
        " on a uniform Cartesian mesh"
    );

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"

    picinSolver picin(runTime, mesh);


    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        picin.setDeltaT();

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        picin.updateSolids();
        picin.particleToGrid();
        picin.reconstructSurface();
        picin.applyForces();
        picin.project();
        picin.gridToParticle();
        picin.advectParticles();
        picin.correctParticleDensity();
        picin.reseedParticles();
        picin.report();

        picin.write();
        runTime.write();

        runTime.printExecutionTime(Info);
    }

    picin.writeCost(Info);

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
