/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "plane.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidShapes
{
    defineTypeNameAndDebug(plane, 0);
    addToRunTimeSelectionTable(solidShape, plane, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidShapes::plane::plane
(
    const word& name,
    const dictionaryReader& dict,
    const uniformGrid& grid
)
:
    solidShape(name, grid),
    axis_(uniformGrid::readAxis(dict, "axis")),
    position_(dict.get<scalar>("position")),
    sign_(1)
{
    const word side(dict.getOrDefault<word>("side", "low"));
    if (side == "high")
    {
        sign_ = -1;
    }
    else if (side != "low")
    {
        FatalIOErrorInFunction(dict)
            << "solid " << name << ": side " << side
            << " unknown: low or high (the solid side of the plane)"
            << exit(FatalIOError);
    }
    if (!grid_.solved(axis_))
    {
        FatalIOErrorInFunction(dict)
            << "solid " << name << ": axis "
            << vector::componentNames[axis_]
            << " is the empty direction of this 2D mesh"
            << exit(FatalIOError);
    }
}


Foam::solidShapes::plane::plane
(
    const word& name,
    const uniformGrid& grid,
    const direction axis,
    const scalar position
)
:
    solidShape(name, grid),
    axis_(axis),
    position_(position),
    sign_(1)
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::boundBox Foam::solidShapes::plane::localBounds() const
{
    point lo(-GREAT, -GREAT, -GREAT), hi(GREAT, GREAT, GREAT);
    if (sign_ > 0) hi[axis_] = position_;
    else lo[axis_] = position_;
    return boundBox(lo, hi);
}


Foam::scalar Foam::solidShapes::plane::localSolidFraction
(
    const boundBox& cell
) const
{
    const scalar lo = cell.min()[axis_], hi = cell.max()[axis_];
    const scalar below = min(max((position_ - lo)/(hi - lo), scalar(0)), scalar(1));
    return sign_ > 0 ? below : 1 - below;
}


Foam::scalar Foam::solidShapes::plane::localFaceSolidFraction
(
    const direction d,
    const boundBox& face
) const
{
    if (d == axis_)
    {
        // On the plane or behind it: closed
        const scalar x = face.min()[d];
        return sign_*(position_ - x) >= 0 ? 1 : 0;
    }
    return localSolidFraction(face);
}


Foam::scalar Foam::solidShapes::plane::localDistance
(
    const point& p,
    vector& n
) const
{
    n = Zero;
    n[axis_] = sign_;
    return sign_*(p[axis_] - position_);
}


// ************************************************************************* //
