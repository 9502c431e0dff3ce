/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::dictionaryReader

Description
    Reads the entries of a dictionary and records every keyword it is asked
    for. warn() then names the entries nothing asked for (dictionaryCheck):
    the known entries are the entries read, so a user who sets an entry the
    code reads is never told that it is ignored, and a misspelt one is.

    The reading functions are those of dictionary (get, getOrDefault,
    readIfPresent, found, isDict, lookup), the same with an Enum of names,
    and subDict/subOrEmptyDict, which give the reader of the sub-dictionary
    (warn() checks its entries too). A reader that takes a dictionary
    (Function1::New) is given reading(keys): the dictionary, with the
    keywords it reads recorded. The reader converts to its dictionary, for
    the error messages.

    \verbatim
        const dictionaryReader dict(coeffsDict);
        const scalar ratio = dict.getOrDefault<scalar>("ratio", 0.97);
        dict.warn();
    \endverbatim

    With its debug switch on (-debug-switch dictionaryReader=1), warn()
    lists the entries read: "key value;" for those read with a value (the
    one given or the default), "key;" for those only looked for.

SourceFiles
    dictionaryReader.C
    dictionaryReaderTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef dictionaryReader_H
#define dictionaryReader_H

#include "dictionary.H"
#include "DynamicList.H"
#include "HashPtrTable.H"
#include "Enum.H"
#include "className.H"
#include <initializer_list>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class dictionaryReader Declaration
\*---------------------------------------------------------------------------*/

class dictionaryReader
{
    // Private Data

        //- The dictionary read
        const dictionary& dict_;

        //- The keywords asked for, in the order first asked
        mutable DynamicList<word> read_;

        //- The values read, as written, by keyword (the debug listing)
        mutable HashTable<string> values_;

        //- The readers of the sub-dictionaries asked for
        mutable HashPtrTable<dictionaryReader> subReaders_;


    // Private Member Functions

        //- Record a keyword asked for
        void record(const word& key) const;

        //- Before the error of a mandatory entry that is absent: warn
        //  about the entries it may be misspelt as
        void missing(const word& key) const;

        //- Record a keyword and the value read with it
        template<class T>
        void record(const word& key, const T& value) const;

        //- The reader of sub-dictionary key (of dictionary::null if absent)
        const dictionaryReader& subReader
        (
            const word& key,
            const dictionary& sub
        ) const;

        //- List the entries read (debug)
        void list() const;


public:

    //- Runtime information: the debug switch of the listing
    ClassName("dictionaryReader");


    // Constructors

        //- Construct for a dictionary
        dictionaryReader(const dictionary& dict);

        //- No copy: the records belong to one reader
        dictionaryReader(const dictionaryReader&) = delete;


    // Member Functions

        //- The dictionary read
        const dictionary& dict() const
        {
            return dict_;
        }

        //- The dictionary read, for the error messages
        operator const dictionary&() const
        {
            return dict_;
        }

        //- Its name (the file and the scope)
        const fileName& name() const
        {
            return dict_.name();
        }

        //- The keywords asked for
        const UList<word>& keywords() const
        {
            return read_;
        }


        // Reading

            bool found(const word& key) const;

            bool isDict(const word& key) const;

            template<class T>
            T get(const word& key) const;

            template<class T>
            T getOrDefault(const word& key, const T& deflt) const;

            template<class T>
            bool readIfPresent(const word& key, T& val) const;

            //- An enumeration by its name
            template<class EnumType>
            EnumType get(const word& key, const Enum<EnumType>& names) const;

            //- An enumeration by its name, deflt when absent
            template<class EnumType>
            EnumType getOrDefault
            (
                const word& key,
                const Enum<EnumType>& names,
                const EnumType deflt
            ) const;

            ITstream& lookup(const word& key) const;

            //- The reader of a sub-dictionary (mandatory)
            const dictionaryReader& subDict(const word& key) const;

            //- The reader of a sub-dictionary, or of an empty one
            const dictionaryReader& subOrEmptyDict(const word& key) const;

            //- The dictionary for a reader that takes one, recording the
            //  keywords that reader reads
            const dictionary& reading(std::initializer_list<word> keys) const;


        // Checks

            //- Warn about every entry not read (nor in alsoKnown: entries
            //  read by code that takes the dictionary, functionObject's),
            //  and about those of the sub-dictionaries read; returns their
            //  number
            label warn(const UList<word>& alsoKnown = UList<word>()) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "dictionaryReaderTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
