/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "dictionaryReader.H"
#include "dictionaryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(dictionaryReader, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::dictionaryReader::record(const word& key) const
{
    if (!read_.found(key))
    {
        read_.append(key);
    }
}


void Foam::dictionaryReader::missing(const word& key) const
{
    if (dict_.found(key))
    {
        return;
    }
    for (const entry& e : dict_)
    {
        const keyType& k = e.keyword();
        if
        (
            !k.isPattern() && !read_.found(k)
         && dictionaryCheck::distance(k, key)
         <= dictionaryCheck::maxTypoDistance
        )
        {
            IOWarningInFunction(dict_)
                << "unknown entry " << k << " (line " << e.startLineNumber()
                << ") is ignored; did you mean " << key << "?" << endl;
        }
    }
}


const Foam::dictionaryReader& Foam::dictionaryReader::subReader
(
    const word& key,
    const dictionary& sub
) const
{
    record(key);
    auto iter = subReaders_.find(key);
    if (!iter.found())
    {
        autoPtr<dictionaryReader> reader(new dictionaryReader(sub));
        subReaders_.insert(key, reader);
        iter = subReaders_.find(key);
    }
    return *(*iter);
}


void Foam::dictionaryReader::list() const
{
    Info<< "dictionaryReader: entries read from " << dict_.name() << nl;
    for (const word& key : read_)
    {
        Info<< "    " << key;
        const auto iter = values_.cfind(key);
        if (iter.found())
        {
            Info<< ' ' << iter.val().c_str();
        }
        Info<< ';' << nl;
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dictionaryReader::dictionaryReader(const dictionary& dict)
:
    dict_(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::dictionaryReader::found(const word& key) const
{
    record(key);
    return dict_.found(key);
}


bool Foam::dictionaryReader::isDict(const word& key) const
{
    record(key);
    return dict_.isDict(key);
}


Foam::ITstream& Foam::dictionaryReader::lookup(const word& key) const
{
    record(key);
    return dict_.lookup(key);
}


const Foam::dictionaryReader& Foam::dictionaryReader::subDict
(
    const word& key
) const
{
    missing(key);
    return subReader(key, dict_.subDict(key));
}


const Foam::dictionaryReader& Foam::dictionaryReader::subOrEmptyDict
(
    const word& key
) const
{
    return subReader
    (
        key,
        dict_.isDict(key) ? dict_.subDict(key) : dictionary::null
    );
}


const Foam::dictionary& Foam::dictionaryReader::reading
(
    std::initializer_list<word> keys
) const
{
    for (const word& key : keys)
    {
        record(key);
    }
    return dict_;
}


Foam::label Foam::dictionaryReader::warn(const UList<word>& alsoKnown) const
{
    if (debug)
    {
        list();
    }
    dictionaryCheck check(dict_, read_);
    check.add(alsoKnown);
    label nUnknown = check.warn();
    for (const word& key : read_)
    {
        const auto iter = subReaders_.cfind(key);
        if (iter.found())
        {
            nUnknown += (*iter)->warn();
        }
    }
    return nUnknown;
}


// ************************************************************************* //
