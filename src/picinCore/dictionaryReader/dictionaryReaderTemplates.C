/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "OStringStream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class T>
void Foam::dictionaryReader::record(const word& key, const T& value) const
{
    record(key);
    if (debug)
    {
        OStringStream os;
        os  << value;
        string s(os.str());
        s.replaceAll("\n", " ");
        values_.set(key, s);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class T>
T Foam::dictionaryReader::get(const word& key) const
{
    missing(key);
    const T val(dict_.get<T>(key));
    record(key, val);
    return val;
}


template<class T>
T Foam::dictionaryReader::getOrDefault(const word& key, const T& deflt) const
{
    const T val(dict_.getOrDefault<T>(key, deflt));
    record(key, val);
    return val;
}


template<class T>
bool Foam::dictionaryReader::readIfPresent(const word& key, T& val) const
{
    const bool ok = dict_.readIfPresent<T>(key, val);
    if (ok)
    {
        record(key, val);
    }
    else
    {
        record(key);
    }
    return ok;
}


template<class EnumType>
EnumType Foam::dictionaryReader::get
(
    const word& key,
    const Enum<EnumType>& names
) const
{
    missing(key);
    const EnumType val = names.get(key, dict_);
    record(key, names[val]);
    return val;
}


template<class EnumType>
EnumType Foam::dictionaryReader::getOrDefault
(
    const word& key,
    const Enum<EnumType>& names,
    const EnumType deflt
) const
{
    const EnumType val = names.getOrDefault(key, dict_, deflt);
    record(key, names[val]);
    return val;
}


// ************************************************************************* //
