/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::uniformState

Description
    A dictionary <time>/uniform/<name>: the state a class carries from one
    step to the next, written with each write time so that a restart
    continues the run. Read when its file is there (found() says so; a
    time written without it starts afresh), written with every digit of
    its scalars: the fields of a binary run are exact, and a state rounded
    to writePrecision would make the restarted run depart from the one it
    continues.

    \verbatim
        uniformState state("picinState", mesh);
        if (state.found()) accelRate_ = state.get<scalar>("accelRate");
        ...
        uniformState out("picinState", mesh, false);
        out.add("accelRate", accelRate_);
        out.write();
    \endverbatim

SourceFiles
    uniformState.C

\*---------------------------------------------------------------------------*/

#ifndef uniformState_H
#define uniformState_H

#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class uniformState Declaration
\*---------------------------------------------------------------------------*/

class uniformState
:
    public IOdictionary
{
    // Private Data

        //- Was the dictionary read from its file?
        bool found_;


    // Private Member Functions

        //- The IOobject of <time>/uniform/<name>: MUST_READ when read is
        //  asked for and the file is there, else NO_READ
        static IOobject stateIO
        (
            const word& name,
            const objectRegistry& obr,
            const bool read
        );


public:

    // Constructors

        //- <time>/uniform/<name> of the current time of obr, read if
        //  asked for and present (empty otherwise)
        uniformState
        (
            const word& name,
            const objectRegistry& obr,
            const bool read = true
        );


    // Member Functions

        //- Was it read from its file?
        bool found() const { return found_; }

        //- Write with at least the digits that give a scalar back exactly
        virtual bool writeObject
        (
            IOstream::streamFormat fmt,
            IOstream::versionNumber ver,
            IOstream::compressionType cmp,
            const bool valid
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
