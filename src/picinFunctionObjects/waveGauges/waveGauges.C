/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "waveGauges.H"
#include "picinSolver.H"
#include "dictionaryCheck.H"
#include "dictionaryReader.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(waveGauges, 0);
    addToRunTimeSelectionTable(functionObject, waveGauges, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::waveGauges::waveGauges
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, "surfaceElevation", dict),
    picin_(picinSolver::New(mesh_, dict)),
    up_(1),
    particleVolume_(false),
    stillWaterLevel_(-GREAT)
{
    read(dict);

    // Still water depth: as at the start
    const freeSurface& surface = picin_.currentSurface();
    stillDepth_.setSize(gauges_.size());
    forAll(gauges_, i)
    {
        stillDepth_[i] = surface.columnDepth(gauges_[i], up_, particleVolume_);
    }
    reduce(stillDepth_, sumOp<scalarField>());
    eta_.setSize(gauges_.size(), 0);

    writeHeader
    (
        file(),
        "Wave gauges: surface elevation (m) above the still water level"
    );
    const uniformGrid& grid = picin_.grid();
    forAll(gauges_, i)
    {
        OStringStream os;
        os  << "Gauge " << i << " " << gauges_[i];
        if (stillWaterLevel_ > -GREAT)
        {
            os  << " still water level " << stillWaterLevel_;
        }
        else
        {
            os  << " still water depth " << stillDepth_[i]
                << " (at time " << runTime.timeName() << ")";
        }
        writeHeader(file(), os.str());
    }
    writeHeader
    (
        file(),
        "Vertical: " + word(vector::componentNames[up_])
      + ", floor of the grid at "
      + Foam::name(grid.origin()[up_])
    );
    writeCommented(file(), "Time");
    forAll(gauges_, i)
    {
        writeTabbed(file(), "gauge" + Foam::name(i));
    }
    file() << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::waveGauges::read(const dictionary& foDict)
{
    fvMeshFunctionObject::read(foDict);
    writeFile::read(foDict);

    // Every entry read is recorded: the ones none read are warned about
    const dictionaryReader dict(foDict);

    gauges_ = dict.get<pointField>("gauges");
    particleVolume_ = dict.getOrDefault<bool>("particleVolume", false);
    if (gauges_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "gauges: no gauge positions given" << exit(FatalIOError);
    }

    const uniformGrid& grid = picin_.grid();
    const vector& g = picin_.g();
    if (mag(g) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "waveGauges need gravity (constant/g is zero)"
            << exit(FatalIOError);
    }
    up_ = findMax(cmptMag(g));
    if (cmptMax(cmptMag(g))/mag(g) < 1 - 1e-6)
    {
        FatalIOErrorInFunction(dict)
            << "gravity " << g << " is not along a grid axis"
            << exit(FatalIOError);
    }

    const point lo(grid.origin());
    const point hi(lo + cmptMultiply(vector(grid.globalN()), grid.spacing()));
    forAll(gauges_, i)
    {
        for (direction d = 0; d < 3; ++d)
        {
            if (d == up_ || !grid.solved(d)) continue;
            if (gauges_[i][d] < lo[d] || gauges_[i][d] > hi[d])
            {
                FatalIOErrorInFunction(dict)
                    << "gauge " << i << " at " << gauges_[i]
                    << " lies outside the grid " << lo << " " << hi
                    << exit(FatalIOError);
            }
        }
    }

    stillWaterLevel_ = dict.getOrDefault<scalar>("stillWaterLevel", -GREAT);

    dict.warn(dictionaryCheck::writeFileObjectKeywords());

    return true;
}


Foam::tmp<Foam::scalarField>
Foam::functionObjects::waveGauges::elevation() const
{
    const freeSurface& surface = picin_.currentSurface();
    tmp<scalarField> teta(new scalarField(gauges_.size()));
    scalarField& eta = teta.ref();
    const bool level = stillWaterLevel_ > -GREAT;
    forAll(gauges_, i)
    {
        eta[i] = surface.columnDepth(gauges_[i], up_, particleVolume_);
        if (level)
        {
            // The surface stands on the solid under the water too
            eta[i] +=
                surface.columnSolid(gauges_[i], up_, stillWaterLevel_);
        }
    }
    reduce(eta, sumOp<scalarField>());
    forAll(eta, i)
    {
        if (level)
        {
            eta[i] += picin_.grid().origin()[up_] - stillWaterLevel_;
        }
        else
        {
            eta[i] -= stillDepth_[i];
        }
    }
    return teta;
}


bool Foam::functionObjects::waveGauges::execute()
{
    eta_ = elevation();
    return true;
}


bool Foam::functionObjects::waveGauges::write()
{
    if (Pstream::master())
    {
        writeCurrentTime(file());
        forAll(eta_, i)
        {
            file() << tab << eta_[i];
        }
        file() << endl;
    }
    return true;
}


// ************************************************************************* //
