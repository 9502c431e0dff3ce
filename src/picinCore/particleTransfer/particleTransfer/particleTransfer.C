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
    const dictionaryReader& dict
)
:
    grid_(grid)
{
    // Recorded read: an entry in the coefficients of another type is named
    coeffs(type, dict);
}


// * * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::particleTransfer> Foam::particleTransfer::New
(
    const uniformGrid& grid,
    const dictionaryReader& dict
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

    // The coefficients of the other types may stay in the file, as in
    // OpenFOAM's own model dictionaries: known, not read
    for (const word& other : dictionaryConstructorTablePtr_->sortedToc())
    {
        dict.found(other + "Coeffs");
    }

    return autoPtr<particleTransfer>(cstrIter()(grid, dict));
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

const Foam::dictionaryReader& Foam::particleTransfer::coeffs
(
    const word& type,
    const dictionaryReader& dict
)
{
    return dict.subOrEmptyDict(type + "Coeffs");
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
    const label nC = U.nCorners();
    const vector& h = grid_.spacing();
    const point o(grid_.localOrigin());
    const label n = x.size();
    scalar w[8];

    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;

        scalar* ud = U.u(d).data();
        scalar* wd = U.weight(d).data();
        const label* off = U.cornerOffsets(d);

        if (!affine)
        {
            for (label i = 0; i < n; ++i)
            {
                const label base = U.stencil(d, x[i], w);
                const scalar v = up[i][d];
                for (label c = 0; c < nC; ++c)
                {
                    ud[base + off[c]] += w[c]*v;
                    wd[base + off[c]] += w[c];
                }
            }
            continue;
        }

        // APIC: u_f = u_p + C_p,d . (x_f - x_p)
        const labelVector nf(grid_.nFaces(d));
        for (label i = 0; i < n; ++i)
        {
            const label base = U.stencil(d, x[i], w);
            const labelVector b(grid_.faceIJK(d, base));
            const vector cd(C[i][3*d], C[i][3*d + 1], C[i][3*d + 2]);
            // Position of the base face, relative to the particle
            vector dx0;
            for (direction e = 0; e < 3; ++e)
            {
                dx0[e] =
                    grid_.solved(e)
                  ? o[e] + (b[e] + (e == d ? 0 : 0.5))*h[e] - x[i][e]
                  : 0;
            }
            const scalar v0 = up[i][d] + (cd & dx0);
            for (label c = 0; c < nC; ++c)
            {
                const labelVector& cc = corners[c];
                const scalar v =
                    v0 + cd.x()*cc.x()*h.x() + cd.y()*cc.y()*h.y()
                  + cd.z()*cc.z()*h.z();
                ud[base + off[c]] += w[c]*v;
                wd[base + off[c]] += w[c];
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
