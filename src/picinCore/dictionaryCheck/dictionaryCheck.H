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

    The known entries are gathered where the dictionary is checked, from
    the classes that read them (each declares its own, e.g.
    picinParticles::keywords()), so the list stays true when entries are
    added. Sub-dictionaries (FLIPCoeffs) are entries like any other.

    \verbatim
        dictionaryCheck check(dict, picinSolver::keywords());
        check.add(picinParticles::keywords());
        check.warn();
    \endverbatim

    For function objects, functionObjectKeywords() are the entries every
    function object may have, writeFileKeywords() those of writeFile.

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

        //- Warn about the entries of a writing function object's
        //  dictionary that neither it (known) nor functionObject and
        //  writeFile read; returns their number
        static label warnWriteFileObject
        (
            const dictionary& dict,
            const UList<word>& known
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
