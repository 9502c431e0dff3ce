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
    const dictionary& dict
)
:
    particleTransfer(typeName, grid, dict)
{
    // No coefficients
    checkCoeffs(wordList());
}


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
    const List<labelVector>& corners = U.corners();
    const vector& rh = grid_.rSpacing();

    forAll(x, i)
    {
        vector u(Zero);
        tensor Cp(Zero);
        labelVector b;
        vector f;
        for (direction d = 0; d < 3; ++d)
        {
            if (!grid_.solved(d)) continue;
            grid_.faceStencil(d, x[i], b, f);
            const scalarField& ud = U.u(d);
            const labelVector nf(grid_.nFaces(d));
            scalar s = 0;
            vector g(Zero);
            forAll(corners, ci)
            {
                const labelVector& c = corners[ci];
                const scalar wx = c.x() ? f.x() : 1 - f.x();
                const scalar wy = c.y() ? f.y() : 1 - f.y();
                const scalar wz = c.z() ? f.z() : 1 - f.z();
                const label idx =
                    (b.x() + c.x())
                  + nf.x()*((b.y() + c.y()) + nf.y()*(b.z() + c.z()));
                const scalar v = ud[idx];
                s += wx*wy*wz*v;
                // Gradient of the multilinear weight
                if (grid_.solved(0))
                {
                    g.x() += (c.x() ? rh.x() : -rh.x())*wy*wz*v;
                }
                if (grid_.solved(1))
                {
                    g.y() += (c.y() ? rh.y() : -rh.y())*wx*wz*v;
                }
                if (grid_.solved(2))
                {
                    g.z() += (c.z() ? rh.z() : -rh.z())*wx*wy*v;
                }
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
