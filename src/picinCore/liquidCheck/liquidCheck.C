/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "liquidCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// Millimetres read as metres make a solid a thousand times too large; a
// solid ten times the grid's size is no placement slip
const Foam::scalar Foam::liquidCheck::unitsRatio = 10;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::boundBox Foam::liquidCheck::gridBounds() const
{
    const point lo(grid_.origin());
    return boundBox
    (
        lo,
        lo + cmptMultiply(vector(grid_.globalN()), grid_.spacing())
    );
}


Foam::scalar Foam::liquidCheck::sizeRatio(const solidShape& s) const
{
    const vector span(s.bounds().span());
    const vector gridSpan(gridBounds().span());
    scalar r = 0;
    for (direction d = 0; d < 3; ++d)
    {
        if (grid_.solved(d) && span[d] < GREAT)
        {
            r = max(r, span[d]/gridSpan[d]);
        }
    }
    return r;
}


void Foam::liquidCheck::cause(Ostream& os, const solidShape& s) const
{
    const boundBox bb(s.bounds());
    const scalar r = sizeRatio(s);
    if (s.type() == "triSurface" && r > unitsRatio)
    {
        os  << "    Solid " << s.name() << " (bounds " << bb.min() << " "
            << bb.max() << ") is " << r << " times the size of the mesh ("
            << gridBounds().min() << " " << gridBounds().max() << "): a"
            << " surface in millimetres read as metres? The triSurface"
            << " solid has no scale entry; scale the file, e.g."
            << " surfaceTransformPoints -scale '(0.001 0.001 0.001)'"
            << " in.stl out.stl" << nl;
    }
    else
    {
        os  << "    Solid " << s.name() << " (bounds " << bb.min() << " "
            << bb.max() << ") is placed over the water: check its"
            << " coordinates (and their units) against the water's region"
            << " (system/setFieldsDict)" << nl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::liquidCheck::liquidCheck(const uniformGrid& grid)
:
    grid_(grid)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::liquidCheck::checkLiquid(const volScalarField& alpha) const
{
    if (gMax(alpha.primitiveField()) > 0)
    {
        return;
    }
    FatalIOErrorInFunction(alpha.objectPath())
        << (alpha.instance()/alpha.name()).c_str()
        << " holds no liquid: it is zero"
        << " in every cell, so no particle is seeded and the run would end"
        << " with none" << nl
        << "    Run setFields (system/setFieldsDict) before picinFoam, or"
        << " give " << alpha.name() << " 1 in the water's cells"
        << exit(FatalIOError);
}


void Foam::liquidCheck::refuseCovered
(
    const volScalarField& alpha,
    const fileName& dictFile,
    const UPtrList<solidShape>& shapes,
    const word& what
) const
{
    const scalarField& a = alpha.primitiveField();
    const scalarField& V = alpha.mesh().V();
    const vectorField& C = alpha.mesh().C();
    const vector h(0.5*grid_.spacing());
    const scalar water = gSum(a*V);
    const fileName where(dictFile.path().name()/dictFile.name());

    FatalIOErrorInFunction(dictFile)
        << "the " << what << "s of " << where.c_str() << " leave no liquid:"
        << " every particle seeded from "
        << (alpha.instance()/alpha.name()).c_str() << " ("
        << water << " m^3 of water) lies inside them" << nl;
    label nCovering = 0;
    forAll(shapes, si)
    {
        const solidShape& s = shapes[si];
        scalar covered = 0;
        forAll(a, celli)
        {
            if (a[celli] <= 0) continue;
            const boundBox cell(C[celli] - h, C[celli] + h);
            covered += a[celli]*V[celli]*s.solidFraction(cell);
        }
        reduce(covered, sumOp<scalar>());
        if (covered <= 0) continue;
        ++nCovering;
        FatalIOError
            << "    " << what << " " << s.name() << " covers "
            << 100*covered/max(water, VSMALL) << "% of the water" << nl;
        cause(FatalIOError, s);
    }
    if (!nCovering)
    {
        FatalIOError
            << "    No " << what << " covers the water: its fraction (at most "
            << gMax(a) << ") seeds no particle at "
            << "particlesPerCell of constant/picinProperties" << nl;
    }
    FatalIOError << exit(FatalIOError);
}


// ************************************************************************* //
