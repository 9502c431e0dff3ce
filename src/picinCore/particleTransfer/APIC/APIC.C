/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "APIC.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleTransfers
{
    defineTypeNameAndDebug(APIC, 0);
    addToRunTimeSelectionTable(particleTransfer, APIC, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleTransfers::APIC::APIC
(
    const uniformGrid& grid,
    const dictionaryReader& dict
)
:
    particleTransfer(typeName, grid, dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleTransfers::APIC::gridToParticle
(
    picinParticles& particles,
    const faceVelocity& U,
    const FixedList<scalarField, 3>& uOld,
    const UList<scalar>* picWeight
) const
{
    const DynamicList<point>& x = particles.x();
    DynamicList<vector>& up = particles.u();
    DynamicList<tensor>& C = particles.C();
    const label nC = U.nCorners();
    scalar w[8];
    vector gradW[8];

    forAll(x, i)
    {
        vector u(Zero);
        tensor Cp(Zero);
        for (direction d = 0; d < 3; ++d)
        {
            if (!grid_.solved(d)) continue;
            const scalar* ud =
                U.u(d).cdata() + U.stencil(d).weights(x[i], w, gradW);
            const label* off = U.cornerOffsets(d);
            scalar s = 0;
            vector g(Zero);
            for (label c = 0; c < nC; ++c)
            {
                const scalar v = ud[off[c]];
                s += w[c]*v;
                g += gradW[c]*v;
            }
            u[d] = s;
            // Row d of C
            Cp[3*d] = g.x();
            Cp[3*d + 1] = g.y();
            Cp[3*d + 2] = g.z();
        }
        up[i] = u;
        C[i] = picWeight ? (1 - (*picWeight)[i])*Cp : Cp;
    }
}


// ************************************************************************* //
