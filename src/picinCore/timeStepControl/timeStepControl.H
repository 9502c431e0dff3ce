/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::timeStepControl

Description
    The time step of picinFoam from the particles' Courant number, as
    adjustTimeStep, maxCo and maxDeltaT of system/controlDict set it for
    interFoam: the step that keeps the fastest particle within maxCo over
    it, grown by at most 20% a step, and landing on each write time of an
    adjustableRunTime writeControl and on endTime in whole steps. A step
    the pressure made faster than maxCo is taken again shorter
    (shortenStep), with Time's value, step and write flag as if it had been
    that long from the start.

Usage
    System/controlDict:
    \table
        Property       | Description                        | Required | Default
        adjustTimeStep | the step from maxCo                | no  | yes
        maxCo          | largest particle Courant number (0, 5] | no | 0.5
        maxDeltaT      | longest step (s)                   | no  | GREAT
    \endtable

See also
    Foam::picinSolver (setDeltaT, gridToParticle)

SourceFiles
    timeStepControl.C

\*---------------------------------------------------------------------------*/

#ifndef timeStepControl_H
#define timeStepControl_H

#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class timeStepControl Declaration
\*---------------------------------------------------------------------------*/

class timeStepControl
{
    // Private Data

        //- The run's time
        Time& runTime_;

        //- Courant number limits (system/controlDict)
        bool adjust_;
        scalar maxCo_;
        scalar maxDeltaT_;

        //- At the start of the step, for a step taken again shorter: the
        //  time and Time's write interval index
        scalar timeStart_;
        label writeIndexStart_;

        //- Steps taken again shorter
        label nShortened_;


    // Private Member Functions

        //- The writeInterval of an adjustableRunTime (or, unless
        //  adjustableOnly, a runTime) writeControl; 0 for the others
        scalar writeInterval(const bool adjustableOnly) const;

        //- Write intervals of the given length completed at t
        label writeIndex(const scalar t, const scalar interval) const;

        //- The next write time of an adjustableRunTime writeControl
        //  (GREAT for other write controls)
        scalar nextWriteTime() const;

        //- The time step at most dt that reaches the next write time or
        //  the end time, whichever comes first, in whole steps
        scalar alignedDeltaT(const scalar dt) const;


public:

    // Constructors

        //- Construct for the run's time, reading its controlDict
        explicit timeStepControl(Time& runTime);

        //- No copy
        timeStepControl(const timeStepControl&) = delete;


    // Member Functions

        //- The run's time
        const Time& time() const { return runTime_; }

        //- Is the step set from maxCo?
        bool adjust() const { return adjust_; }

        scalar maxCo() const { return maxCo_; }

        //- Steps taken again shorter so far
        label nShortened() const { return nShortened_; }

        //- Note the step's start (before Time's ++), should the step be
        //  taken again
        void startStep();

        //- The step from the particles' largest Courant rate r at its
        //  start and the rate of change a of a particle's Courant rate
        //  in the last step: (r + a dt) dt = maxCo, grown by 20% at most,
        //  at most maxDeltaT
        scalar courantDeltaT(const scalar rateMax, const scalar a) const;

        //- Set Time's step to dt at most, shortened to land on the next
        //  write time or the end time
        void setDeltaT(const scalar dt);

        //- The step being taken becomes dt long: Time's value, step and
        //  write flag as if it had been dt from the start
        void shortenStep(const scalar dt);

        //- A restart: Time's value to the last bit from the time's
        //  uniform/time (its directory's name is rounded), the step the
        //  last step (Time's deltaT is rounded to writePrecision)
        void restart(const scalar lastDeltaT);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
