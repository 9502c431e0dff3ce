/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "caissonFriction.H"
#include "picinSolver.H"
#include "dictionaryCheck.H"
#include "dictionaryReader.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(caissonFriction, 0);
    addToRunTimeSelectionTable(functionObject, caissonFriction, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::caissonFriction::caissonFriction
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, "friction", dict),
    picin_(picinSolver::New(mesh_, dict)),
    body_(nullptr),
    mu_(0),
    vThreshold_(0),
    weight_(0),
    direction_(Zero),
    velocity_(0),
    applied_(0),
    friction_(0)
{
    read(dict);
    body_->addForce(*this);
    attach(picin_);

    writeHeader(file(), "Caisson friction " + name + " on body " + body_->name());
    writeHeader
    (
        file(),
        "mu " + Foam::name(mu_) + ", threshold velocity "
      + Foam::name(vThreshold_) + " m/s, weight " + Foam::name(weight_)
      + " N, dynamic friction " + Foam::name(mu_*weight_) + " N"
    );
    writeCommented(file(), "Time");
    writeTabbed(file(), "velocity");
    writeTabbed(file(), "applied");
    writeTabbed(file(), "friction");
    file() << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::functionObjects::caissonFriction::~caissonFriction()
{
    // The solver (and its bodies) may be gone before the function objects
    if (solver() && body_)
    {
        body_->removeForce(*this);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::functionObjects::caissonFriction::friction
(
    const scalar v,
    const scalar Fa,
    const scalar fd,
    const scalar vt
)
{
    const scalar fs = mag(Fa);
    const scalar speed = mag(v);
    if (speed <= vt)
    {
        // Static: against the applied force, up to the dynamic friction
        return -sign(Fa)*(Fa == 0 ? 0 : min(fd, fs));
    }
    scalar f = fd;
    if (speed <= 2*vt)
    {
        f = min(fd, fs + (speed/vt - 1)*(fd - fs));
    }
    return -sign(v)*f;
}


bool Foam::functionObjects::caissonFriction::read(const dictionary& foDict)
{
    fvMeshFunctionObject::read(foDict);
    writeFile::read(foDict);

    // Every entry read is recorded: the ones none read are warned about
    const dictionaryReader dict(foDict);

    readActiveWindow
    (
        dict,
        false,
        "the friction acts on the body in every time step"
    );

    const word bodyName(dict.get<word>("body"));
    rigidBodies* bodies = picin_.bodies();
    body_ = bodies ? bodies->find(bodyName) : nullptr;
    if (!body_)
    {
        FatalIOErrorInFunction(dict)
            << "body " << bodyName << " is not a body of constant/bodies ("
            << (bodies ? bodies->names() : wordList()) << ")" << nl
            << "    Name one of the bodies of constant/bodies"
            << exit(FatalIOError);
    }
    for (const rigidBodyForce* f : body_->forces())
    {
        // One hook at most holds a body (rigidBody::updateExternalForce)
        if (f != this && dynamic_cast<const caissonFriction*>(f))
        {
            FatalIOErrorInFunction(dict)
                << "body " << bodyName << " has a friction already ("
                << f->forceName() << "): two frictions would both hold it"
                << nl << "    Give the body one caissonFriction"
                << exit(FatalIOError);
        }
    }

    mu_ = dict.get<scalar>("mu");
    vThreshold_ = dict.get<scalar>("thresholdVelocity");
    if (mu_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "mu " << mu_ << " must not be negative" << exit(FatalIOError);
    }
    if (vThreshold_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "thresholdVelocity " << vThreshold_ << " must be positive"
            << exit(FatalIOError);
    }

    vector e(Zero);
    e[body_->surgeDir()] = 1;
    direction_ = dict.getOrDefault<vector>("direction", e);
    if (mag(direction_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "direction " << direction_ << " has no length"
            << exit(FatalIOError);
    }
    direction_ /= mag(direction_);

    weight_ = dict.getOrDefault<scalar>("weight", body_->mass()*mag(picin_.g()));
    if (weight_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "weight " << weight_ << " must not be negative"
            << exit(FatalIOError);
    }
    dict.warn(dictionaryCheck::writeFileObjectKeywords());

    return true;
}


Foam::vector Foam::functionObjects::caissonFriction::force
(
    const rigidBody& b,
    const vector& applied,
    const scalar dt
) const
{
    const scalar v = b.velocity() & direction_;
    const scalar Fa = applied & direction_;
    velocity_ = v;
    applied_ = Fa;
    if (staticRegime(v))
    {
        // Static friction: the hold of the projection (holdingLimit)
        friction_ = 0;
        return Zero;
    }
    scalar f = friction(v, Fa, mu_*weight_, vThreshold_);

    // At most it stops a moving body within the step
    if (v != 0 && f*v < 0)
    {
        const scalar stop = -(b.mass()*v/dt + Fa);
        if ((v + dt*(Fa + f)/b.mass())*v < 0) f = stop;
    }

    friction_ = f;
    return f*direction_;
}


Foam::scalar Foam::functionObjects::caissonFriction::holdingLimit
(
    const rigidBody& b,
    vector& n
) const
{
    if (!staticRegime(b.velocity() & direction_)) return -1;
    n = direction_;
    return mu_*weight_;
}


bool Foam::functionObjects::caissonFriction::execute()
{
    return true;
}


bool Foam::functionObjects::caissonFriction::write()
{
    if (staticRegime(velocity_))
    {
        // Held: the step's applied force and the holding force
        const rigidBody& b = *body_;
        friction_ = b.holdingForce() & direction_;
        applied_ =
        (
            b.mass()*picin_.g() + b.fluidForce() + b.viscousForce()
          + b.externalForce() - b.holdingForce() + b.kickForce()
        ) & direction_;
    }
    if (Pstream::master())
    {
        file()
            << setw(charWidth()) << time_.value() << tab << velocity_ << tab
            << applied_ << tab << friction_ << endl;
    }
    return true;
}


// ************************************************************************* //
