/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

\*---------------------------------------------------------------------------*/

#include "stepCost.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::stepCost::stepCost()
:
    cost_(0.0),
    nSteps_(0),
    particleSteps_(0),
    minDeltaT_(GREAT),
    minDeltaTTime_(0),
    largestDeltaT_(0),
    tick_(std::chrono::steady_clock::now())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::stepCost::stop(const phase ph)
{
    cost_[ph] +=
        std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - tick_
        ).count();
}


void Foam::stepCost::endStep(const label n, const scalar dt, const scalar t)
{
    ++nSteps_;
    if (dt < minDeltaT_)
    {
        minDeltaT_ = dt;
        minDeltaTTime_ = t;
    }
    largestDeltaT_ = max(largestDeltaT_, dt);
    particleSteps_ += n;
}


void Foam::stepCost::write(Ostream& os, const label nShortened) const
{
    static const char* names[NPHASES] =
        {
            "transfer", "surface", "pressure", "advection",
            "density correction", "viscosity", "other"
        };

    double total = 0;
    forAll(cost_, i) total += cost_[i];

    os  << "picinFoam cost over " << nSteps_ << " steps ("
        << particleSteps_/nSteps_ << " particles per step on average; "
        << nShortened << " taken again shorter for maxCo):" << nl
        << "    deltaT from " << minDeltaT_ << " s (step to t = "
        << minDeltaTTime_ << " s) to " << largestDeltaT_ << " s" << nl;
    forAll(cost_, i)
    {
        os  << "    " << names[i] << ": " << 1e3*cost_[i]/nSteps_
            << " ms/step (" << 100*cost_[i]/max(total, 1e-30) << "%)" << nl;
    }
    const double particleWork =
        cost_[TRANSFER] + cost_[SURFACE] + cost_[ADVECTION];
    os  << "    particle work (transfer + surface + advection): "
        << 1e9*particleWork/max(particleSteps_, 1.0)
        << " ns per particle-step" << nl;
}


// ************************************************************************* //
