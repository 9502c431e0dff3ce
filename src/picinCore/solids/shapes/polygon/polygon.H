/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::solidShapes::polygon

Description
    A polygon solid: a bar, a slope, a dike section. The points go around
    the solid in either direction; their component along the extrusion
    axis is not used. In 2D the extrusion axis is the empty direction; in
    3D the polygon is extruded all across the grid along 'axis'. Fractions
    are exact.

Usage
    \table
        Property | Description                          | Required | Default
        type     | polygon                              | yes      |
        points   | the corners, in order (at least 3)   | yes      |
        axis     | extrusion axis: x, y or z            | in 3D    | the empty direction
    \endtable

    \verbatim
    bar
    {
        type    polygon;
        points  ((6 0 0) (12 0 0.3) (14 0 0.3) (17 0 0));
    }
    \endverbatim

SourceFiles
    polygon.C

\*---------------------------------------------------------------------------*/

#ifndef solidShapes_polygon_H
#define solidShapes_polygon_H

#include "planarSolid.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidShapes
{

/*---------------------------------------------------------------------------*\
                           Class polygon Declaration
\*---------------------------------------------------------------------------*/

class polygon
:
    public planarSolid
{
public:

    //- Runtime type information
    TypeName("polygon");


    // Constructors

        polygon
        (
            const word& name,
            const dictionaryReader& dict,
            const uniformGrid& grid
        );


    //- Destructor
    virtual ~polygon() = default;


    // Member Functions

};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidShapes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
