/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::rigidBody

Description
    One rigid body of constant/bodies (see rigidBodies.H for the coupling):
    its shape (a solidShape, moved as a moving solid of the solidGeometry),
    its mass properties, its free degrees of freedom and its state.

    2D (a one-cell-thick mesh): the body spans the mesh's thickness, and
    its mass, volume and moment of inertia are those of that slab. The
    degrees of freedom are named for the plane of the mesh: heave along
    gravity, surge the other solved direction, pitch the rotation about the
    empty direction through the centre of mass, positive from the first
    section axis towards the second (x towards y in an x-y mesh, x towards
    z in an x-z mesh). A pitching body's shape must rotate: a polygon or a
    triSurface (a box is cut as the polygon of its corners).

    3D: six degrees of freedom, each free or held: heave along gravity,
    surge along the first other direction, sway along the last (x, y in a
    z-up mesh), and roll, pitch and yaw the rotations about the surge,
    sway and heave axes through the centre of mass. The orientation is a
    rotation tensor Q (a point x of the shape as given is at c + Q (x -
    c0) + X), the angular velocity a vector, the inertia the tensor of the
    shape as given turned, Q I0 Q^T; the held rotations have no angular
    velocity and the free ones take the moments through the free block of
    the inertia (rigidBody::angularResponse). Angular velocities, moments
    and the rotation vector of the output are world components,
    right-handed. A turning shape in 3D is a triSurface (a box is cut as
    the triSurface of its faces, its mass properties those of the box).

    Mass properties: 2D, the area, centroid and moment of inertia of the
    shape are integrated from its exact solid fractions on a lattice of
    massLattice x massLattice boxes over its bounds (the area is exact for
    box and polygon, the centroid and inertia carry the lattice's cut boxes,
    a relative error below 1e-5 for the 256-box lattice); 3D, the volume,
    centroid and inertia tensor on massLattice3D^3 boxes (exact for a box
    on the lattice of its own bounds). centreOfMass and momentOfInertia
    override them.

    The state is the displacement X of the reference placement (the shape
    as given), the orientation (2D the pitch angle), the velocity V and the
    angular velocity, which live half a step behind the position as the
    particles' velocities do (symplectic Euler, see rigidBodies.H). The
    orientation turns over a step by the rotation of the step's angular
    velocity (Rodrigues' formula, exact for a constant angular velocity);
    the gyroscopic moment -omega ^ (I omega) is explicit.

Usage
    \table
        Property         | Description                          | Required | Default
        shape            | solidShape dictionary (type box, polygon, triSurface) | yes |
        density          | body density (kg/m^3), or mass       | one of the two |
        mass             | body mass (kg; 2D: of the mesh-thick slab) | one of the two |
        centreOfMass     | centre of mass                       | no       | centroid of the shape
        momentOfInertia  | about the centre of mass: 2D the empty axis (kg m^2), 3D a symmTensor (xx xy xz yy yz zz) of the shape as given | no | from the shape, uniform density
        velocity         | initial velocity                     | no       | (0 0 0)
        angle            | 2D: initial pitch angle (degrees) of the shape as given | no | 0
        orientation      | 3D: initial rotation tensor of the shape as given about its centre of mass | no | (1 0 0 0 1 0 0 0 1)
        angularVelocity  | initial pitch rate (2D, rad/s) or angular velocity vector (3D) | no | 0
        degreesOfFreedom | free motions: surge, heave, pitch (2D); surge, sway, heave, roll, pitch, yaw (3D) | no | (surge heave); 3D (surge sway heave)
        force            | constant external force (N)          | no       | (0 0 0)
        moment           | constant external moment about the centre of mass: 2D pitch (N m), 3D a vector; needs a free rotation | no | 0
    \endtable

SourceFiles
    rigidBody.C

\*---------------------------------------------------------------------------*/

#ifndef rigidBody_H
#define rigidBody_H

#include "solidShape.H"
#include "rigidBodyForce.H"
#include "DynamicList.H"
#include "writeFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class rigidBody Declaration
\*---------------------------------------------------------------------------*/

class rigidBody
{
public:

    //- Boxes per direction of the lattice the mass properties are
    //  integrated on
    static const label massLattice;

    //- Boxes per direction of the 3D lattice
    static const label massLattice3D;

    //- Largest |Q Q^T - I| of a 3D body's orientation accepted as a
    //  rotation
    static const scalar rotationTolerance;


private:

    // Private Data

        word name_;

        //- A 3D mesh (six degrees of freedom; 2D: surge, heave, pitch)
        bool is3D_;

        autoPtr<solidShape> shape_;

        //- Mass (kg), volume (m^3) of the mesh-thick slab
        scalar mass_;
        scalar volume_;

        //- Centre of mass in the reference placement
        point centre0_;
        //- Inertia tensor about the centre of mass of the shape as given
        //  (2D only its empty-axis component)
        symmTensor inertia0_;

        //- Heave (along gravity), surge and (3D) sway directions
        direction heaveDir_;
        direction surgeDir_;
        direction swayDir_;

        //- Free translation per Cartesian direction, free rotation about
        //  each Cartesian axis (2D: the empty one only)
        FixedList<bool, 3> free_;
        FixedList<bool, 3> rotFree_;

        //- The unit axis of pitch: 2D the first section axis crossed with
        //  the second, 3D surge crossed with heave (pitch from surge
        //  towards heave, as in 2D)
        vector pitchAxis_;

        //- Displacement from the reference placement, velocity, and the
        //  velocity of the step being taken
        vector X_;
        vector V_;
        vector Vnew_;

        //- Orientation (rotation of the shape as given about its centre
        //  of mass), the 2D pitch angle (radians) it is made of, the
        //  angular velocity and that of the step being taken
        tensor Q_;
        scalar angle_;
        vector omega_;
        vector omegaNew_;

        //- Fluid moment about the centre of mass of the last projection
        vector fluidMoment_;

        //- Constant external force and moment of the dictionary
        vector constantForce_;
        vector constantMoment_;

        //- Fluid (pressure) force of the last projection
        vector fluidForce_;

        //- Viscous force and moment of the current step
        vector viscousForce_;
        vector viscousMoment_;

        //- External force and moment of the current step (hooks and
        //  constant force and moment)
        vector externalForce_;
        vector externalMoment_;

        //- The hold of the current step (rigidBodyForce::holdingLimit):
        //  its unit direction, its limit (N; negative: no hold) and the
        //  holding force found (in externalForce_ too)
        vector holdDir_;
        scalar holdLimit_;
        vector holdForce_;

        //- The force of the last kick (the particles' push, M dV/dt)
        vector kickForce_;

        //- Forces plugged in by function objects
        DynamicList<rigidBodyForce*> forces_;

        //- postProcessing/<name>/<startTime>/body.dat
        autoPtr<functionObjects::writeFile> file_;


    // Private Member Functions

        //- Volume, centroid and inertia tensor about the centroid per
        //  unit density of the shape, on the lattice (2D: the mesh-thick
        //  slab, only the empty-axis component)
        void integrateShape
        (
            const uniformGrid& grid,
            scalar& volume,
            point& centroid,
            symmTensor& inertia
        ) const;

        //- Read the degrees of freedom, FatalIOError for unknown ones
        void readDegreesOfFreedom
        (
            const dictionaryReader& dict,
            const uniformGrid& grid,
            const vector& g
        );

        //- Heave (the solved direction nearest to gravity), surge, sway
        void setDirections(const uniformGrid& grid, const vector& g);

        //- The entries of rotation (angle or orientation, angular
        //  velocity, moment, moment of inertia) in the form of the mesh's
        //  dimension; FatalIOError for the other dimension's
        void readRotation
        (
            const dictionaryReader& dict,
            const uniformGrid& grid
        );

        //- 2D: the pitch angle (entry angle, degrees), pitch rate
        //  (angularVelocity) and the moment of entry momentKey from d
        void readPitch
        (
            const dictionaryReader& d,
            const word& momentKey,
            vector& moment
        );

        //- 2D: the pitch angle (radians) and the orientation it makes
        void setPitchAngle(const scalar a)
        {
            angle_ = a;
            Q_ = rotation(pitchAxis_, a);
        }

        //- The shape of dict
        void readShape(const dictionaryReader& dict, const uniformGrid& grid);

        //- Does the shape have to be replaced to turn (a box)?
        //  FatalIOError for a turning shape that cannot turn
        bool checkTurnable
        (
            const dictionaryReader& dict,
            const uniformGrid& grid
        ) const;

        //- The shape that turns for a box that does (2D the polygon of its
        //  corners, 3D the triSurface of its faces)
        void turnableShape
        (
            const dictionaryReader& dict,
            const uniformGrid& grid
        );

        //- The mass (density or mass), centre of mass and inertia of dict
        void readMass(const dictionaryReader& dict, const uniformGrid& grid);


public:

    // Constructors

        //- From the body's dictionary; FatalIOError naming dict for bad
        //  entries. The caller warns about the entries nothing read
        //  (dict.warn())
        rigidBody
        (
            const word& name,
            const dictionaryReader& dict,
            const uniformGrid& grid,
            const vector& g
        );

        rigidBody(const rigidBody&) = delete;
        void operator=(const rigidBody&) = delete;


    // Member Functions

        //- The right-handed rotation by angle (radians) about the unit
        //  axis n (Rodrigues' formula)
        static tensor rotation(const vector& n, const scalar angle);

        //- The rotation vector (axis times angle, radians) of rotation Q
        static vector rotationVector(const tensor& Q);

        const word& name() const { return name_; }
        const solidShape& shape() const { return shape_(); }
        solidShape& shape() { return shape_(); }
        scalar mass() const { return mass_; }
        scalar volume() const { return volume_; }
        direction heaveDir() const { return heaveDir_; }
        direction surgeDir() const { return surgeDir_; }
        direction swayDir() const { return swayDir_; }

        //- Is translation along direction d free?
        bool free(const direction d) const { return free_[d]; }

        //- Is rotation about Cartesian axis a free?
        bool rotationFree(const direction a) const { return rotFree_[a]; }

        //- Is any rotation free?
        bool rotates() const
        {
            return rotFree_[0] || rotFree_[1] || rotFree_[2];
        }

        //- The component of a rotation vector along the pitch axis (the
        //  2D pitch; the scalar columns of body.dat)
        scalar pitch(const vector& w) const { return w & pitchAxis_; }

        //- The inertia tensor about the centre of mass now, Q I0 Q^T
        tensor inertia() const;

        //- The moment of inertia about the pitch axis now
        scalar momentOfInertia() const
        {
            return pitchAxis_ & inertia() & pitchAxis_;
        }

        //- The change of angular velocity that the angular impulse L
        //  (N m s) gives over the free rotations: the free block of
        //  (I + diag(D)) solved (D, N m s per rad/s, adds a drag)
        vector angularResponse
        (
            const vector& L,
            const vector& D = Zero
        ) const;

        //- Orientation, 2D pitch angle (radians), angular velocity, and
        //  that of the step being taken
        const tensor& orientation() const { return Q_; }
        scalar angle() const { return angle_; }
        const vector& angularVelocity() const { return omega_; }
        const vector& newAngularVelocity() const { return omegaNew_; }
        void setNewAngularVelocity(const vector& w)
        {
            omegaNew_ = constrainRotation(w);
        }

        //- The rotation vector of the orientation (axis times angle,
        //  radians)
        vector rotationVector() const;

        //- Fluid moment of the last projection
        const vector& fluidMoment() const { return fluidMoment_; }
        void setFluidMoment(const vector& m) { fluidMoment_ = m; }

        //- Displacement, centre of mass, velocity
        const vector& displacement() const { return X_; }
        point centre() const { return centre0_ + X_; }
        const vector& velocity() const { return V_; }

        //- Velocity of the step being taken (after the projection)
        const vector& newVelocity() const { return Vnew_; }
        void setNewVelocity(const vector& V) { Vnew_ = V; }

        //- Fluid force of the last projection
        const vector& fluidForce() const { return fluidForce_; }
        void setFluidForce(const vector& F) { fluidForce_ = F; }

        //- Viscous force and moment of the current step
        const vector& viscousForce() const { return viscousForce_; }
        const vector& viscousMoment() const { return viscousMoment_; }
        void setViscousForce(const vector& F, const vector& M)
        {
            viscousForce_ = F;
            viscousMoment_ = M;
        }

        //- External force and moment of the current step
        const vector& externalForce() const { return externalForce_; }
        const vector& externalMoment() const { return externalMoment_; }

        //- Is a hook holding the body at rest this step? Its direction,
        //  its limit, and the holding force found by the projection
        bool holding() const { return holdLimit_ >= 0; }
        const vector& holdDirection() const { return holdDir_; }
        scalar holdLimit() const { return holdLimit_; }
        const vector& holdingForce() const { return holdForce_; }

        //- Held at rest: a hold whose force is within its limit
        bool heldAtRest() const
        {
            return holding() && mag(holdForce_ & holdDir_) < holdLimit_;
        }

        //- The force of the step's kick (the particles pushed out), free
        //  directions, before the hold takes its part
        const vector& kickForce() const { return kickForce_; }

        //- Set the holding force (added to the external force)
        void setHoldingForce(const vector& F);

        //- Zero the components of a vector along locked directions
        vector constrain(const vector& v) const;

        //- Zero the components of a rotation vector about locked axes
        vector constrainRotation(const vector& w) const;


        // External forces

            //- The hooks plugged in, in order
            const DynamicList<rigidBodyForce*>& forces() const
            {
                return forces_;
            }

            void addForce(rigidBodyForce& f);
            void removeForce(rigidBodyForce& f);

            //- The external force over a step of dt (constant force and
            //  hooks, given gravity g and the last fluid force); kept as
            //  externalForce(). The external moment with it (constant
            //  moment and hooks, about the free rotations), kept as
            //  externalMoment(). The hooks' hold of the step with them
            //  (one hook at most may hold a body: FatalError otherwise)
            const vector& updateExternalForce
            (
                const vector& g,
                const scalar dt
            );


        // Motion

            //- The shape at the current displacement and orientation
            void place();

            //- Add dV (free directions) to the velocity of the step being
            //  taken (of length dt), and to its angular velocity the
            //  response to the angular impulse dL. A body held at rest
            //  (holding force within the limit) gives the part of dV along
            //  the hold to the holding force, as far as the limit allows
            void kick(const vector& dV, const vector& dL, const scalar dt);

            //- End of the step: V takes the new velocity (none along a
            //  hold within its limit), X moves and the orientation turns
            //  over dt, stopped at the grid's walls along free directions
            //  (the body stops there, its velocity into the wall removed)
            void advance(const scalar dt, const uniformGrid& grid);

            //- Place the body at displacement X and orientation Q (2D: the
            //  pitch angle, radians; Q follows from it)
            void setPlacement
            (
                const vector& X,
                const scalar angle,
                const tensor& Q
            );

            //- The placement a share s of the way from (angle0, Q0) to
            //  (angle1, Q1), at displacement X
            void placeBetween
            (
                const vector& X,
                const scalar angle0,
                const tensor& Q0,
                const scalar s,
                const scalar angle1,
                const tensor& Q1
            );

            //- Stop the motion along direction d
            void stop(const direction d);

            //- Stop the rotation
            void stopRotation();


        // Input/output

            //- State into dict (displacement, orientation, velocities)
            void writeState(dictionary& dict) const;

            //- State from dict
            void readState(const dictionary& dict);

            //- Open the time series (postProcessing/<name>/<startTime>)
            void openFile(const objectRegistry& obr);

            //- One line of the time series
            void writeLine(const scalar t);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
