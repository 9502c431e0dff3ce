/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::stepCost

Description
    The wall-clock cost of picinFoam's steps by phase, the steps and the
    particle-steps counted, and the shortest and longest time step: the
    log's closing summary ("picinFoam cost over N steps") and its particle
    work per particle-step.

    \verbatim
        cost.start();
        ...                     // the phase's work
        cost.stop(stepCost::TRANSFER);
        cost.endStep(nParticles, deltaT, time);
    \endverbatim

SourceFiles
    stepCost.C

\*---------------------------------------------------------------------------*/

#ifndef stepCost_H
#define stepCost_H

#include "FixedList.H"
#include "scalar.H"
#include "label.H"
#include "Ostream.H"
#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class stepCost Declaration
\*---------------------------------------------------------------------------*/

class stepCost
{
public:

    //- Phases of a step whose cost is reported
    enum phase
    {
        TRANSFER, SURFACE, PRESSURE, ADVECTION, DENSITY, VISCOSITY, OTHER,
        NPHASES
    };


private:

    // Private Data

        //- Cost per phase (s)
        FixedList<double, NPHASES> cost_;

        //- Steps and particle-steps counted
        label nSteps_;
        double particleSteps_;

        //- Smallest and largest time step taken, and when (end of the
        //  step): a violent case shows how far its steps fell
        scalar minDeltaT_;
        scalar minDeltaTTime_;
        scalar largestDeltaT_;

        //- The start of the phase being timed
        std::chrono::steady_clock::time_point tick_;


public:

    // Constructors

        //- Construct with nothing counted
        stepCost();


    // Member Functions

        //- Start timing a phase
        void start() { tick_ = std::chrono::steady_clock::now(); }

        //- Add the time since start() to a phase
        void stop(const phase ph);

        //- Count a step of dt ending at t with n particles
        void endStep(const label n, const scalar dt, const scalar t);

        //- Steps counted
        label nSteps() const { return nSteps_; }

        //- Write the summary: steps, particles per step, the time steps,
        //  each phase per step and its share, the particle work per
        //  particle-step (nShortened: the steps taken again shorter)
        void write(Ostream& os, const label nShortened) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
