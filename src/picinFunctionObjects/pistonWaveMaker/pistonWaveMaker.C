/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "pistonWaveMaker.H"
#include "picinSolver.H"
#include "dictionaryCheck.H"
#include "dictionaryReader.H"
#include "waveTheory.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(pistonWaveMaker, 0);
    addToRunTimeSelectionTable(functionObject, pistonWaveMaker, dictionary);
}
}

const Foam::Enum<Foam::functionObjects::pistonWaveMaker::theoryType>
Foam::functionObjects::pistonWaveMaker::theoryNames
({
    { theoryType::LINEAR, "linear" },
    { theoryType::SECONDORDER, "secondOrder" },
    { theoryType::TIMESERIES, "timeSeries" },
});

const Foam::Enum<Foam::functionObjects::pistonWaveMaker::rampType>
Foam::functionObjects::pistonWaveMaker::rampNames
({
    { rampType::NONE, "none" },
    { rampType::PERIODS, "periods" },
    { rampType::TIME, "time" },
});


namespace
{
    // The axis counts as horizontal when gravity's component along it is
    // below this fraction of |g| (round-off of a g given as (0 -9.81 0)
    // is zero; a tilted g is a case error)
    const Foam::scalar horizontalTol = 1e-6;

    // Times at which a timeSeries displacement is sampled, from the start
    // to the end time, for its largest excursion (the check that the
    // paddle stays inside the grid): 4000 resolve a 40 s series to 0.01 s
    const Foam::label nStrokeSamples = 4000;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::pistonWaveMaker::ramp
(
    const scalar t,
    scalar& f,
    scalar& df
) const
{
    f = 1;
    df = 0;
    const scalar T = constant::mathematical::twoPi/omega_;
    switch (ramp_)
    {
        case NONE:
            break;

        case TIME:
            if (t < rampTime_)
            {
                f = t/rampTime_;
                df = 1/rampTime_;
            }
            break;

        case PERIODS:
            if (t < T)
            {
                f = t/T;
                df = 1/T;
            }
            else if (nWaves_ > 0 && t >= nWaves_*T)
            {
                if (t < (nWaves_ + 1)*T)
                {
                    f = 1 - (t - nWaves_*T)/T;
                    df = -1/T;
                }
                else
                {
                    f = 0;
                }
            }
            break;
    }
}


Foam::scalar Foam::functionObjects::pistonWaveMaker::X0(const scalar t) const
{
    switch (theory_)
    {
        case LINEAR:
            return 0.5*H_/C_*sin(omega_*t);
        case SECONDORDER:
            return 0.5*H_/C_*sin(omega_*t) + e2_*sin(2*omega_*t);
        case TIMESERIES:
            return displacement_->value(t);
    }
    return 0;
}


Foam::scalar Foam::functionObjects::pistonWaveMaker::displacement
(
    const scalar t
) const
{
    const scalar tr = t - t0_;
    if (tr <= 0)
    {
        return theory_ == TIMESERIES ? displacement_->value(0) : 0;
    }
    if (theory_ == TIMESERIES)
    {
        return displacement_->value(tr);
    }
    scalar f, df;
    ramp(tr, f, df);
    return f*X0(tr);
}


Foam::scalar Foam::functionObjects::pistonWaveMaker::velocity
(
    const scalar t
) const
{
    const scalar tr = t - t0_;
    if (tr <= 0)
    {
        return 0;
    }
    if (theory_ == TIMESERIES)
    {
        const scalar dt = 1e-6*max(scalar(1), tr);
        return
            (displacement_->value(tr + dt) - displacement_->value(tr - dt))
           /(2*dt);
    }
    scalar f, df;
    ramp(tr, f, df);
    scalar dX = 0.5*H_/C_*omega_*cos(omega_*tr);
    if (theory_ == SECONDORDER)
    {
        dX += 2*omega_*e2_*cos(2*omega_*tr);
    }
    return df*X0(tr) + f*dX;
}


Foam::scalar Foam::functionObjects::pistonWaveMaker::maxSpeed() const
{
    if (theory_ == TIMESERIES)
    {
        // Sample the series over the run
        const Time& rt = time_;
        const scalar t1 = rt.endTime().value();
        scalar u = 0;
        const label n = 4000;
        for (label i = 0; i <= n; ++i)
        {
            const scalar t = rt.startTime().value() + i*(t1 - rt.startTime().value())/n;
            u = max(u, mag(velocity(t)));
        }
        return u;
    }
    const scalar T = constant::mathematical::twoPi/omega_;
    scalar a = 0.5*H_/C_;
    if (theory_ == SECONDORDER) a += mag(e2_);
    scalar u = omega_*(0.5*H_/C_ + 2*mag(e2_));
    if (ramp_ == PERIODS) u += a/T;
    if (ramp_ == TIME) u += a/rampTime_;
    return u;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::pistonWaveMaker::pistonWaveMaker
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, "paddle", dict),
    picin_(picinSolver::New(mesh_, dict)),
    axis_(0),
    position_(0),
    depth_(1),
    H_(0),
    omega_(1),
    k_(1),
    C_(1),
    e2_(0),
    theory_(LINEAR),
    ramp_(NONE),
    nWaves_(-1),
    rampTime_(1),
    t0_(0),
    X_(0),
    U_(0),
    nPushed_(0)
{
    read(dict);

    X_ = displacement(runTime.value());
    U_ = velocity(runTime.value());

    // The paddle face at rest is the plane; its displacement the placement
    solid_.reset
    (
        new solidShapes::plane(name, picin_.grid(), axis_, position_)
    );
    vector e(Zero);
    e[axis_] = 1;
    solid_->setPlacement(X_*e);
    solidGeometry& solids = picin_.solids();
    solids.attach(solid_());
    const label nRemoved = solids.removeInside(picin_.particles(), &solid_());
    if (nRemoved) picin_.particlesMoved();
    Info<< type() << " " << name << ": removed "
        << returnReduce(nRemoved, sumOp<label>())
        << " particles behind the paddle at " << paddlePosition() << endl;

    attach(picin_);

    // Enough digits to check the motion against its formula
    file().precision(max(label(file().precision()), label(12)));
    writeHeader(file(), "Piston wave maker " + name);
    writeHeader
    (
        file(),
        "Paddle face at rest: " + Foam::name(position_) + " along "
      + word(vector::componentNames[axis_])
    );
    writeCommented(file(), "Time");
    writeTabbed(file(), "X");
    writeTabbed(file(), "U");
    writeTabbed(file(), "pushed");
    file() << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::functionObjects::pistonWaveMaker::~pistonWaveMaker()
{
    if (solver() && solid_)
    {
        solver()->solids().detach(solid_());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::functionObjects::pistonWaveMaker::readAxis
(
    const dictionaryReader& dict
)
{
    const uniformGrid& grid = picin_.grid();
    const vector& g = picin_.g();

    axis_ = uniformGrid::readAxis(dict, "axis");
    if (!grid.solved(axis_))
    {
        FatalIOErrorInFunction(dict)
            << "axis " << vector::componentNames[axis_]
            << " is the empty direction of this 2D mesh"
            << exit(FatalIOError);
    }
    if (mag(g[axis_]) > horizontalTol*mag(g))
    {
        FatalIOErrorInFunction(dict)
            << "axis " << vector::componentNames[axis_]
            << " must be horizontal (gravity " << g << ")"
            << exit(FatalIOError);
    }
}


void Foam::functionObjects::pistonWaveMaker::readWave
(
    const dictionaryReader& dict
)
{
    const vector& g = picin_.g();

    depth_ = dict.get<scalar>("depth");
    H_ = dict.get<scalar>("waveHeight");
    if (dict.found("omega"))
    {
        omega_ = dict.get<scalar>("omega");
    }
    else
    {
        omega_ =
            constant::mathematical::twoPi/dict.get<scalar>("wavePeriod");
    }
    if (depth_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "depth " << depth_ << " must be positive"
            << exit(FatalIOError);
    }
    if (H_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "waveHeight " << H_ << " must be positive"
            << exit(FatalIOError);
    }
    if (omega_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "omega (or wavePeriod) must be positive"
            << exit(FatalIOError);
    }
    k_ = waveTheory::waveNumber(omega_, depth_, mag(g));
    C_ = waveTheory::pistonTransfer(k_*depth_);
    e2_ =
        theory_ == SECONDORDER
      ? waveTheory::madsenSecondOrder(H_, k_, depth_)
      : 0;
}


void Foam::functionObjects::pistonWaveMaker::readRamp
(
    const dictionaryReader& dict
)
{
    if (ramp_ == PERIODS)
    {
        nWaves_ = dict.getOrDefault<label>("nWaves", -1);
        if (nWaves_ == 0 || nWaves_ < -1)
        {
            FatalIOErrorInFunction(dict)
                << "nWaves " << nWaves_ << " must be at least 1"
                << exit(FatalIOError);
        }
    }
    if (ramp_ == TIME)
    {
        rampTime_ = dict.get<scalar>("rampTime");
        if (rampTime_ <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "rampTime " << rampTime_ << " must be positive"
                << exit(FatalIOError);
        }
    }
}


void Foam::functionObjects::pistonWaveMaker::checkStroke
(
    const dictionaryReader& dict
) const
{
    const uniformGrid& grid = picin_.grid();

    // The paddle must stay inside the grid
    const scalar lo = grid.origin()[axis_];
    const scalar hi = lo + grid.globalN()[axis_]*grid.spacing()[axis_];
    scalar amp = 0;
    if (theory_ == TIMESERIES)
    {
        const Time& rt = time_;
        for (label i = 0; i <= nStrokeSamples; ++i)
        {
            const scalar t =
                rt.startTime().value()
              + i*(rt.endTime().value() - rt.startTime().value())
               /nStrokeSamples;
            amp = max(amp, mag(displacement(t)));
        }
    }
    else
    {
        amp = 0.5*H_/C_ + mag(e2_);
    }
    if (position_ - amp < lo || position_ + amp > hi)
    {
        FatalIOErrorInFunction(dict)
            << "position " << position_ << ": the paddle moves over ["
            << position_ - amp << ", " << position_ + amp
            << "], outside the grid [" << lo << ", " << hi << "] along "
            << vector::componentNames[axis_] << exit(FatalIOError);
    }
}


void Foam::functionObjects::pistonWaveMaker::report() const
{
    Info<< type() << " " << name() << ": " << theoryNames[theory_];
    if (theory_ != TIMESERIES)
    {
        Info<< ", H " << H_ << ", omega " << omega_ << ", depth " << depth_
            << ", k " << k_ << " (kh " << k_*depth_ << ", L "
            << constant::mathematical::twoPi/k_ << "), H/S " << C_
            << ", stroke S " << H_/C_;
        if (theory_ == SECONDORDER) Info<< ", e2 " << e2_;
    }
    Info<< ", ramp " << rampNames[ramp_] << endl;
}


bool Foam::functionObjects::pistonWaveMaker::read(const dictionary& foDict)
{
    fvMeshFunctionObject::read(foDict);
    writeFile::read(foDict);

    // Every entry read is recorded: the ones none read are warned about
    const dictionaryReader dict(foDict);

    // The paddle is a solid in every step: switched off by timeEnd it would
    // leave the flume with no wall where it stood
    readActiveWindow
    (
        dict,
        false,
        "the paddle is a solid in every time step. Its motion starts at"
        " startTime and, with ramp periods and nWaves, stops after the last"
        " wave"
    );

    readAxis(dict);
    position_ = dict.get<scalar>("position");
    t0_ = dict.getOrDefault<scalar>("startTime", 0);
    theory_ = dict.get("theory", theoryNames);
    ramp_ = dict.getOrDefault("ramp", rampNames, NONE);

    if (theory_ == TIMESERIES)
    {
        displacement_ = Function1<scalar>::New
        (
            "displacement",
            dict.reading({"displacement", "displacementCoeffs"})
        );
        omega_ = dict.getOrDefault<scalar>("omega", 1);
        ramp_ = NONE;
    }
    else
    {
        readWave(dict);
    }
    readRamp(dict);
    checkStroke(dict);
    report();

    dict.warn(dictionaryCheck::writeFileObjectKeywords());

    return true;
}


void Foam::functionObjects::pistonWaveMaker::limitDeltaT
(
    const picinSolver& solver,
    scalar& dt
) const
{
    // At most half a cell of paddle travel per step
    const scalar u = maxSpeed();
    if (u > SMALL)
    {
        dt = min(dt, 0.5*solver.grid().spacing()[axis_]/u);
    }
}


void Foam::functionObjects::pistonWaveMaker::updateSolids(picinSolver&)
{
    const scalar t = time_.value();
    const scalar dt = time_.deltaTValue();
    const scalar Xnew = displacement(t);
    U_ = (Xnew - displacement(t - dt))/dt;
    X_ = Xnew;
    vector e(Zero);
    e[axis_] = 1;
    solid_->setPlacement(X_*e);
    picin_.solids().setVelocity(solid_(), U_*e);
}


void Foam::functionObjects::pistonWaveMaker::endStep(picinSolver&)
{
    // The solids moved the particles the paddle overtook in this step
    nPushed_ = picin_.solids().nMoved(solid_());
}


bool Foam::functionObjects::pistonWaveMaker::execute()
{
    return true;
}


bool Foam::functionObjects::pistonWaveMaker::write()
{
    if (Pstream::master())
    {
        // Full precision time: the motion is checked against its formula
        file()
            << setw(charWidth()) << time_.value() << tab << X_ << tab << U_
            << tab << returnReduce(nPushed_, sumOp<label>()) << endl;
    }
    return true;
}


// ************************************************************************* //
