/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

\*---------------------------------------------------------------------------*/

#include "timeStepControl.H"
#include "uniformState.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Time keeps its write flag and write interval index protected; a step
//  taken again shorter must set them as Time::operator++ would have
struct timeStateAccess
:
    public Foam::TimeState
{
    static bool Foam::TimeState::* writeTime()
    {
        return &timeStateAccess::writeTime_;
    }
    static Foam::label Foam::TimeState::* writeTimeIndex()
    {
        return &timeStateAccess::writeTimeIndex_;
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::timeStepControl::writeInterval
(
    const bool adjustableOnly
) const
{
    const dictionary& dict = runTime_.controlDict();
    const word control(dict.getOrDefault<word>("writeControl", "timeStep"));
    const bool onTime =
        control == "adjustableRunTime"
     || (!adjustableOnly && control == "runTime");
    return onTime ? dict.getOrDefault<scalar>("writeInterval", 0) : 0;
}


Foam::label Foam::timeStepControl::writeIndex
(
    const scalar t,
    const scalar interval
) const
{
    // Write intervals since the start of the run; 1e-6 of an interval
    // takes a time that round-off left just short of a write time as that
    // write time
    return label((t - runTime_.startTime().value())/interval + 1e-6);
}


Foam::scalar Foam::timeStepControl::nextWriteTime() const
{
    const scalar interval = writeInterval(true);
    if (interval <= 0)
    {
        return GREAT;
    }

    // Time counts the write intervals from the start of the run. A start
    // time on the write grid (a restart from a written time) counts them
    // from time zero: the restarted run then takes the same steps to the
    // last bit as the run it continues
    const label k = writeIndex(runTime_.value(), interval);
    const scalar t0 = runTime_.startTime().value();
    const scalar k0 = std::round(t0/interval);
    return
        mag(t0 - k0*interval) < 1e-6*interval
      ? (k0 + k + 1)*interval
      : t0 + (k + 1)*interval;
}


Foam::scalar Foam::timeStepControl::alignedDeltaT(const scalar dt) const
{
    const scalar target = min(nextWriteTime(), runTime_.endTime().value());
    const scalar toTarget = target - runTime_.value();
    if (toTarget <= 0)
    {
        return dt;
    }
    return toTarget/max(scalar(1), std::ceil(toTarget/dt - 1e-9));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::timeStepControl::timeStepControl(Time& runTime)
:
    runTime_(runTime),
    adjust_
    (
        runTime.controlDict().getOrDefault<bool>("adjustTimeStep", true)
    ),
    maxCo_(runTime.controlDict().getOrDefault<scalar>("maxCo", 0.5)),
    maxDeltaT_
    (
        runTime.controlDict().getOrDefault<scalar>("maxDeltaT", GREAT)
    ),
    timeStart_(runTime.value()),
    writeIndexStart_(0),
    nShortened_(0)
{
    const dictionary& dict = runTime.controlDict();
    if (maxCo_ <= 0 || maxCo_ > 5)
    {
        FatalIOErrorInFunction(dict)
            << "maxCo " << maxCo_ << " out of range (0, 5]"
            << exit(FatalIOError);
    }
    if (maxDeltaT_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "maxDeltaT " << maxDeltaT_ << " must be positive"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::timeStepControl::startStep()
{
    timeStart_ = runTime_.value();
    writeIndexStart_ = runTime_.*timeStateAccess::writeTimeIndex();
}


Foam::scalar Foam::timeStepControl::courantDeltaT
(
    const scalar rateMax,
    const scalar a
) const
{
    // The Courant number of a step is that of the velocities the
    // particles reach in it. Limited on those at its start, the step
    // grew while the flow accelerated. (r + a dt) dt = maxCo with a the
    // largest rate of change of a particle's Courant rate in the last
    // step (|g|/h in free fall; in water the pressure holds gravity, so
    // not |g|/h always). What the pressure adds is known after the
    // projection only: the solver shortens a step that went beyond it
    const scalar dt0 = runTime_.deltaTValue();
    const scalar denom = rateMax + sqrt(sqr(rateMax) + 4*a*maxCo_);
    const scalar dtCo = denom > VSMALL ? 2*maxCo_/denom : GREAT;
    const scalar maxDeltaFact = dtCo/dt0;
    const scalar deltaTFact =
        min(min(maxDeltaFact, 1.0 + 0.1*maxDeltaFact), 1.2);
    return min(deltaTFact*dt0, maxDeltaT_);
}


void Foam::timeStepControl::setDeltaT(const scalar dt)
{
    runTime_.setDeltaT(dt);

    // Time::adjustDeltaT rounds the number of steps to the next write
    // time to the nearest whole number, so the step can grow by up to
    // half a step, shrinks it by a factor 5 at most (a write time missed
    // after a step taken again shorter) and leaves the end time out: take
    // the next whole number of steps above to the next write or the end
    runTime_.setDeltaT
    (
        alignedDeltaT(min(dt, runTime_.deltaTValue())),
        false
    );
    Info<< "deltaT = " << runTime_.deltaTValue() << endl;
}


void Foam::timeStepControl::shortenStep(const scalar dt)
{
    ++nShortened_;
    runTime_.setTime(timeStart_ + dt, runTime_.timeIndex());
    runTime_.setDeltaT(dt, false);

    // The write flag of Time::operator++ for run-time write controls
    const scalar interval = writeInterval(false);
    if (interval > 0)
    {
        // A write when the step still reaches the write time (Time takes
        // one within half a step: the next, short step reaches it)
        const label k = writeIndex(runTime_.value(), interval);
        const bool write = k > writeIndexStart_;
        runTime_.*timeStateAccess::writeTime() = write;
        runTime_.*timeStateAccess::writeTimeIndex() =
            write ? k : writeIndexStart_;
    }
}


void Foam::timeStepControl::restart(const scalar lastDeltaT)
{
    // Time starts from the value of its directory's name, not from the sum
    // of the steps that reached it, and with its deltaT rounded to
    // writePrecision: the steps to the next write time would come out
    // other than those of the run continued. Its uniform/time keeps the
    // sum to the last bit (for the time of that name only: a directory
    // copied under another name keeps the name's value)
    const uniformState timeDict("time", runTime_);
    if
    (
        timeDict.found()
     && timeDict.getOrDefault<string>("name", "") == runTime_.timeName()
    )
    {
        runTime_.setTime
        (
            timeDict.getOrDefault<scalar>("value", runTime_.value()),
            runTime_.timeIndex()
        );
    }
    if (adjust_)
    {
        runTime_.setDeltaT(lastDeltaT, false);
    }
}


// ************************************************************************* //
