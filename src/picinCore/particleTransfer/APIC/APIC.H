/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::particleTransfers::APIC

Description
    Affine particle-in-cell (Jiang, Schroeder, Selle, Teran & Stomakhin 2015):
    each particle carries an affine velocity matrix C_p whose row d is the
    gradient of velocity component d. Particle to grid:
        u_f = sum w (u_p,d + C_p,d . (x_f - x_p)) / sum w,
    grid to particle:
        u_p = I(u),  C_p,d = sum grad(w) u_f  (gradient of the interpolant).
    Removes FLIP's noise without PIC's damping of rotational motion. Where a
    model asks for PIC (weight w_p), C_p is scaled by (1 - w_p).

    \verbatim
        transfer    APIC;
    \endverbatim

SourceFiles
    APIC.C

\*---------------------------------------------------------------------------*/

#ifndef particleTransfers_APIC_H
#define particleTransfers_APIC_H

#include "particleTransfer.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleTransfers
{

/*---------------------------------------------------------------------------*\
                            Class APIC Declaration
\*---------------------------------------------------------------------------*/

class APIC
:
    public particleTransfer
{
public:

    //- Runtime type information
    TypeName("APIC");


    // Constructors

        APIC(const uniformGrid& grid, const dictionaryReader& dict);


    //- Destructor
    virtual ~APIC() = default;


    // Member Functions

        virtual bool affine() const { return true; }

        virtual void gridToParticle
        (
            picinParticles& particles,
            const faceVelocity& U,
            const FixedList<scalarField, 3>& uOld,
            const UList<scalar>* picWeight
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace particleTransfers
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
