/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::rigidBodies

Description
    Two-way coupled rigid bodies of constant/bodies: the fluid moves the
    bodies and the bodies move the fluid within the same pressure solve.
    The body's velocity V enters the divergence of the cut cells next to
    it through the closed parts of their faces, (J^T V)_i, and the pressure
    enters the body's momentum as Vol J p (Batty, Bertails & Bridson 2007):
        (L + rho Vol J^T M^-1 J) p = -(rho/dt) div(u*, V*) - rho J^T M^-1 Fc,
        V = V* + (dt/M)(Vol J p + Fc),
    with L the liquid Poisson matrix of pressureProjection and Fc the
    hydrostatic sub-cell force, solved as L plus a rank-k update
    (Sherman-Morrison-Woodbury: k + 1 pressure solves a step). A hook may
    hold a body at rest up to a limit (static friction) at no further
    solve. Symplectic Euler in time; contact with the walls and the fixed
    solids; the viscous reaction on the body. A case without
    constant/bodies pays nothing.

    The method in full (the choice of coupling, J and Fc, the holding
    force, time integration, rigid-body algebra, the fluid at the body,
    viscosity): doc/bodiesMethod.md. The entries of a body: rigidBody.H
    and doc/bodies.md.

    Output: the state with every write time in <time>/uniform/bodies,
    read back on restart; postProcessing/<body>/<startTime>/body.dat every
    step (columns: doc/bodies.md).

See also
    Foam::rigidBody
    Foam::rigidBodyForce
    Foam::pressureProjection

SourceFiles
    rigidBodies.C

\*---------------------------------------------------------------------------*/

#ifndef rigidBodies_H
#define rigidBodies_H

#include "rigidBody.H"
#include "picinModel.H"
#include "PtrList.H"
#include "volFields.H"
#include "scalarMatrices.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class picinSolver;
class pressureProjection;
class faceVelocity;
class freeSurface;

/*---------------------------------------------------------------------------*\
                         Class rigidBodies Declaration
\*---------------------------------------------------------------------------*/

class rigidBodies
:
    public picinModel
{
    // Private Data

        picinSolver& picin_;

        word name_;

        PtrList<rigidBody> bodies_;

        //- Per body six slots (index body*6 + k: translation along x, y,
        //  z, rotation about x, y, z): J's cells (structured), values, and
        //  the hydrostatic sub-cell force (moment for rotation)
        List<DynamicList<label>> Jcell_;
        List<DynamicList<scalar>> Jvalue_;
        scalarField Fc_;

        //- The particle weight gathered on each face by the step's
        //  transfer (keepParticleWeights; empty for an inviscid liquid)
        FixedList<scalarField, 3> particleWeight_;

        //- The free directions (body*6 + k), in order
        labelList dofs_;

        //- L^-1 J_k per free direction
        PtrList<volScalarField> Y_;



    // Private Member Functions

        //- Read constant/bodies, check and attach the bodies
        void read(const IOobject& io);

        //- Refuse a body that reaches beyond the mesh or overlaps a fixed
        //  solid or a body attached before it (bd: its dictionary)
        void checkOverlap(const rigidBody& b, const dictionary& bd) const;

        //- Remove the particles inside the bodies, thin the cells they cut
        //  of a fresh seeding (io: constant/bodies, for the log)
        void removeParticlesInside(const IOobject& io);

        //- The free directions of the coupled solve and their fields
        void setCoupling();

        //- Visit the faces of direction d that body bi closes, wholly or
        //  in part (solidGeometry::faceOwner), over its bounds and one cell
        //  beyond: visit(structured face c, face index)
        template<class Visit>
        void forEachBodyFace
        (
            const label bi,
            const direction d,
            const Visit& visit
        ) const;

        //- The J of body bi over the liquid cells, and its Fc, for slot
        //  k: the translation along k < 3, the rotation about k - 3
        void buildJ
        (
            const label bi,
            const label slot,
            const List<bool>& liquid,
            const scalar rho
        );

        //- The velocity at r from the centre of mass of a unit rotation
        //  about axis a, its component along direction d: (e_a ^ r)_d
        static scalar rotationLever
        (
            const direction a,
            const direction d,
            const vector& r
        );

        //- Per unit particle weight and viscosity, the viscous term's flux
        //  from the face c of direction d that a body closes into its
        //  open valid neighbours: sum W_f (u_f - u_c)/h_e^2, with the
        //  velocities of the step's start; coeff returns sum W_f/h_e^2
        scalar viscousFlux
        (
            const direction d,
            const labelVector& c,
            scalar& coeff
        ) const;

        //- The viscous force and moment of the liquid on body bi
        //  over the step's viscous term: per face the body closes, the
        //  flux nu (u_f - u_b)/h_e^2 that faceVelocity::diffuse takes from
        //  it into each open neighbour f, times the neighbour's liquid
        //  mass (its particle weight times the particle mass rho V/N: the
        //  particles take the neighbour's change of velocity in that
        //  proportion), with the velocities of the step's start (uOld:
        //  those of the explicit term); kept in the body. With it the
        //  drag per unit velocity of the body along each direction (drag)
        //  and per unit angular velocity about each axis (dragMoment)
        void viscousForce
        (
            const label bi,
            const scalar rho,
            vector& drag,
            vector& dragMoment
        );

        //- Keep body bi out of the fixed solids and the mesh's holes: the
        //  motion of the step from (X0, angle0, Q0), one direction at a
        //  time and the rotation last, stopped where it would enter them
        void contact
        (
            const label bi,
            const vector& X0,
            const scalar angle0,
            const tensor& Q0
        );

        //- The hold of body bi (a hook's static friction): the force
        //  along the hold's direction that stops the body, capped at the
        //  hold's limit, found with the step's pressure p (the Woodbury
        //  matrix's LU decomposition and pivots given); it corrects p and
        //  Vstar, the body's velocity before the fluid force
        void hold
        (
            const label bi,
            const scalarSquareMatrix& LU,
            const labelList& pivot,
            vector& Vstar,
            volScalarField& p,
            const scalar rho,
            const scalar dt
        );

        //- The mass matrix between slots j and l: the body's mass on the
        //  translations' diagonal, its inertia tensor (now) between
        //  rotations, zero between bodies and between translation and
        //  rotation (about the centre of mass they do not couple)
        scalar dofMass(const label j, const label l) const;

        //- The fluid force (moment for rotation) of p along slot j,
        //  Vol J_j p + Fc_j
        scalar dofForce(const label j, const volScalarField& p) const;

        //- Body bi's velocity and angular velocity after gravity, the
        //  external forces and moments (the hooks' of the step), the
        //  viscous force and the gyroscopic moment
        void predictBody
        (
            const label bi,
            const scalar rho,
            const scalar dt,
            vector& Vstar,
            vector& omegaStar
        );

        //- The bodies' velocities after gravity and the external forces
        //  and moments (Vstar, omegaStar) on the faces they close, their
        //  J and Fc
        void predict
        (
            const List<bool>& liquid,
            const scalar rho,
            const scalar dt,
            List<vector>& Vstar,
            List<vector>& omegaStar
        );

        //- L p0 = -(rho/dt) div(u*, V*) - rho J M^-1 Fc into p (M the
        //  mass matrix of the free directions)
        void solveRest
        (
            pressureProjection& projection,
            faceVelocity& U,
            const freeSurface& surface,
            volScalarField& p,
            const scalarSquareMatrix& M,
            const scalar rho,
            const scalar dt
        );

        //- L Y_k = J_k per free direction
        void solveResponses
        (
            pressureProjection& projection,
            faceVelocity& U,
            const freeSurface& surface
        );

        //- p = p0 - Y w with (M/(rho Vol) + J^T Y) w = J^T p0; S returns
        //  the k x k matrix LU-decomposed, with its pivots
        void woodbury
        (
            volScalarField& p,
            const scalarSquareMatrix& M,
            const scalar rho,
            scalarSquareMatrix& S,
            labelList& pivot
        );

        //- The fluid forces and moments of p and the bodies' new
        //  velocities, on the faces they close
        void correctBodies
        (
            const volScalarField& p,
            const List<vector>& Vstar,
            const List<vector>& omegaStar,
            const scalar dt
        );

        //- sum_i J_j,i f_i over J of index j (f per mesh cell)
        scalar dotJ(const label j, const scalarField& f) const;


public:

    //- Runtime type information
    TypeName("rigidBodies");


    // Constructors

        //- Read from io (constant/bodies) for the solver
        rigidBodies(picinSolver& picin, const IOobject& io);

        //- The bodies of constant/bodies, or null when there is no such
        //  file
        static autoPtr<rigidBodies> New(picinSolver& picin);


    //- Destructor: detaches the shapes
    virtual ~rigidBodies();


    // Member Functions

        const PtrList<rigidBody>& bodies() const { return bodies_; }
        PtrList<rigidBody>& bodies() { return bodies_; }

        //- The body of this name, null if none
        rigidBody* find(const word& name);

        //- The names of the bodies
        wordList names() const;


        // picinModel

            virtual const word& modelName() const { return name_; }

            //- A body travels at most half a cell per step
            virtual void limitDeltaT(const picinSolver&, scalar& dt) const;

            //- Place the bodies and their velocities
            virtual void updateSolids(picinSolver&);

            //- The bodies drift over the step; time series
            virtual void endStep(picinSolver&);


        //- After the particle transfer: keep the weights it gathered
        //  (their sum per face is the liquid mass the viscous force
        //  acts on, in particles; nothing kept for an inviscid liquid)
        void keepParticleWeights(const faceVelocity& U);

        //- The coupled pressure projection (replaces
        //  pressureProjection::solve when there are bodies)
        void project
        (
            pressureProjection& projection,
            faceVelocity& U,
            const freeSurface& surface,
            volScalarField& p,
            const scalar rho,
            const scalar dt
        );

        //- The state into <time>/uniform/bodies
        void write() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
