/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::functionObjects::caissonFriction

Group
    grpPicinFunctionObjects

Description
    Bed friction on a rigid body of constant/bodies sliding along a
    direction: the caisson breakwater of the seed paper (Chen et al. 2016,
    section 4.4, eqs. 10-11, after Rogers et al. 2010). With v the body's
    velocity along the sliding direction, v_t the threshold velocity,
    f_static the magnitude of the force applied along the direction (the
    fluid force, the body's constant force and the forces plugged in
    before this one) and f_dynamic = mu W, the friction's magnitude is
        min(f_dynamic, f_static)                    |v| <= v_t
        min(f_dynamic, f_SD)                  v_t < |v| <= 2 v_t
        f_dynamic                                   |v| >  2 v_t
        f_SD = f_static + (|v|/v_t - 1)(f_dynamic - f_static)   (eq. 11)
    and it opposes the motion, or, for |v| <= v_t, the applied force (the
    impending motion). It acts through the body's one hook for
    external forces (rigidBodyForce) and never reverses the motion within a
    step: at most it stops the body.

    Static friction (|v| <= v_t) holds the body (rigidBodyForce::
    holdingLimit, limit f_dynamic): the coupled projection finds the force
    that keeps the body at rest with the step's own fluid force, so
    f_static is the force applied in the step (with M v/dt, which stops a
    body slower than v_t within the step), and a body held in a changing
    flow does not move. Above v_t the law uses the force applied
    in the last step (the fluid force of the last projection).

    W: the seed paper (following Rogers et al. 2010) takes the caisson's
    average buoyant weight. The entry weight gives it (N, for the body's
    mesh-thick slab); without it W is the weight in air, M |g|, right for a
    body out of the water (the block-on-a-bed test).

    Writes postProcessing/<name>/<startTime>/friction.dat: time, velocity
    along the direction at the step's start, applied force (held: that of
    the step, with the push of the particles the body moved out of its
    way), friction force.

Usage
    \table
        Property          | Description                       | Required | Default
        type              | caissonFriction                   | yes      |
        libs              | (picinFunctionObjects)            | yes      |
        body              | name of a body of constant/bodies | yes      |
        mu                | friction coefficient              | yes      |
        thresholdVelocity | v_t (m/s)                         | yes      |
        direction         | sliding direction                 | no       | the body's surge direction
        weight            | W (N)                             | no       | M mag(g)
    \endtable

    \verbatim
    friction
    {
        type              caissonFriction;
        libs              (picinFunctionObjects);
        body              caisson;
        mu                0.5;
        thresholdVelocity 0.001;
    }
    \endverbatim

    The friction acts in every step: timeStart, timeEnd, executeControl
    and executeInterval are refused.
    One caissonFriction per body: a second on the same body is refused.

SourceFiles
    caissonFriction.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_caissonFriction_H
#define functionObjects_caissonFriction_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "picinModel.H"
#include "rigidBodyForce.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class picinSolver;
class rigidBody;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class caissonFriction Declaration
\*---------------------------------------------------------------------------*/

class caissonFriction
:
    public fvMeshFunctionObject,
    public writeFile,
    public picinModel,
    public rigidBodyForce
{
    // Private Data

        picinSolver& picin_;

        //- The body
        rigidBody* body_;

        //- Friction coefficient, threshold velocity, normal force
        scalar mu_;
        scalar vThreshold_;
        scalar weight_;

        //- Sliding direction (unit)
        vector direction_;

        //- The last step's velocity, applied and friction force along the
        //  direction, for the output
        mutable scalar velocity_;
        mutable scalar applied_;
        mutable scalar friction_;


    // Private Member Functions

        //- Static friction (the hold) for velocity v along the direction
        bool staticRegime(const scalar v) const
        {
            return mag(v) <= vThreshold_;
        }


public:

    //- Runtime type information
    TypeName("caissonFriction");


    // Constructors

        caissonFriction
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        caissonFriction(const caissonFriction&) = delete;
        void operator=(const caissonFriction&) = delete;


    //- Destructor: leaves the body if it is still there
    virtual ~caissonFriction();


    // Member Functions


        //- The friction law of eqs. 10-11: the signed friction along the
        //  direction for velocity v, applied force Fa along it, dynamic
        //  friction fd and threshold vt
        static scalar friction
        (
            const scalar v,
            const scalar Fa,
            const scalar fd,
            const scalar vt
        );

        virtual bool read(const dictionary& dict);
        virtual bool execute();
        virtual bool write();


        // picinModel

            virtual const word& modelName() const { return name(); }


        // rigidBodyForce

            virtual const word& forceName() const { return name(); }

            virtual vector force
            (
                const rigidBody& b,
                const vector& applied,
                const scalar dt
            ) const;

            //- f_dynamic along the direction when |v| <= v_t (static
            //  friction holds the body), else none
            virtual scalar holdingLimit(const rigidBody& b, vector& n) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
