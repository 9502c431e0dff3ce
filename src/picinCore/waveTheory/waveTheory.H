/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Namespace
    Foam::waveTheory

Description
    Linear wave theory used by wave makers and gauges:
      - dispersion relation w^2 = g k tanh(k h), solved by Newton's method,
      - Biesel's piston transfer function H/S = 4 sinh^2(kh)/(2kh + sinh 2kh)
        (Chen et al. 2016 eq. 7; S the full stroke),
      - Madsen's (1971) second-order piston amplitude.

SourceFiles
    waveTheory.C

\*---------------------------------------------------------------------------*/

#ifndef waveTheory_H
#define waveTheory_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace waveTheory
{

//- Wave number of angular frequency omega in depth h
scalar waveNumber(const scalar omega, const scalar h, const scalar g);

//- Piston transfer function H/S for kh
scalar pistonTransfer(const scalar kh);

//- Madsen's second-order stroke amplitude e2 for wave height H
scalar madsenSecondOrder(const scalar H, const scalar k, const scalar h);

} // End namespace waveTheory
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
