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

const Foam::Enum<Foam::functionObjects::relaxationZone::weightType>
Foam::functionObjects::relaxationZone::weightNames
({
    { weightType::LINEAR, "linear" },
    { weightType::EXPONENTIAL, "exponential" },
    { weightType::COSINE, "cosine" },
});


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


bool Foam::functionObjects::relaxationZone::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);

    axis_ = uniformGrid::readAxis(dict, "axis");

    start_ = dict.get<scalar>("start");
    end_ = dict.get<scalar>("end");
    if (mag(end_ - start_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "start " << start_ << " and end " << end_
            << " must differ" << exit(FatalIOError);
    }
    weight_ = weightNames.getOrDefault("weight", dict, EXPONENTIAL);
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
    if (dict.found("box"))
    {
        box_ = boundBox(dict.lookup("box"));
    }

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

    return true;
}


bool Foam::functionObjects::relaxationZone::picWeight
(
    const picinSolver& solver,
    scalarField& w
) const
{
    if (!PIC_)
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
