/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::particleTransfer

Description
    Abstract base of the particle <-> grid velocity transfers, selected at
    run time in constant/picinProperties:
    \verbatim
        transfer    FLIP;               // FLIP (FLIP/PIC blend) or APIC
        FLIPCoeffs  { ratio 0.97; }     // 0: pure PIC, 1: pure FLIP
    \endverbatim

    particleToGrid() gathers the weighted average of the particle velocities
    on every face with the multilinear hat kernel centred on the face
    (Zhu & Bridson 2005); gridToParticle() updates the particles from the
    projected field. A per-particle PIC weight (1: pure PIC), set by models
    such as a relaxation zone, lets part of the domain revert to PIC.

SourceFiles
    particleTransfer.C

\*---------------------------------------------------------------------------*/

#ifndef particleTransfer_H
#define particleTransfer_H

#include "picinParticles.H"
#include "faceVelocity.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "dictionaryReader.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class particleTransfer Declaration
\*---------------------------------------------------------------------------*/

class particleTransfer
{
protected:

    // Protected Data

        const uniformGrid& grid_;


    // Protected Member Functions

        //- The coefficients of a type (<type>Coeffs, may be absent)
        static const dictionaryReader& coeffs
        (
            const word& type,
            const dictionaryReader& dict
        );

        //- Gather particle velocities (with the affine term when affine)
        void gather
        (
            const picinParticles& particles,
            faceVelocity& U,
            const bool affine
        ) const;


public:

    //- Runtime type information
    TypeName("particleTransfer");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            particleTransfer,
            dictionary,
            (
                const uniformGrid& grid,
                const dictionaryReader& dict
            ),
            (grid, dict)
        );


    // Constructors

        particleTransfer
        (
            const word& type,
            const uniformGrid& grid,
            const dictionaryReader& dict
        );


    //- Select from dictionary (entry "transfer", default FLIP)
    static autoPtr<particleTransfer> New
    (
        const uniformGrid& grid,
        const dictionaryReader& dict
    );



    //- Destructor
    virtual ~particleTransfer() = default;


    // Member Functions

        //- Does the scheme carry an affine matrix per particle?
        virtual bool affine() const { return false; }

        //- Particle to grid: weighted averages on faces; sets the weights
        //  and the valid flags of U
        virtual void particleToGrid
        (
            const picinParticles& particles,
            faceVelocity& U
        ) const;

        //- Grid to particle from the new field U and the field uOld that
        //  particleToGrid gave. picWeight (may be null): per particle,
        //  1 for pure PIC, 0 for the scheme as configured.
        virtual void gridToParticle
        (
            picinParticles& particles,
            const faceVelocity& U,
            const FixedList<scalarField, 3>& uOld,
            const UList<scalar>* picWeight
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
