/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "waveTheory.H"
#include "error.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::scalar Foam::waveTheory::waveNumber
(
    const scalar omega,
    const scalar h,
    const scalar g
)
{
    // Start from the deep- or shallow-water value, whichever is larger
    scalar k = max(sqr(omega)/g, omega/sqrt(g*h));
    for (label iter = 0; iter < 100; ++iter)
    {
        const scalar t = tanh(k*h);
        const scalar f = g*k*t - sqr(omega);
        const scalar df = g*t + g*k*h*(1 - sqr(t));
        const scalar dk = f/df;
        k -= dk;
        if (mag(dk) < 1e-14*k) return k;
    }
    FatalErrorInFunction
        << "No convergence of the dispersion relation for omega " << omega
        << ", h " << h << abort(FatalError);
    return k;
}


Foam::scalar Foam::waveTheory::pistonTransfer(const scalar kh)
{
    return 4*sqr(sinh(kh))/(2*kh + sinh(2*kh));
}


Foam::scalar Foam::waveTheory::madsenSecondOrder
(
    const scalar H,
    const scalar k,
    const scalar h
)
{
    const scalar kh = k*h;
    const scalar m1 = pistonTransfer(kh);
    return sqr(H)/(32*h)*(3*cosh(kh)/pow3(sinh(kh)) - 2/m1);
}


// ************************************************************************* //
