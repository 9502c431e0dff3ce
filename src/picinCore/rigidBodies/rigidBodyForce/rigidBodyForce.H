/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::rigidBodyForce

Description
    The one hook through which something outside the solver (a friction
    law, a mooring line, a prescribed load) puts an external force and
    moment on a rigid body: it registers with rigidBody::addForce() and
    leaves with rigidBody::removeForce(). Each step, before the coupled
    projection, the body asks every registered force for its value given
    the force applied so far (weight, the body's constant force, the fluid
    force of the last step, pressure and viscous, and the forces registered
    before it), and for
    its moment about the centre of mass (a vector; zero unless the hook
    defines it) given the moment applied so far.

    A hook may also hold the body at rest along a direction up to a force
    limit (static friction, a brake): holdingLimit(). The holding force is
    then not known before the projection; rigidBodies::project finds it
    with the step's own fluid force, as the force that keeps the body's
    velocity along the direction at zero, capped at the limit (at the
    limit the body moves, the hook giving the limit against the motion).
    A hook that holds returns no force of its own for that step.

SourceFiles
    (interface only)

\*---------------------------------------------------------------------------*/

#ifndef rigidBodyForce_H
#define rigidBodyForce_H

#include "vector.H"
#include "word.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class rigidBody;

/*---------------------------------------------------------------------------*\
                       Class rigidBodyForce Declaration
\*---------------------------------------------------------------------------*/

class rigidBodyForce
{
public:

    //- Destructor
    virtual ~rigidBodyForce() = default;


    // Member Functions

        //- Name for messages and output
        virtual const word& forceName() const = 0;

        //- The force (N) on body b over the step of length dt, given the
        //  force applied to it so far
        virtual vector force
        (
            const rigidBody& b,
            const vector& applied,
            const scalar dt
        ) const = 0;

        //- The moment (N m, a vector: world components, right-handed)
        //  about the centre of mass on body b over the step of length dt,
        //  given the moment applied to it so far (the body's constant
        //  moment, the fluid moment of the last step and the hooks' before
        //  it); only its components about the body's free rotations act
        //  (2D: along the empty direction)
        virtual vector moment
        (
            const rigidBody& b,
            const vector& applied,
            const scalar dt
        ) const
        {
            return Zero;
        }

        //- The largest force (N) this hook applies along the unit
        //  direction n (set by the call) to hold body b at rest over the
        //  step, or a negative value when it does not hold it this step
        //  (the default). Asked before force() in every step
        virtual scalar holdingLimit(const rigidBody& b, vector& n) const
        {
            return -1;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
