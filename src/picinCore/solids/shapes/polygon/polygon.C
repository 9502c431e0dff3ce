/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "polygon.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidShapes
{
    defineTypeNameAndDebug(polygon, 0);
    addToRunTimeSelectionTable(solidShape, polygon, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidShapes::polygon::polygon
(
    const word& name,
    const dictionaryReader& dict,
    const uniformGrid& grid
)
:
    planarSolid(name, grid)
{
    if (grid_.nDim() == 2)
    {
        const label e = grid_.emptyDir();
        if (dict.found("axis") && uniformGrid::readAxis(dict) != e)
        {
            FatalIOErrorInFunction(dict)
                << "solid " << name << ": in this 2D mesh the polygon lies"
                << " in the solved plane; axis must be the empty direction "
                << vector::componentNames[e] << " (or left out)"
                << exit(FatalIOError);
        }
        setAxis(e);
    }
    else
    {
        if (!dict.found("axis"))
        {
            FatalIOErrorInFunction(dict)
                << "solid " << name << ": a polygon in a 3D mesh needs the"
                << " extrusion axis: axis x, y or z" << exit(FatalIOError);
        }
        setAxis(uniformGrid::readAxis(dict));
    }

    const List<point> pts(dict.get<List<point>>("points"));
    if (pts.size() < 3)
    {
        FatalIOErrorInFunction(dict)
            << "solid " << name << ": points has " << pts.size()
            << " corners; a polygon needs at least 3" << exit(FatalIOError);
    }
    List<List<vector2D>> loops(1, List<vector2D>(pts.size()));
    forAll(pts, i)
    {
        loops[0][i] = project(pts[i]);
    }
    region_ = planarRegion(loops);
    checkRegion(dict);
}


// ************************************************************************* //
