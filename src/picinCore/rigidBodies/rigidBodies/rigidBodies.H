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

    Choice of method. The projection of picinFoam solves the pressure in
    the liquid cells only, with p = 0 at the free surface by the ghost
    fluid method, and sees solids through the open fractions A_f of the
    faces and the solid's velocity on their closed part (Batty, Bertails
    & Bridson 2007). The fictitious-domain / distributed Lagrange
    multiplier method (Patankar et al. 2000; Sharma & Patankar 2005)
    would solve over the body's cells as well, with the body's density
    there, and then project the body's velocities onto a rigid motion: it
    needs the body's cells inside the pressure domain, which the ghost
    fluid surface does not give for the dry part of a surface-piercing
    body (its cells are neither liquid nor air), and it replaces the cut
    fractions that already carry the body's boundary. The coupling here
    is therefore Batty et al.'s (2007) monolithic one on the same cut
    cells: the body's velocity V enters the divergence of the cells next
    to it through the closed parts of their faces, (J^T V)_i, and the
    pressure enters the body's momentum as the force Vol J p, so that
    pressure and body velocity are solved together,
        (L + rho Vol J^T M^-1 J) p = -(rho/dt) div(u*, V*) - rho J^T M^-1 Fc,
        V = V* + (dt/M)(Vol J p + Fc),
    with L the liquid Poisson matrix of pressureProjection, V* the body's
    velocity after gravity and the external forces, and Fc the hydrostatic
    sub-cell term below. The added mass is implicit (no iteration between
    fluid and body), which keeps light bodies (rho_s/rho = 0.1) as stable as
    heavy ones (10). The matrix is L plus a rank-k update (k free
    directions over all bodies); it is solved with the Sherman-Morrison-
    Woodbury identity: L p0 = b and L Y_k = J_k with the solver of p in
    system/fvSolution, then a k x k system (OpenFOAM's LUsolve), p = p0 -
    Y w. A step costs k + 1 pressure solves (3 with surge and heave free).
    The Y_k keep their last values as the initial guess of the next step.

    A hook holding a body at rest (rigidBodyForce::holdingLimit: static
    friction) adds an unknown force R along its direction n. R enters as
    Fc does, so it needs no further pressure solve: it moves the free
    directions by dt/(rho Vol) S^-1 r R (S the k x k Woodbury matrix, r the
    components of n over the body's free directions) and the pressure by
    -(R/Vol) Y S^-1 r. R is the force that makes the body's velocity along
    n zero, capped at the hold's limit; within the limit the body stays at
    rest whatever the step's fluid force (bodies held at once are taken
    one after the other).

    J_k of cell i: the closed fraction (1 - A_f) of each face of direction k
    that the body closes, times 1/h_k, positive on the cell below the face
    (the body above), negative on the cell above. The pressure acts at the
    cell centre, half a cell from the body surface: the buoyancy of a
    floating box would jump by rho g h per cell as its bottom crosses a
    face, and the box would settle up to half a cell from its draft. Fc
    adds, per liquid cell next to the body, the hydrostatic change of the
    pressure from the cell centre x_c over the body's surface S in that
    cell, -int_S rho g.(x - x_c) n_k dS: by the divergence theorem over the
    body's part of the cell (its faces along k closed by c_lo and c_hi,
    its solid fraction phi) it is rho g_k h_k ((c_lo + c_hi)/2 - phi)
    times the face area, exact for a hydrostatic pressure whatever the
    surface's slope in the cell. It depends on the geometry, not on p, so
    the matrix stays symmetric positive definite. (A form per closed face,
    rho g_k (1/2 - phi/c) h_k c, is the same for a box on grid lines but
    counts phi once per face where the surface crosses both faces of a
    cell: a cylinder or a turned box floated some 0.4 of a cell high at
    any resolution.) For a rotation the same force acts with the lever of
    the cell's faces along k.

    Time integration: symplectic Euler, the same as the particles: the
    velocity is kicked over the solver's centred kick step (the mean of
    the last and current steps), then the body drifts over the step with
    the new velocity (endStep), so the geometry of a step is that of its
    start. A body reaching the walls of the grid's box stops there
    (rigidBody::advance); one reaching a fixed solid of constant/solids
    (or a hole of the mesh) stops along the directions whose motion would
    take it in (each free direction tried on its own, the contact found by
    bisection to contactBisections halvings of the step's motion), so a
    body on a flat solid bed stops falling and still slides.

    Rigid-body algebra: 2D surge, heave and pitch about the centre of
    mass, 3D six degrees of freedom (surge, sway, heave, roll, pitch, yaw:
    see rigidBody.H), each free or held, with OpenFOAM's vector, tensor and
    scalarSquareMatrix (no Eigen needed: at the centre of mass translation
    and rotation do not couple, so the mass matrix is the mass on the
    translations and the inertia tensor's free block on the rotations, at
    most 3 x 3 per body). For the rotation about axis a, J carries the
    rotation's velocity at each closed face's centre, e_a ^ r with r from
    the centre of mass, so the pressure enters the moment as Vol J p (the
    same J in the divergence and the moment keeps the system symmetric);
    the shape turns by the step's rotation (solidShape::setRotation in 2D,
    setOrientation in 3D).

    The fluid in and at the body: the faces the body closes carry its
    velocity (solidGeometry::resetVelocity) in the projection and in
    faceVelocity::constrain(); the faces it cuts keep the water's velocity
    (the projection's flux is A u + (1 - A) U_body); the particles are kept
    out by the solidGeometry, losing their velocity into the body relative
    to it (rigidBody::kick gives it to the body).

    A case without constant/bodies pays nothing: picinSolver creates this
    object only when the file exists.

    constant/bodies: one dictionary per body, see rigidBody.H:
    \verbatim
        box
        {
            shape   { type box; min (0.4 0 0.25); max (0.6 0.01 0.35); }
            density 500;
            degreesOfFreedom (heave);
        }
    \endverbatim

    Bad input is refused before the first step, naming the file and entry:
    zero or negative mass or density, an unknown degree of freedom, a body
    overlapping a wall, a fixed solid or another body.

    Viscosity: the faces a body closes carry its velocity, and the viscous
    term (viscousDiffusion) sees them as it sees any face: the liquid next
    to the body takes the body's velocity one face away (no slip, as seed
    eq. 5, to first order in the distance to the surface). The body feels
    the reaction, the viscous force (viscousForce), in the same step as the
    external forces: the force of the step's start, the liquid's own
    reaction, and where the drag would change the body's velocity by more
    than half of itself in a step, with the body's velocity implicit in it
    (a light box in a liquid of nu = 1 m^2/s, where the explicit force
    swung it to 4.9 m/s). Without the force a light box rising through a
    liquid of nu = 0.001 m^2/s (applications/test/bodies, momentum.viscous)
    left 0.029 of its net weight's impulse unbalanced between box and
    liquid, with it 0.002.

    Output: the state (displacement, velocity, angle or orientation,
    angular velocity, centre of mass, fluid force and moment)
    with every write time in <time>/uniform/bodies (every digit:
    uniformState), read back on restart;
    postProcessing/<body>/<startTime>/body.dat every step: time, centre of
    mass, angle, velocity, fluid (pressure) force, external force, angular
    velocity, fluid moment, external moment, viscous force, viscous
    moment (the scalar angle, angular velocity and moments about the pitch
    axis: 2D the body's pitch), then the angular velocity, the fluid,
    external and viscous moments as world vectors and the rotation vector
    of the orientation (degrees).

SourceFiles
    rigidBodies.C

\*---------------------------------------------------------------------------*/

#ifndef rigidBodies_H
#define rigidBodies_H

#include "rigidBody.H"
#include "picinModel.H"
#include "PtrList.H"
#include "Map.H"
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

        //- The solid fraction of body bi alone (not of the other solids
        //  sharing a cell) in the liquid cells it cuts, by structured cell
        //  index
        void bodyCellFractions
        (
            const label bi,
            const List<bool>& liquid,
            Map<scalar>& phi
        ) const;

        //- The J of body bi over the liquid cells, and its Fc, for slot
        //  k: the translation along k < 3, the rotation about k - 3 (phi:
        //  bodyCellFractions)
        void buildJ
        (
            const label bi,
            const label slot,
            const List<bool>& liquid,
            const Map<scalar>& phi,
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
