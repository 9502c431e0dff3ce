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
    const dictionaryReader& dict
)
:
    particleTransfer(typeName, grid, dict),
    ratio_(coeffs(typeName, dict).getOrDefault<scalar>("ratio", 0.97))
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

    const uniformGrid& grid = U.grid();
    const label nC = U.nCorners();
    scalar w[8];

    forAll(x, i)
    {
        const scalar r = picWeight ? (1 - (*picWeight)[i])*ratio_ : ratio_;
        vector& u = up[i];
        for (direction d = 0; d < 3; ++d)
        {
            if (!grid.solved(d)) continue;
            // One stencil for the new and the old field
            const label base = U.stencil(d, x[i], w);
            const label* off = U.cornerOffsets(d);
            const scalar* un = uNew[d].cdata() + base;
            const scalar* uo = uOld[d].cdata() + base;
            scalar sn = 0, so = 0;
            for (label c = 0; c < nC; ++c)
            {
                sn += w[c]*un[off[c]];
                so += w[c]*uo[off[c]];
            }
            // r (u_p + un - uo) + (1 - r) un
            u[d] = sn + r*(u[d] - so);
        }
    }
}


// ************************************************************************* //
