/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::solidGeometry

Description
    The one owner of the solids in the grid: the mesh's own walls, the fixed
    structures of constant/solids, and the moving solids that models attach
    (a paddle, the rigid bodies of constant/bodies). It holds

      - open(d):        the open fraction A_f of each face (Batty, Bertails
                        & Bridson 2007): 0 on walls, 1 - the solid fraction
                        on cut faces,
      - uSolid(d):      the solid's normal velocity on (partly) closed faces,
      - cellFraction(): the fluid volume fraction of each cell,

    and it is the one place that keeps the particles out of the solids:
    removeInside() after seeding and when a moving solid is attached,
    thinCutCells() after seeding (a cut cell keeps the particles of its
    fluid part), keepOut() at the end of every step (a particle found inside or on a
    solid is mirrored out along the solid's normal, at most a cell deep,
    and loses its velocity into the solid relative to the solid's; the log
    counts them).

    The mesh's patches are walls (slip, noSlip or moving: closed faces) or
    open (open faces), as the start time's U gives them (see
    boundaryConditions.H). The fixed geometry is cut once; the moving solids cut into a copy of it
    every step, over their bounding box only. A moving solid translates
    and turns about a centre (setVelocity): the closed
    faces carry its velocity at their centres. With trackOwners() (the
    rigid bodies) each face also keeps which moving solid closes it. A face between a cell and a
    wholly solid cell is closed. A case without solids in constant/solids
    and without moving solids pays nothing beyond the walls' fractions.

    constant/solids (optional): one dictionary per solid, each a
    solidShape (see solidShape.H for the types and their entries):
    \verbatim
        bar   { type polygon; points ((6 0 0) (12 0 0.3) (14 0 0.3) (17 0 0)); }
        dike  { type triSurface; file "dike.stl"; }
        block { type box; min (1 0 0); max (1.2 0.3 1); }
    \endverbatim

SourceFiles
    solidGeometry.C

\*---------------------------------------------------------------------------*/

#ifndef solidGeometry_H
#define solidGeometry_H

#include "solidShape.H"
#include "boundaryConditions.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class picinParticles;

/*---------------------------------------------------------------------------*\
                        Class solidGeometry Declaration
\*---------------------------------------------------------------------------*/

class solidGeometry
{
    // Private Data

        const uniformGrid& grid_;

        //- The patches: walls (slip, noSlip, moving) and open patches
        boundaryConditions boundaries_;

        //- Fixed solids of constant/solids
        PtrList<solidShape> fixed_;

        //- Moving solids (owned by the models that attach them), their
        //  translation velocities and their angular velocities (vectors,
        //  right-handed; in 2D along the empty direction) about a centre
        DynamicList<const solidShape*> moving_;
        DynamicList<vector> movingU_;
        DynamicList<vector> movingOmega_;
        DynamicList<point> movingCentre_;

        //- Particles each moving solid moved out in the last keepOut
        DynamicList<label> movingCount_;

        //- Per moving solid, the sums over the particles it pushed out in
        //  the last keepOut of their velocity changes and of the moments
        //  of those about the origin (x ^ du)
        DynamicList<vector> movingPush_;
        DynamicList<vector> movingPushMoment_;

        //- Open fractions, solid velocities and cell fractions now
        FixedList<scalarField, 3> open_;
        FixedList<scalarField, 3> uSolid_;
        scalarField cellFraction_;

        //- The same for the fixed geometry
        FixedList<scalarField, 3> openStatic_;
        scalarField cellFractionStatic_;

        //- Per face, true inside a fixed solid: closed, with no fluid in
        //  the cells either side (empty without fixed solids)
        FixedList<List<bool>, 3> fixedInterior_;

        //- Particles moved out of solids in the last keepOut
        label nMoved_;

        //- Per face the moving solid (index into moving_) whose velocity
        //  it carries, -1 for none; sized only once trackOwners() is called
        //  (the rigid bodies need it, a case without them pays nothing)
        FixedList<labelList, 3> owner_;


    // Private Member Functions

        //- The walls of the mesh: 1 on internal, coupled and open faces,
        //  else 0
        void calcWalls();

        //- Read constant/<dictName> and cut the fixed solids
        void readFixed(const word& dictName);

        //- Cut one solid into the current fractions; the faces it closes
        //  get owner (moving solid index, -1: a fixed solid at rest) and
        //  its velocity
        void cut(const solidShape& s, const label owner);

        //- Make the cells in [lo, hi] with almost no fluid solid, and close
        //  the faces of the solid cells, moving with solid owner
        void closeSolidCells
        (
            const labelVector& lo,
            const labelVector& hi,
            const label owner
        );

        //- Mark the faces inside the fixed solids (fixedInterior_)
        void markFixedInterior();

        //- Velocity of moving solid i at x (zero for i < 0)
        vector rigidVelocity(const label i, const point& x) const;

        //- Index of an attached moving solid (-1 if not attached)
        label movingIndex(const solidShape& s) const;

        //- The solid that p is deepest inside or within gap of: its index
        //  (fixed solids first, then the moving ones; -1 if none), signed
        //  distance, normal and velocity
        label nearestSolid
        (
            const point& p,
            const scalar gap,
            scalar& dist,
            vector& n,
            vector& U
        ) const;


public:

    // Constructors

        //- Walls of the grid's mesh and the fixed solids of
        //  constant/<dictName>
        explicit solidGeometry
        (
            const uniformGrid& grid,
            const word& dictName = "solids"
        );

        solidGeometry(const solidGeometry&) = delete;
        void operator=(const solidGeometry&) = delete;


    // Member Functions

        const uniformGrid& grid() const { return grid_; }

        //- The patches as the liquid sees them (boundaryConditions.H)
        const boundaryConditions& boundaries() const { return boundaries_; }
        boundaryConditions& boundaries() { return boundaries_; }

        //- The structured cells whose boxes overlap bb: [lo, hi] (false if
        //  none)
        bool cellRange(const boundBox& bb, labelVector& lo, labelVector& hi)
        const;

        //- Box of cell c, and of face c of direction d
        boundBox cellBox(const labelVector& c) const;
        boundBox faceBox(const direction d, const labelVector& c) const;

        //- Open fraction of the faces of direction d
        const scalarField& open(const direction d) const { return open_[d]; }

        //- Solid normal velocity on the faces of direction d
        const scalarField& uSolid(const direction d) const
        {
            return uSolid_[d];
        }

        //- Fluid volume fraction per structured cell (0: no cell or solid)
        const scalarField& cellFraction() const { return cellFraction_; }

        //- Open fractions of the fixed geometry
        const scalarField& openStatic(const direction d) const
        {
            return openStatic_[d];
        }

        //- Per face of direction d, true inside a fixed solid (closed,
        //  no fluid either side); empty when there is no fixed solid
        const List<bool>& fixedInterior(const direction d) const
        {
            return fixedInterior_[d];
        }

        //- The fixed solids
        const PtrList<solidShape>& fixed() const { return fixed_; }

        //- Are there solids other than the mesh walls?
        bool any() const { return fixed_.size() || moving_.size(); }

        //- Are there moving solids?
        bool anyMoving() const { return moving_.size(); }


        // Moving solids

            //- Attach a moving solid (the caller keeps it alive and
            //  detaches it before it goes)
            void attach(const solidShape& s);

            //- Detach it
            void detach(const solidShape& s);

            //- Velocity of an attached solid this step: translation U
            //  and rotation omega (angular velocity vector, right-handed)
            //  about centre: U + omega ^ (x - centre) at x
            void setVelocity
            (
                const solidShape& s,
                const vector& U,
                const vector& omega = Zero,
                const point& centre = point::zero
            );

            //- The fixed geometry, then every moving solid in its current
            //  placement cut into it
            void update();

            //- Keep, per face, which moving solid closes it (faceOwner);
            //  from the next update() on
            void trackOwners();

            //- Per face of direction d the moving solid whose velocity it
            //  carries: the index of attachment order, -1 for none (empty
            //  unless trackOwners() was called)
            const labelList& faceOwner(const direction d) const
            {
                return owner_[d];
            }

            //- Index of an attached moving solid in the attachment order
            //  (that of faceOwner); -1 if not attached
            label index(const solidShape& s) const { return movingIndex(s); }

            //- Velocity of an attached solid now (as setVelocity): also on
            //  the faces it closes (needs trackOwners())
            void resetVelocity
            (
                const solidShape& s,
                const vector& U,
                const vector& omega = Zero,
                const point& centre = point::zero
            );

            //- Volume of solid s that lies in the walls, in the fixed
            //  solids and, with moving true, in the moving solids of the
            //  last update() (s itself not attached); GREAT when s reaches
            //  beyond the grid's box
            scalar overlapVolume
            (
                const solidShape& s,
                const bool moving = true
            ) const;


        //- Is p strictly inside a solid?
        bool inside(const point& p) const;


        // Particles

            //- Remove the particles inside the solids (after seeding); only
            //  solid s if given. Returns the number removed
            label removeInside
            (
                picinParticles& particles,
                const solidShape* s = nullptr
            ) const;

            //- After seeding and removeInside(): a cut cell (fluid
            //  fraction f) keeps at most round(f N) of its particles (N
            //  per cell), spread over its seeding order. Seeded as a full
            //  cell, it keeps the particles that fall outside the solid,
            //  up to N in the fraction f of its volume, which the density
            //  correction then pushes apart. The particles kept stay on
            //  the seeding's lattice: seeding the fluid part anew on a
            //  finer lattice calmed a steep beach but stirred still water
            //  over a submerged bar and unbalanced the bodies' momentum
            //  (applications/test/solids, bodies). Returns the number
            //  removed
            label thinCutCells(picinParticles& particles) const;

            //- The particles a cut cell of fluid fraction f keeps of N per
            //  cell
            static label thinnedCount(const scalar f, const label N)
            {
                return label(f*N + 0.5);
            }

            //- Which of its k particles (in seeding order) a cut cell
            //  keeps as its j-th of keep < k
            static label thinnedIndex
            (
                const label j,
                const label k,
                const label keep
            )
            {
                return label((j + 0.5)*k/keep);
            }

            //- Move the particles inside or on a solid out of it; returns
            //  the number moved
            label keepOut(picinParticles& particles);

            //- Particles moved by the last keepOut
            label nMoved() const { return nMoved_; }

            //- Of those, the particles moving solid s moved
            label nMoved(const solidShape& s) const;

            //- The velocity changes keepOut gave the particles moving
            //  solid s pushed, summed (dU), and their moments about the
            //  origin (dMoment): times the particle mass, the momentum the
            //  solid gave them
            void pushed
            (
                const solidShape& s,
                vector& dU,
                vector& dMoment
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
