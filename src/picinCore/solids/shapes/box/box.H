/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::solidShapes::box

Description
    An axis-aligned box solid. Fractions are exact (products of overlaps);
    in 2D the empty direction's components are not used.

Usage
    \table
        Property | Description                     | Required | Default
        type     | box                             | yes      |
        min      | lower corner                    | yes      |
        max      | upper corner                    | yes      |
        resolution | a rigid body's box that turns in 3D: samples per direction per cut cell of its triSurface (rigidBody.H) | no | 8
    \endtable

    \verbatim
    block { type box; min (0.3 0 0); max (0.4 0.1 1); }
    \endverbatim

SourceFiles
    box.C

\*---------------------------------------------------------------------------*/

#ifndef solidShapes_box_H
#define solidShapes_box_H

#include "solidShape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidShapes
{

/*---------------------------------------------------------------------------*\
                             Class box Declaration
\*---------------------------------------------------------------------------*/

class box
:
    public solidShape
{
    // Private Data

        point min_;
        point max_;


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
    TypeName("box");


    // Constructors

        box
        (
            const word& name,
            const dictionaryReader& dict,
            const uniformGrid& grid
        );


    //- Destructor
    virtual ~box() = default;


    // Member Functions

};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidShapes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
