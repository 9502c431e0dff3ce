/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

\*---------------------------------------------------------------------------*/

#include "uniformState.H"
#include "Time.H"

#include <limits>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::uniformState::stateIO
(
    const word& name,
    const objectRegistry& obr,
    const bool read
)
{
    IOobject io
    (
        name,
        obr.time().timeName(),
        "uniform",
        obr,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!read || !io.typeHeaderOk<IOdictionary>(true))
    {
        io.readOpt() = IOobject::NO_READ;
    }
    return io;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::uniformState::uniformState
(
    const word& name,
    const objectRegistry& obr,
    const bool read
)
:
    IOdictionary(stateIO(name, obr, read)),
    found_(readOpt() == IOobject::MUST_READ)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::uniformState::writeObject
(
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp,
    const bool valid
) const
{
    // The entries are text in either format, at the stream's precision
    // (writePrecision): raised to a scalar's round-trip digits for this
    // file only
    const unsigned int digits =
        std::numeric_limits<scalar>::max_digits10;
    const unsigned int precision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(max(precision, digits));
    const bool ok = IOdictionary::writeObject(fmt, ver, cmp, valid);
    IOstream::defaultPrecision(precision);
    return ok;
}


// ************************************************************************* //
