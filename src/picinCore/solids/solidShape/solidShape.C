/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "solidShape.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(solidShape, 0);
    defineRunTimeSelectionTable(solidShape, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidShape::solidShape(const word& name, const uniformGrid& grid)
:
    name_(name),
    grid_(grid),
    offset_(Zero)
{}


// * * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::solidShape> Foam::solidShape::New
(
    const word& name,
    const dictionaryReader& dict,
    const uniformGrid& grid
)
{
    const word type(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown solid type " << type << " for solid " << name << nl
            << nl << "Valid solid types :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<solidShape>(cstrIter()(name, dict, grid));
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::solidShape::planeAxes(const label e, label& a, label& b) const
{
    a = -1;
    b = -1;
    for (label d = 0; d < 3; ++d)
    {
        if (d == e) continue;
        if (a < 0) a = d;
        else b = d;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::solidShape::setRotation(const scalar angle, const point&)
{
    if (angle != 0)
    {
        FatalErrorInFunction
            << "solid " << name_ << " of type " << type() << " cannot rotate"
            << exit(FatalError);
    }
}


void Foam::solidShape::setOrientation(const tensor& R, const point& pivot)
{
    const label e = grid_.emptyDir();
    if (e >= 0 && canRotate())
    {
        // 2D: R turns the section axes a towards b by the angle
        label a, b;
        planeAxes(e, a, b);
        setRotation(atan2(R(b, a), R(a, a)), pivot);
    }
    else if (mag(R - tensor::I) > 0)
    {
        FatalErrorInFunction
            << "solid " << name_ << " of type " << type() << " cannot turn"
            << " in 3D (a triSurface can)" << exit(FatalError);
    }
}


Foam::boundBox Foam::solidShape::bounds() const
{
    boundBox bb(localBounds());
    if (bb.valid())
    {
        bb.min() += offset_;
        bb.max() += offset_;
    }
    return bb;
}


Foam::scalar Foam::solidShape::solidFraction(const boundBox& cell) const
{
    return localSolidFraction
    (
        boundBox(cell.min() - offset_, cell.max() - offset_)
    );
}


Foam::scalar Foam::solidShape::faceSolidFraction
(
    const direction d,
    const boundBox& face
) const
{
    return localFaceSolidFraction
    (
        d,
        boundBox(face.min() - offset_, face.max() - offset_)
    );
}


Foam::scalar Foam::solidShape::distance(const point& p, vector& n) const
{
    return localDistance(p - offset_, n);
}


// ************************************************************************* //
