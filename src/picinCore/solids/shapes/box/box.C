/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "box.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidShapes
{
    defineTypeNameAndDebug(box, 0);
    addToRunTimeSelectionTable(solidShape, box, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidShapes::box::box
(
    const word& name,
    const dictionaryReader& dict,
    const uniformGrid& grid
)
:
    solidShape(name, grid),
    min_(dict.get<point>("min")),
    max_(dict.get<point>("max"))
{
    for (direction d = 0; d < 3; ++d)
    {
        if (grid_.solved(d) && max_[d] <= min_[d])
        {
            FatalIOErrorInFunction(dict)
                << "solid " << name << ": max " << max_ << " must exceed min "
                << min_ << " in " << vector::componentNames[d]
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::boundBox Foam::solidShapes::box::localBounds() const
{
    return boundBox(min_, max_);
}


Foam::scalar Foam::solidShapes::box::localSolidFraction
(
    const boundBox& cell
) const
{
    scalar f = 1;
    for (direction d = 0; d < 3 && f > 0; ++d)
    {
        if (!grid_.solved(d)) continue;
        const scalar len = cell.max()[d] - cell.min()[d];
        const scalar o =
            min(cell.max()[d], max_[d]) - max(cell.min()[d], min_[d]);
        f *= o > 0 ? min(o/len, scalar(1)) : 0;
    }
    return f;
}


Foam::scalar Foam::solidShapes::box::localFaceSolidFraction
(
    const direction dn,
    const boundBox& face
) const
{
    const scalar x = face.min()[dn];
    if (x < min_[dn] || x > max_[dn]) return 0;

    scalar f = 1;
    for (direction d = 0; d < 3 && f > 0; ++d)
    {
        if (d == dn || !grid_.solved(d)) continue;
        const scalar len = face.max()[d] - face.min()[d];
        const scalar o =
            min(face.max()[d], max_[d]) - max(face.min()[d], min_[d]);
        f *= o > 0 ? min(o/len, scalar(1)) : 0;
    }
    return f;
}


Foam::scalar Foam::solidShapes::box::localDistance
(
    const point& p,
    vector& n
) const
{
    // Outside: distance to the box; inside: minus the distance to the
    // nearest side
    vector out(Zero);
    scalar inMax = -GREAT;
    label inDir = 0;
    scalar inSign = 1;
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;
        const scalar lo = min_[d] - p[d];
        const scalar hi = p[d] - max_[d];
        if (lo > 0) out[d] = -lo;
        else if (hi > 0) out[d] = hi;
        const scalar s = max(lo, hi);
        if (s > inMax)
        {
            inMax = s;
            inDir = d;
            inSign = hi > lo ? 1 : -1;
        }
    }
    const scalar dOut = mag(out);
    if (dOut > 0)
    {
        n = out/dOut;
        return dOut;
    }
    n = Zero;
    n[inDir] = inSign;
    return inMax;
}


// ************************************************************************* //
