/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "dictionaryCheck.H"
#include "labelList.H"
#include "FlatOutput.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// Two slips of the keyboard (particlesPerCel, trasnfer, minParticlePerCell)
// stay within 2 of the entry meant; the shortest entries (PIC, box) are
// farther than 2 from one another, so the nearest is not a guess
const Foam::label Foam::dictionaryCheck::maxTypoDistance = 2;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dictionaryCheck::dictionaryCheck
(
    const dictionary& dict,
    const UList<word>& known
)
:
    dict_(dict),
    known_(known)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dictionaryCheck::add(const UList<word>& known)
{
    known_.append(known);
}


Foam::label Foam::dictionaryCheck::warn() const
{
    label nUnknown = 0;
    for (const entry& e : dict_)
    {
        const keyType& key = e.keyword();
        if (key.isPattern() || key == "FoamFile" || known_.found(key))
        {
            continue;
        }
        ++nUnknown;

        word nearest;
        label dMin = labelMax;
        for (const word& k : known_)
        {
            const label d = distance(key, k);
            if (d < dMin)
            {
                dMin = d;
                nearest = k;
            }
        }

        OSstream& os = IOWarningInFunction(dict_);
        os  << "unknown entry " << key << " (line " << e.startLineNumber()
            << ") is ignored";
        if (nearest.size())
        {
            os  << "; did you mean " << nearest << "?";
        }
        if (dMin > maxTypoDistance)
        {
            wordList names(known_);
            Foam::sort(names);
            os  << nl << "    Known entries: " << flatOutput(names);
        }
        os  << endl;
    }
    return nUnknown;
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::label Foam::dictionaryCheck::distance
(
    const std::string& a,
    const std::string& b
)
{
    // Optimal string alignment: rows i - 2, i - 1, i of the table
    const label n = b.size();
    labelList d0(n + 1), d1(n + 1), d2(n + 1);
    for (label j = 0; j <= n; ++j)
    {
        d1[j] = j;
    }
    for (label i = 1; i <= label(a.size()); ++i)
    {
        d2[0] = i;
        for (label j = 1; j <= n; ++j)
        {
            const label cost = (a[i - 1] == b[j - 1]) ? 0 : 1;
            d2[j] = min(min(d1[j] + 1, d2[j - 1] + 1), d1[j - 1] + cost);
            if
            (
                i > 1 && j > 1
             && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]
            )
            {
                d2[j] = min(d2[j], d0[j - 2] + 1);
            }
        }
        d0.transfer(d1);
        d1.transfer(d2);
        d2.setSize(n + 1);
    }
    return d1[n];
}


Foam::wordList Foam::dictionaryCheck::functionObjectKeywords()
{
    return wordList
    ({
        // functionObject, functionObjectList
        "type", "libs", "functionObjectLibs", "enabled", "log",
        // regionFunctionObject
        "region", "subRegion",
        // timeControl (write and execute; output is the old name of write)
        "timeStart", "timeEnd", "triggerStart", "triggerEnd", "controlMode",
        "deltaTCoeff", "nStepsToStartTimeChange",
        "executeControl", "executeInterval",
        "writeControl", "writeInterval",
        "outputControl", "outputInterval"
    });
}


Foam::wordList Foam::dictionaryCheck::writeFileKeywords()
{
    return wordList({"writePrecision", "writeToFile", "useUserTime"});
}


Foam::wordList Foam::dictionaryCheck::writeFileObjectKeywords()
{
    wordList keys(functionObjectKeywords());
    keys.append(writeFileKeywords());
    return keys;
}


// ************************************************************************* //
