/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "liquidBalance.H"
#include "picinSolver.H"
#include "dictionaryCheck.H"
#include "dictionaryReader.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(liquidBalance, 0);
    addToRunTimeSelectionTable(functionObject, liquidBalance, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::functionObjects::liquidBalance::width() const
{
    const uniformGrid& grid = picin_.grid();
    return grid.emptyDir() >= 0 ? grid.spacing()[grid.emptyDir()] : 1;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::liquidBalance::liquidBalance
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, "liquidBalance", dict),
    picin_(picinSolver::New(mesh_, dict)),
    nParticles_(0),
    volume_(0),
    levelSetVolume_(0),
    momentum_(Zero),
    kinetic_(0),
    potential_(0)
{
    read(dict);

    writeHeader(file(), "Liquid balance of the particles");
    writeHeader
    (
        file(),
        picin_.grid().emptyDir() >= 0
      ? "Per unit width (2D): volume m2, momentum kg/s, energy J/m"
      : "Volume m3, momentum kg m/s, energy J"
    );
    writeHeader
    (
        file(),
        "Potential energy above the grid's lowest corner "
      + Foam::name(picin_.grid().origin())
    );
    writeCommented(file(), "Time");
    const wordList columns
    ({
        "particles", "volume", "levelSetVolume", "Mx", "My", "Mz",
        "kinetic", "potential", "total"
    });
    for (const word& column : columns)
    {
        writeTabbed(file(), column);
    }
    file() << endl;

    // The start time's line
    execute();
    write();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::liquidBalance::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    dictionaryReader(dict).warn(dictionaryCheck::writeFileObjectKeywords());

    return true;
}


bool Foam::functionObjects::liquidBalance::execute()
{
    const picinParticles& particles = picin_.particles();
    const DynamicList<point>& x = particles.x();
    const DynamicList<vector>& u = particles.u();
    const point& origin = picin_.grid().origin();
    const vector& g = picin_.g();

    vector sumU(Zero);
    scalar sumU2 = 0;
    scalar sumHeight = 0;
    forAll(x, i)
    {
        sumU += u[i];
        sumU2 += magSqr(u[i]);
        sumHeight -= (g & (x[i] - origin));
    }
    nParticles_ = returnReduce(x.size(), sumOp<label>());
    reduce(sumU, sumOp<vector>());
    reduce(sumU2, sumOp<scalar>());
    reduce(sumHeight, sumOp<scalar>());

    const scalar Vp = particles.particleVolume()/width();
    const scalar mp = picin_.rho()*Vp;

    volume_ = nParticles_*Vp;
    levelSetVolume_ = picin_.currentSurface().enclosedVolume()/width();
    momentum_ = mp*sumU;
    kinetic_ = 0.5*mp*sumU2;
    potential_ = mp*sumHeight;

    return true;
}


bool Foam::functionObjects::liquidBalance::write()
{
    if (Pstream::master())
    {
        writeCurrentTime(file());
        file()
            << tab << nParticles_ << tab << volume_
            << tab << levelSetVolume_
            << tab << momentum_.x() << tab << momentum_.y()
            << tab << momentum_.z()
            << tab << kinetic_ << tab << potential_
            << tab << kinetic_ + potential_ << endl;
    }
    return true;
}


// ************************************************************************* //
