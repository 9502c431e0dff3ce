/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::dictionaryCheck

Description
    Warns about the entries of a dictionary that nothing reads: a misspelt
    optional entry (trasnfer APIC;) is otherwise ignored and its default
    used without a word. Each warning names the file, the entry and its
    line, and the nearest known entry by edit distance (insertions,
    deletions, substitutions and transpositions of neighbours).

    The known entries are those read: dictionaryReader records every
    keyword the code asks for and checks its dictionary with them, so the
    list cannot drift from the reads. Sub-dictionaries (FLIPCoeffs) are
    entries like any other.

    \verbatim
        const dictionaryReader dict(coeffsDict);
        ratio_ = dict.getOrDefault<scalar>("ratio", 0.97);
        dict.warn();
    \endverbatim

    The only lists are those of the entries OpenFOAM's own classes read
    from a function object's dictionary: functionObjectKeywords() (every
    function object), writeFileKeywords() (functionObjects::writeFile).

SourceFiles
    dictionaryCheck.C

\*---------------------------------------------------------------------------*/

#ifndef dictionaryCheck_H
#define dictionaryCheck_H

#include "dictionary.H"
#include "DynamicList.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class dictionaryCheck Declaration
\*---------------------------------------------------------------------------*/

class dictionaryCheck
{
    // Private Data

        //- The dictionary checked
        const dictionary& dict_;

        //- The entries something reads
        DynamicList<word> known_;


public:

    // Static Data

        //- An unknown entry this close (edit distance) to a known one is
        //  taken for a misspelling of it; farther, the known entries are
        //  listed as well
        static const label maxTypoDistance;


    // Constructors

        //- Construct for a dictionary and its known entries
        dictionaryCheck(const dictionary& dict, const UList<word>& known);


    // Member Functions

        //- Add known entries (of another class reading the dictionary)
        void add(const UList<word>& known);

        //- Warn about every entry that is not known; returns their number
        label warn() const;


    // Static Functions

        //- Edit distance: insertions, deletions, substitutions and
        //  transpositions of neighbouring characters (trasnfer -> 1)
        static label distance(const std::string& a, const std::string& b);

        //- The entries every function object may have: functionObject,
        //  timeControl, regionFunctionObject (type, libs, enabled, log,
        //  region, timeStart, executeControl, writeInterval, ...)
        static wordList functionObjectKeywords();

        //- The entries of functionObjects::writeFile
        static wordList writeFileKeywords();

        //- Both: the entries OpenFOAM reads from the dictionary of a
        //  function object that writes files
        static wordList writeFileObjectKeywords();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
