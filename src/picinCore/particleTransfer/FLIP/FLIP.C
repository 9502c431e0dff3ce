/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "FLIP.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleTransfers
{
    defineTypeNameAndDebug(FLIP, 0);
    addToRunTimeSelectionTable(particleTransfer, FLIP, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleTransfers::FLIP::FLIP
(
    const uniformGrid& grid,
    const dictionary& dict
)
:
    particleTransfer(typeName, grid, dict),
    ratio_(coeffs_.getOrDefault<scalar>("ratio", 0.97))
{
    if (ratio_ < 0 || ratio_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "FLIPCoeffs.ratio " << ratio_ << " out of range [0, 1]"
            << exit(FatalIOError);
    }
    Info<< "    FLIP ratio " << ratio_ << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleTransfers::FLIP::gridToParticle
(
    picinParticles& particles,
    const faceVelocity& U,
    const FixedList<scalarField, 3>& uOld,
    const UList<scalar>* picWeight
) const
{
    const DynamicList<point>& x = particles.x();
    DynamicList<vector>& up = particles.u();
    const FixedList<scalarField, 3>& uNew = U.components();

    forAll(x, i)
    {
        const vector un(U.interpolate(uNew, x[i]));
        const vector uo(U.interpolate(uOld, x[i]));
        const scalar r = picWeight ? (1 - (*picWeight)[i])*ratio_ : ratio_;
        // r (u_p + un - uo) + (1 - r) un
        up[i] = un + r*(up[i] - uo);
    }
}


// ************************************************************************* //
