/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::picinModel

Description
    Interface through which models act inside a picinFoam time step:
    wave paddles and moving solids (set the face open fractions and the
    solid velocity before the projection), relaxation zones (PIC weights,
    particle relaxation after the solution), friction laws, ...

    A model is usually owned by a function object, which registers it with
    the solver (picinSolver::addModel) and removes it in its destructor;
    a case without such function objects pays nothing.

SourceFiles
    picinModel.C

\*---------------------------------------------------------------------------*/

#ifndef picinModel_H
#define picinModel_H

#include "word.H"
#include "scalar.H"
#include "scalarField.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class picinSolver;

/*---------------------------------------------------------------------------*\
                         Class picinModel Declaration
\*---------------------------------------------------------------------------*/

class picinModel
{
    // Private Data

        //- The solver this model acts in (null when detached)
        picinSolver* solver_;

        friend class picinSolver;


protected:

    // Protected Data

        //- The model acts in [timeStart, timeEnd] (function object entries
        //  timeStart and timeEnd)
        scalar timeStart_;
        scalar timeEnd_;


    // Protected Member Functions

        //- Read timeStart and timeEnd of a function object's dictionary.
        //  The model acts inside every step of that window, so
        //  executeControl and executeInterval (other than every time step)
        //  are refused, naming dict; with allowWindow false timeStart and
        //  timeEnd are refused too, with the reason given
        void readActiveWindow
        (
            const dictionary& dict,
            const bool allowWindow = true,
            const string& why = string()
        );


public:

    // Constructors

        picinModel()
        :
            solver_(nullptr),
            timeStart_(-GREAT),
            timeEnd_(GREAT)
        {}

        picinModel(const picinModel&) = delete;
        void operator=(const picinModel&) = delete;


    //- Destructor: leaves the solver if it is still there
    virtual ~picinModel();


    // Member Functions

        //- Act in this solver's steps from now on
        void attach(picinSolver& solver);

        //- The solver this model acts in (null once the solver is gone)
        picinSolver* solver() const { return solver_; }

        //- Does the model act at time t?
        bool active(const scalar t) const
        {
            return t >= timeStart_ && t <= timeEnd_;
        }


    // Member Functions

        //- Name for messages
        virtual const word& modelName() const = 0;

        //- Limit the next time step (e.g. solid motion per step)
        virtual void limitDeltaT(const picinSolver&, scalar& dt) const
        {}

        //- The largest speed the model gives the flow (m/s; a paddle's
        //  speed, a target velocity): part of the velocity scale against
        //  which the solver tells a runaway solution
        virtual scalar velocityScale() const
        {
            return 0;
        }

        //- Start of a step, time already advanced: move solids, set the
        //  open fractions and solid velocities of the faces
        virtual void updateSolids(picinSolver&)
        {}

        //- Per particle PIC weight in [0, 1] (1: pure PIC); return true if
        //  the model set any
        virtual bool picWeight(const picinSolver&, scalarField& w) const
        {
            return false;
        }

        //- After the grid-to-particle update (relax particle velocities)
        virtual void correctParticles(picinSolver&)
        {}

        //- End of the step, particles advected
        virtual void endStep(picinSolver&)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
