/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::solidShapes::planarSolid

Description
    A solid whose section normal to one axis (the extrusion axis: the empty
    direction in 2D) is a planarRegion, the same all along the axis. Its
    fractions are exact: cell fractions are clipped areas, face fractions
    clipped lengths (faces across the axis) or clipped areas (faces normal
    to it, 3D).

    The base of the polygon and, in 2D, of the triSurface solids.

SourceFiles
    planarSolid.C

\*---------------------------------------------------------------------------*/

#ifndef solidShapes_planarSolid_H
#define solidShapes_planarSolid_H

#include "solidShape.H"
#include "planarRegion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidShapes
{

/*---------------------------------------------------------------------------*\
                         Class planarSolid Declaration
\*---------------------------------------------------------------------------*/

class planarSolid
:
    public solidShape
{
protected:

    // Protected Data

        //- Extrusion axis and the two axes of the section plane
        label axis_;
        label a_;
        label b_;

        //- The section
        planarRegion region_;

        //- The outline before any rotation (kept from the first
        //  setRotation on) and the current angle
        List<List<vector2D>> reference_;
        scalar angle_;


    // Protected Member Functions

        //- Section coordinates of p
        vector2D project(const point& p) const
        {
            return vector2D(p[a_], p[b_]);
        }

        //- Set the extrusion axis (and the section axes)
        void setAxis(const label axis);

        //- FatalIOError naming dict if the section crosses itself or is
        //  degenerate
        void checkRegion(const dictionary& dict) const;

        virtual boundBox localBounds() const;
        virtual scalar localSolidFraction(const boundBox& cell) const;
        virtual scalar localFaceSolidFraction
        (
            const direction d,
            const boundBox& face
        ) const;
        virtual scalar localDistance(const point& p, vector& n) const;


public:

    // Constructors

        planarSolid(const word& name, const uniformGrid& grid);


    //- Destructor
    virtual ~planarSolid() = default;


    // Member Functions

        const planarRegion& region() const { return region_; }

        //- In 2D: about the extrusion axis (a 3D polygon does not turn)
        virtual bool canRotate() const { return grid_.nDim() == 2; }

        //- The section rotated by angle about pivot from its reference
        //  outline
        virtual void setRotation(const scalar angle, const point& pivot);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidShapes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
