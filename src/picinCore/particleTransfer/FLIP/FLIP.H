/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::particleTransfers::FLIP

Description
    The FLIP/PIC blend of full-particle PIC (Brackbill & Ruppel 1986; Zhu &
    Bridson 2005):
        u_p <- r [u_p + I(u - u_old)] + (1 - r) I(u)
    with the FLIP ratio r (0: classical PIC, Harlow 1964; 1: pure FLIP).
    Where a model asks for PIC (weight w_p), r_p = (1 - w_p) r.

    \verbatim
        transfer    FLIP;
        FLIPCoeffs
        {
            ratio   0.97;
        }
    \endverbatim

SourceFiles
    FLIP.C

\*---------------------------------------------------------------------------*/

#ifndef particleTransfers_FLIP_H
#define particleTransfers_FLIP_H

#include "particleTransfer.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleTransfers
{

/*---------------------------------------------------------------------------*\
                            Class FLIP Declaration
\*---------------------------------------------------------------------------*/

class FLIP
:
    public particleTransfer
{
    // Private Data

        //- FLIP ratio
        scalar ratio_;


public:

    //- Runtime type information
    TypeName("FLIP");


    // Constructors

        FLIP(const uniformGrid& grid, const dictionaryReader& dict);


    //- Destructor
    virtual ~FLIP() = default;


    // Member Functions

        scalar ratio() const { return ratio_; }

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
