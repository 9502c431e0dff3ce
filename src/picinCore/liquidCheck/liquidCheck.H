/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::liquidCheck

Description
    Refuses a case that would start with no liquid, before its first time
    step and before anything is written: a run with no particle goes to its
    end and exits 0, its answer empty.

    With no water in the seeding field (alpha.water zero everywhere) the
    cause is setFields not run. With water only where solids are, the
    refusal names the dictionary (constant/solids), each
    solid that covers the water, the share of the water it covers and the
    likely cause: a triSurface many times the size of the mesh is an STL
    in millimetres read as metres (the triSurface solid has no scale
    entry: surfaceTransformPoints scales the file); otherwise the solid is
    placed over the water.

SourceFiles
    liquidCheck.C

\*---------------------------------------------------------------------------*/

#ifndef liquidCheck_H
#define liquidCheck_H

#include "volFields.H"
#include "solidShape.H"
#include "UPtrList.H"
#include "uniformGrid.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class liquidCheck Declaration
\*---------------------------------------------------------------------------*/

class liquidCheck
{
    // Private Data

        //- The grid of the solids
        const uniformGrid& grid_;


    // Private Member Functions

        //- The box of the grid
        boundBox gridBounds() const;

        //- The largest ratio of the solid's extent to the grid's along a
        //  solved direction
        scalar sizeRatio(const solidShape& s) const;

        //- The likely cause for solid s covering the water, and the fix
        void cause(Ostream& os, const solidShape& s) const;


public:

    // Static Data

        //- A triSurface this many times the grid's size is taken for a
        //  surface in millimetres read as metres
        static const scalar unitsRatio;


    // Constructors

        //- For the solids of grid
        explicit liquidCheck(const uniformGrid& grid);


    // Member Functions

        //- FatalIOError naming the file of alpha if it holds no liquid
        //  (setFields not run)
        void checkLiquid(const volScalarField& alpha) const;

        //- FatalIOError naming dictFile and the shapes of it that cover
        //  the liquid of alpha (when no particle is left of it); what
        //  names them (solid)
        void refuseCovered
        (
            const volScalarField& alpha,
            const fileName& dictFile,
            const UPtrList<solidShape>& shapes,
            const word& what
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
