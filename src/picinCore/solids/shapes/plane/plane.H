/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::solidShapes::plane

Description
    The half-space on one side of a plane normal to a grid axis: a piston
    paddle, or a wall placed inside the grid. Fractions are exact.

Usage
    \table
        Property | Description                          | Required | Default
        type     | plane                                | yes      |
        axis     | plane normal: x, y or z              | yes      |
        position | plane position along the axis        | yes      |
        side     | the solid side: low or high          | no       | low
    \endtable

    \verbatim
    wall { type plane; axis x; position 0.1; side low; }
    \endverbatim

SourceFiles
    plane.C

\*---------------------------------------------------------------------------*/

#ifndef solidShapes_plane_H
#define solidShapes_plane_H

#include "solidShape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidShapes
{

/*---------------------------------------------------------------------------*\
                            Class plane Declaration
\*---------------------------------------------------------------------------*/

class plane
:
    public solidShape
{
    // Private Data

        //- Plane normal
        direction axis_;

        //- Position along the axis
        scalar position_;

        //- +1: solid below the plane, -1: above
        scalar sign_;


protected:

    // Protected Member Functions

        virtual boundBox localBounds() const;
        virtual scalar localSolidFraction(const boundBox& cell) const;
        virtual scalar localFaceSolidFraction
        (
            const direction d,
            const boundBox& face
        ) const;
        virtual scalar localDistance(const point& p, vector& n) const;


public:

    //- Runtime type information
    TypeName("plane");


    // Constructors

        plane
        (
            const word& name,
            const dictionaryReader& dict,
            const uniformGrid& grid
        );

        //- The solid side low (below position) of a plane normal to axis
        plane
        (
            const word& name,
            const uniformGrid& grid,
            const direction axis,
            const scalar position
        );


    //- Destructor
    virtual ~plane() = default;


    // Member Functions



    // Member Functions

        direction axis() const { return axis_; }

        //- Plane position in the current placement
        scalar position() const { return position_ + offset_[axis_]; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidShapes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
