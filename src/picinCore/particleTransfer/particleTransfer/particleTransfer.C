/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "particleTransfer.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(particleTransfer, 0);
    defineRunTimeSelectionTable(particleTransfer, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleTransfer::particleTransfer
(
    const word& type,
    const uniformGrid& grid,
    const dictionary& dict
)
:
    grid_(grid),
    coeffs_(dict.subOrEmptyDict(type + "Coeffs"))
{}


// * * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::particleTransfer> Foam::particleTransfer::New
(
    const uniformGrid& grid,
    const dictionary& dict
)
{
    const word type(dict.getOrDefault<word>("transfer", "FLIP"));

    Info<< "Selecting particle transfer " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown transfer " << type << nl << nl
            << "Valid transfer types :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<particleTransfer>(cstrIter()(grid, dict));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleTransfer::gather
(
    const picinParticles& particles,
    faceVelocity& U,
    const bool affine
) const
{
    U.clear();

    const DynamicList<point>& x = particles.x();
    const DynamicList<vector>& up = particles.u();
    const DynamicList<tensor>& C = particles.C();
    const List<labelVector>& corners = U.corners();
    const vector& h = grid_.spacing();

    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;

        scalarField& ud = U.u(d);
        scalarField& wd = U.weight(d);
        const labelVector nf(grid_.nFaces(d));
        const point o(grid_.localOrigin());
        labelVector b;
        vector f;

        forAll(x, i)
        {
            grid_.faceStencil(d, x[i], b, f);
            const scalar upd = up[i][d];
            vector cd(Zero);
            point xb(Zero);
            if (affine)
            {
                cd = vector(C[i][3*d], C[i][3*d + 1], C[i][3*d + 2]);
                // Position of the base face
                xb = point
                (
                    o.x() + (b.x() + (d == 0 ? 0 : 0.5))*h.x(),
                    o.y() + (b.y() + (d == 1 ? 0 : 0.5))*h.y(),
                    o.z() + (b.z() + (d == 2 ? 0 : 0.5))*h.z()
                );
            }
            forAll(corners, ci)
            {
                const labelVector& c = corners[ci];
                const scalar w =
                    (c.x() ? f.x() : 1 - f.x())
                   *(c.y() ? f.y() : 1 - f.y())
                   *(c.z() ? f.z() : 1 - f.z());
                const label idx =
                    (b.x() + c.x())
                  + nf.x()*((b.y() + c.y()) + nf.y()*(b.z() + c.z()));
                scalar v = upd;
                if (affine)
                {
                    for (direction e = 0; e < 3; ++e)
                    {
                        if (grid_.solved(e))
                        {
                            v += cd[e]*(xb[e] + c[e]*h[e] - x[i][e]);
                        }
                    }
                }
                ud[idx] += w*v;
                wd[idx] += w;
            }
        }
    }

    U.normalise();
}


void Foam::particleTransfer::particleToGrid
(
    const picinParticles& particles,
    faceVelocity& U
) const
{
    gather(particles, U, affine());
}


// ************************************************************************* //
