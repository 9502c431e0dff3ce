/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "relaxationZone.H"
#include "picinSolver.H"
#include "dictionaryCheck.H"
#include "dictionaryReader.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(relaxationZone, 0);
    addToRunTimeSelectionTable(functionObject, relaxationZone, dictionary);
}
}

// A zone thinner than a cell along the axis holds the particles of one
// column at most, and damps nothing of a wave many cells long
const Foam::scalar Foam::functionObjects::relaxationZone::minZoneCells = 1;


const Foam::Enum<Foam::functionObjects::relaxationZone::weightType>
Foam::functionObjects::relaxationZone::weightNames
({
    { weightType::LINEAR, "linear" },
    { weightType::EXPONENTIAL, "exponential" },
    { weightType::COSINE, "cosine" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::relaxationZone::relaxationZone
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    picin_(picinSolver::New(mesh_, dict)),
    axis_(0),
    start_(0),
    end_(1),
    weight_(EXPONENTIAL),
    exponent_(3.5),
    uTarget_(Zero),
    PIC_(true),
    tau_(-1),
    box_(point::uniform(-GREAT), point::uniform(GREAT))
{
    read(dict);
    attach(picin_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::functionObjects::relaxationZone::weight
(
    const scalar s
) const
{
    switch (weight_)
    {
        case LINEAR:
            return s;
        case EXPONENTIAL:
            return
                (exp(pow(s, exponent_)) - 1)
               /(constant::mathematical::e - 1);
        case COSINE:
            return 0.5*(1 - cos(constant::mathematical::pi*s));
    }
    return s;
}


void Foam::functionObjects::relaxationZone::readAxis
(
    const dictionaryReader& dict
)
{
    axis_ = uniformGrid::readAxis(dict, "axis");
    if (!picin_.grid().solved(axis_))
    {
        FatalIOErrorInFunction(dict)
            << "axis " << vector::componentNames[axis_] << " is the empty"
            << " direction of this 2D mesh: the zone would relax every"
            << " particle or none" << nl
            << "    Set axis to the direction the waves travel in (one of"
            << " the solved directions, usually x)" << exit(FatalIOError);
    }
}


void Foam::functionObjects::relaxationZone::readExtent
(
    const dictionaryReader& dict
)
{
    start_ = dict.get<scalar>("start");
    end_ = dict.get<scalar>("end");

    // The zone must hold particles: its length, and the part of it inside
    // the grid, at least minZoneCells cells along the axis
    const uniformGrid& grid = picin_.grid();
    const char* axisName = vector::componentNames[axis_];
    const scalar h = grid.spacing()[axis_];
    const scalar lo = grid.origin()[axis_];
    const scalar hi = lo + grid.globalN()[axis_]*h;
    const scalar length = mag(end_ - start_);
    if (length < minZoneCells*h)
    {
        FatalIOErrorInFunction(dict)
            << "start " << start_ << " and end " << end_ << " give a zone of "
            << (length < SMALL ? "zero length" : "length ")
            << (length < SMALL ? "" : Foam::name(length))
            << " along " << axisName << ", shorter than a cell (" << h
            << "): it absorbs nothing" << nl
            << "    start is where the relaxation begins (R = 0), end where"
            << " it is complete (R = 1), usually the wall the waves run"
            << " into (" << hi << "); a zone one or two wave lengths long"
            << " absorbs" << exit(FatalIOError);
    }
    const scalar zoneLo = min(start_, end_);
    const scalar zoneHi = max(start_, end_);
    if (min(zoneHi, hi) - max(zoneLo, lo) < minZoneCells*h)
    {
        FatalIOErrorInFunction(dict)
            << "start " << start_ << " and end " << end_ << " along "
            << axisName << " lie outside the grid [" << lo << ", " << hi
            << "]: the zone holds no particle and absorbs nothing" << nl
            << "    Put start and end inside the grid; end is where the"
            << " relaxation is complete, usually the wall the waves run"
            << " into (" << hi << ")" << exit(FatalIOError);
    }
    if (dict.found("box"))
    {
        box_ = boundBox(dict.lookup("box"));
    }
}


void Foam::functionObjects::relaxationZone::readRelaxation
(
    const dictionaryReader& dict
)
{
    weight_ = dict.getOrDefault("weight", weightNames, EXPONENTIAL);
    exponent_ = dict.getOrDefault<scalar>("exponent", 3.5);
    if (exponent_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "exponent " << exponent_ << " must be positive"
            << exit(FatalIOError);
    }
    uTarget_ = dict.getOrDefault<vector>("targetVelocity", Zero);
    PIC_ = dict.getOrDefault<bool>("PIC", true);
    tau_ = dict.getOrDefault<scalar>("relaxationTime", -1);
    if (dict.found("relaxationTime") && tau_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "relaxationTime " << tau_ << " must be positive"
            << exit(FatalIOError);
    }
}


void Foam::functionObjects::relaxationZone::report() const
{
    Info<< type() << " " << name() << ": " << weightNames[weight_]
        << " weight from " << start_ << " to " << end_ << " along "
        << vector::componentNames[axis_] << ", target velocity "
        << uTarget_
        << (PIC_ ? ", pure PIC inside" : "");
    if (tau_ > 0)
    {
        Info<< ", relaxation time " << tau_ << " s";
    }
    else
    {
        Info<< ", relaxation per time step";
    }
    Info<< endl;
}


bool Foam::functionObjects::relaxationZone::read(const dictionary& foDict)
{
    fvMeshFunctionObject::read(foDict);

    // timeStart and timeEnd gate the relaxation as for any function object
    readActiveWindow(foDict);

    // Every entry read is recorded: the ones none read are warned about
    const dictionaryReader dict(foDict);
    readAxis(dict);
    readExtent(dict);
    readRelaxation(dict);
    dict.warn(dictionaryCheck::functionObjectKeywords());
    report();

    return true;
}


bool Foam::functionObjects::relaxationZone::picWeight
(
    const picinSolver& solver,
    scalarField& w
) const
{
    if (!PIC_ || !active(time_.value()))
    {
        return false;
    }
    const DynamicList<point>& x = solver.particles().x();
    bool any = false;
    forAll(x, i)
    {
        if (zoneCoordinate(x[i]) >= 0)
        {
            w[i] = 1;
            any = true;
        }
    }
    return any;
}


void Foam::functionObjects::relaxationZone::endStep(picinSolver& solver)
{
    if (!active(time_.value()))
    {
        return;
    }
    picinParticles& p = solver.particles();
    const DynamicList<point>& x = p.x();
    DynamicList<vector>& u = p.u();
    const scalar dtByTau = tau_ > 0 ? time_.deltaTValue()/tau_ : -1;
    forAll(x, i)
    {
        const scalar s = zoneCoordinate(x[i]);
        if (s >= 0)
        {
            const scalar R =
                dtByTau > 0 ? 1 - Foam::exp(-weight(s)*dtByTau) : weight(s);
            u[i] = R*uTarget_ + (1 - R)*u[i];
        }
    }
}


// ************************************************************************* //
