/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "overtopping.H"
#include "picinSolver.H"
#include "dictionaryCheck.H"
#include "dictionaryReader.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(overtopping, 0);
    addToRunTimeSelectionTable(functionObject, overtopping, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::functionObjects::overtopping::section
Foam::functionObjects::overtopping::readSection
(
    const dictionaryReader& dict
) const
{
    const uniformGrid& grid = picin_.grid();
    const point lo(grid.origin());
    const point hi(lo + cmptMultiply(vector(grid.globalN()), grid.spacing()));

    section s;
    s.name = dict.dict().dictName();
    s.axis = uniformGrid::readAxis(dict, "axis");
    const char* axisName = vector::componentNames[s.axis];
    if (!grid.solved(s.axis) || s.axis == up_)
    {
        FatalIOErrorInFunction(dict)
            << "axis " << axisName << " is "
            << (s.axis == up_ ? "the vertical" : "the empty direction")
            << ": a section is a vertical plane across the flow" << nl
            << "    Set axis to the direction the water crosses the section"
            << " in" << exit(FatalIOError);
    }

    s.position = dict.get<scalar>("position");
    if (s.position <= lo[s.axis] || s.position >= hi[s.axis])
    {
        FatalIOErrorInFunction(dict)
            << "position " << s.position << " is outside the grid, which"
            << " spans " << axisName << " = " << lo[s.axis] << " to "
            << hi[s.axis] << exit(FatalIOError);
    }

    // Heights along -g of the grid's bottom and top
    const scalar sgn = picin_.g()[up_] < 0 ? 1 : -1;
    const scalar bottom = min(sgn*lo[up_], sgn*hi[up_]);
    const scalar top = max(sgn*lo[up_], sgn*hi[up_]);
    s.lower = dict.getOrDefault<scalar>("above", bottom);
    s.upper = dict.getOrDefault<scalar>("below", top);
    if (min(s.upper, top) <= max(s.lower, bottom))
    {
        FatalIOErrorInFunction(dict)
            << "the section from height " << s.lower << " (above) to "
            << s.upper << " (below) has no length inside the grid, whose"
            << " heights are " << bottom << " to " << top << nl
            << "    Set above below the top of the grid and below above it"
            << exit(FatalIOError);
    }

    s.nCrossed = 0;
    s.nStep = 0;
    s.nUpstream = 0;
    s.nDownstream = 0;
    return s;
}


Foam::scalar Foam::functionObjects::overtopping::width() const
{
    const uniformGrid& grid = picin_.grid();
    if (grid.emptyDir() >= 0)
    {
        return grid.spacing()[grid.emptyDir()];
    }
    // 3D: the extent across the sections' axis and the vertical (the
    // sections are checked to share one axis in 3D)
    const direction across = 3 - sections_[0].axis - up_;
    return grid.globalN()[across]*grid.spacing()[across];
}


void Foam::functionObjects::overtopping::count
(
    section& s,
    const UList<point>* start
) const
{
    // One pass: the side of each particle now and, with the paths' starts,
    // the crossings
    const DynamicList<point>& x = picin_.particles().x();
    const direction a = s.axis;
    const scalar sgn = picin_.g()[up_] < 0 ? 1 : -1;
    label nDown = 0;
    label nCross = 0;
    forAll(x, i)
    {
        const point& x1 = x[i];
        const bool down1 = x1[a] >= s.position;
        if (down1) ++nDown;
        if (!start) continue;

        const point& x0 = (*start)[i];
        const bool down0 = x0[a] >= s.position;
        if (down0 == down1) continue;

        // Height where the straight path meets the plane
        const scalar t = (s.position - x0[a])/(x1[a] - x0[a]);
        const scalar h = sgn*(x0[up_] + t*(x1[up_] - x0[up_]));
        if (h >= s.lower && h <= s.upper)
        {
            nCross += down1 ? 1 : -1;
        }
    }
    label n = x.size();
    reduce(nDown, sumOp<label>());
    reduce(nCross, sumOp<label>());
    reduce(n, sumOp<label>());
    s.nDownstream = nDown;
    s.nUpstream = n - nDown;
    if (start)
    {
        s.nStep = nCross;
        s.nCrossed += nCross;
    }
}


void Foam::functionObjects::overtopping::writeFileHeader()
{
    writeHeader(file(), "Overtopping: volumes per unit width (m^3/m)");
    writeHeader
    (
        file(),
        "Particle volume per unit width " + Foam::name(particleVolume_)
    );
    forAll(sections_, si)
    {
        const section& s = sections_[si];
        OStringStream os;
        os  << "Section " << s.name << ": "
            << vector::componentNames[s.axis] << " = " << s.position
            << ", heights " << s.lower << " to " << s.upper;
        writeHeader(file(), os.str());
    }
    writeCommented(file(), "Time");
    forAll(sections_, si)
    {
        const word& n = sections_[si].name;
        writeTabbed(file(), n + "_volume");
        writeTabbed(file(), n + "_rate");
        writeTabbed(file(), n + "_upstream");
        writeTabbed(file(), n + "_downstream");
    }
    file() << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::overtopping::overtopping
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, "overtopping", dict),
    picin_(picinSolver::New(mesh_, dict)),
    up_(1),
    particleVolume_(0)
{
    read(dict);
    forAll(sections_, si)
    {
        count(sections_[si]);
    }
    writeFileHeader();
    write();
    attach(picin_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::overtopping::read(const dictionary& foDict)
{
    fvMeshFunctionObject::read(foDict);
    writeFile::read(foDict);

    // Every entry read is recorded: the ones none read are warned about
    const dictionaryReader dict(foDict);

    // Counted inside every step: no window, no execute interval
    readActiveWindow
    (
        dict,
        false,
        "the volume crossed is counted from the start of the run"
    );

    const vector& g = picin_.g();
    if (mag(g) < SMALL || cmptMax(cmptMag(g))/mag(g) < 1 - 1e-6)
    {
        FatalIOErrorInFunction(dict)
            << "overtopping measures heights along gravity, which must be"
            << " non-zero and along a grid axis (constant/g is " << g << ")"
            << exit(FatalIOError);
    }
    up_ = findMax(cmptMag(g));

    const dictionaryReader& sectionsDict = dict.subDict("sections");
    DynamicList<section> sections;
    for (const entry& e : sectionsDict.dict())
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(sectionsDict)
                << "sections: " << e.keyword() << " is not a dictionary;"
                << " each section is a dictionary of axis, position and"
                << " optionally above and below" << exit(FatalIOError);
        }
        sections.append(readSection(sectionsDict.subDict(e.keyword())));
    }
    if (sections.empty())
    {
        FatalIOErrorInFunction(sectionsDict)
            << "sections: no section given" << exit(FatalIOError);
    }
    sections_.transfer(sections);

    const uniformGrid& grid = picin_.grid();
    if (grid.emptyDir() < 0)
    {
        forAll(sections_, si)
        {
            if (sections_[si].axis != sections_[0].axis)
            {
                FatalIOErrorInFunction(sectionsDict)
                    << "sections " << sections_[0].name << " and "
                    << sections_[si].name << " have different axes: in 3D"
                    << " the volumes are per unit width across one axis;"
                    << " use one overtopping function object per axis"
                    << exit(FatalIOError);
            }
        }
    }
    particleVolume_ = picin_.particles().particleVolume()/width();

    dict.warn(dictionaryCheck::writeFileObjectKeywords());

    return true;
}


void Foam::functionObjects::overtopping::correctParticles(picinSolver&)
{
    // Called again when a step is taken again: the particles have not
    // moved since, so the start of their paths is the same
    xStart_ = picin_.particles().x();
}


void Foam::functionObjects::overtopping::endStep(picinSolver&)
{
    const DynamicList<point>& x = picin_.particles().x();
    if (xStart_.size() != x.size())
    {
        FatalErrorInFunction
            << name() << ": " << x.size() << " particles at the end of the"
            << " step, " << xStart_.size() << " at its start: particles were"
            << " added or removed between the transfer and the end of the"
            << " step, so their paths are unknown" << exit(FatalError);
    }

    forAll(sections_, si)
    {
        count(sections_[si], &xStart_);
    }
}


bool Foam::functionObjects::overtopping::write()
{
    if (Pstream::master())
    {
        const scalar dt = time_.deltaTValue();
        const scalar Vp = particleVolume_;
        writeCurrentTime(file());
        forAll(sections_, si)
        {
            const section& s = sections_[si];
            file()
                << tab << s.nCrossed*Vp
                << tab << (dt > 0 ? s.nStep*Vp/dt : 0)
                << tab << s.nUpstream*Vp
                << tab << s.nDownstream*Vp;
        }
        file() << endl;
    }
    return true;
}


// ************************************************************************* //
