/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::faceVelocity

Description
    The staggered (MAC) velocity: the face-normal velocity component on
    every face of the uniformGrid, stored per direction in the grid's
    structured face numbering, with

      - weight: the particle weight gathered by the last transfer,
      - valid:  faces whose value is known (transferred or projected),

    and, read from the solidGeometry that owns them, the open fraction A_f
    of each face, the solid velocity on (partly) closed faces and the fluid
    fraction of each cell.

    Interpolation is multilinear on the staggered positions, O(1) per point.

SourceFiles
    faceVelocity.C

\*---------------------------------------------------------------------------*/

#ifndef faceVelocity_H
#define faceVelocity_H

#include "uniformGrid.H"
#include "gridStencil.H"
#include "solidGeometry.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class faceVelocity Declaration
\*---------------------------------------------------------------------------*/

class faceVelocity
{
    // Private Data

        const uniformGrid& grid_;

        //- The solids: open fractions, solid velocities, cell fractions
        const solidGeometry& solids_;

        //- Face-normal velocity per direction
        FixedList<scalarField, 3> u_;

        //- Particle weight gathered per face
        FixedList<scalarField, 3> weight_;

        //- Known value
        FixedList<List<bool>, 3> valid_;

        //- Offsets of the 2^nDim stencil corners, per direction
        List<labelVector> corners_;

        //- The interpolation stencil of the faces of each direction
        FixedList<gridStencil, 3> stencil_;

        //- Work lists for extrapolation
        labelList front_;
        labelList next_;
        List<bool> queued_;


    // Private Member Functions

        //- The mean of the valid neighbours of face idx (direction d, at c;
        //  nf = grid_.nFaces(d), computed once by the caller's loop) into
        //  weight_[d][idx]; false where it has none
        bool neighbourMean
        (
            const direction d,
            const labelVector& nf,
            const label idx,
            const labelVector& c
        );

        //- The first layer of extrapolation: front_, its size returned
        label firstFront(const direction d);

        //- The next layer from the first nFront of front_ (overwritten)
        label nextFront(const direction d, const label nFront);

        //- Liquid cell c with every face neighbour liquid or wholly solid
        bool submergedCell(const List<bool>& liquid, const label c) const;


public:

    // Constructors

        explicit faceVelocity(const solidGeometry& solids);


    // Member Functions

        const uniformGrid& grid() const { return grid_; }

        scalarField& u(const direction d) { return u_[d]; }
        const scalarField& u(const direction d) const { return u_[d]; }

        scalarField& weight(const direction d) { return weight_[d]; }
        const scalarField& weight(const direction d) const
        {
            return weight_[d];
        }

        List<bool>& valid(const direction d) { return valid_[d]; }
        const List<bool>& valid(const direction d) const { return valid_[d]; }

        //- The solids
        const solidGeometry& solids() const { return solids_; }

        //- Open fraction of the faces of direction d
        const scalarField& open(const direction d) const
        {
            return solids_.open(d);
        }

        //- Solid normal velocity on the faces of direction d
        const scalarField& uSolid(const direction d) const
        {
            return solids_.uSolid(d);
        }

        //- Fluid volume fraction per structured cell
        const scalarField& cellFraction() const
        {
            return solids_.cellFraction();
        }

        //- Number of stencil corners (4 in 2D, 8 in 3D)
        label nCorners() const { return corners_.size(); }

        //- Flat offsets of the stencil corners of direction d
        const label* cornerOffsets(const direction d) const
        {
            return stencil_[d].offsets();
        }

        //- The interpolation stencil of the d-component
        const gridStencil& stencil(const direction d) const
        {
            return stencil_[d];
        }

        //- Stencil of the d-component at p: flat index of the lower
        //  corner and the nCorners() weights (order of corners())
        inline label stencil
        (
            const direction d,
            const point& p,
            scalar* w
        ) const;

        //- Stencil corner offsets (2^nDim of them)
        const List<labelVector>& corners() const { return corners_; }

        //- Zero values and weights, mark all faces invalid
        void clear();

        //- Divide gathered sums by weights; faces with weight become valid
        void normalise();

        //- Extrapolate valid values into invalid faces, nLayers deep
        void extrapolate(const label nLayers);

        //- Set closed faces (open == 0) to the solid velocity, except
        //  those inside a fixed solid (they keep the fluid's, extrapolated:
        //  free slip). Partly open faces keep the fluid's velocity, except
        //  those of fixed solids next to a cell that is not submerged
        //  (liquid with every face neighbour liquid or solid): those are
        //  blended, u = A u + (1 - A) uSolid
        void constrain(const List<bool>& liquid);

        //- Scale partly open faces by their open fraction (solids at rest:
        //  for displacement fields)
        void closeSolids();

        //- Zero the faces of open patches (displacement fields: nothing
        //  is moved out through them)
        void closeOpen();

        //- Add a uniform acceleration times dt to the valid faces
        void addAcceleration(const vector& a, const scalar dt);

        //- Explicit viscous diffusion of valid faces (substepped); the
        //  faces next to a noSlip or moving wall take its velocity as a
        //  Dirichlet value at the wall (boundaryConditions::wallFaces)
        void diffuse(const scalar nu, const scalar dt);

        //- Velocity at p (multilinear on the staggered grid)
        inline vector interpolate(const point& p) const;

        //- Velocity at p of the field fu (same layout as u)
        inline vector interpolate
        (
            const FixedList<scalarField, 3>& fu,
            const point& p
        ) const;

        //- Access to all components
        const FixedList<scalarField, 3>& components() const { return u_; }

        //- Cell-centre velocity (mean of each cell's two faces per direction)
        void reconstruct(volVectorField& U) const;

        //- Largest |u_d|/h_d over valid faces
        scalar maxCourantRate() const;
};


// * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * * //

inline label faceVelocity::stencil
(
    const direction d,
    const point& p,
    scalar* w
) const
{
    return stencil_[d].weights(p, w);
}


inline vector faceVelocity::interpolate
(
    const FixedList<scalarField, 3>& fu,
    const point& p
) const
{
    vector result(Zero);
    scalar w[8];
    for (direction d = 0; d < 3; ++d)
    {
        const gridStencil& st = stencil_[d];
        if (!st.nDim()) continue;
        const scalar* ud = fu[d].cdata() + st.weights(p, w);
        const label* off = st.offsets();
        scalar s = 0;
        for (label c = 0; c < st.nCorners(); ++c)
        {
            s += w[c]*ud[off[c]];
        }
        result[d] = s;
    }
    return result;
}


inline vector faceVelocity::interpolate(const point& p) const
{
    return interpolate(u_, p);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
