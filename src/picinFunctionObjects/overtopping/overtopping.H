/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::functionObjects::overtopping

Group
    grpPicinFunctionObjects

Description
    The volume of water that crosses sections of the flow (over a dike's
    crest, past a structure's rear face), counted from the particles that
    cross them: exact, no field interpolation.

    A section is the part of the plane normal to a grid axis at a given
    position that lies between two heights (along -g): above the crest of
    a structure, for example. Each particle carries the volume
    cellVolume/particlesPerCell. A particle whose straight path over the
    time step (from its position after the grid-to-particle transfer to
    its position at the end of the step: advection, density correction and
    the push out of solids included) crosses the plane between the two
    heights adds its volume, positive in the direction of the axis and
    negative against it; so a particle counts once each way it crosses,
    whatever its speed. A particle that crosses the plane outside the two
    heights is not counted. The path is a chord: at a structure's edge (a
    section at a vertical rear face, above its crest) the chord of a
    particle falling over the edge can pass below the crest and go
    uncounted (the low-crested structure: 2% less at 0.01 m cells, 34% at
    0.02 m). Put such a section where the water passes over the crest
    (mid-crest: both ends of every chord are above it), or take the whole
    plane where the structure blocks the rest.

    The volumes upstream (coordinate below the position) and downstream
    of the whole plane are written as well: when the section is the only
    way from one side to the other (a crest between walls) and the number
    of particles is fixed (reseed false),
        overtopped + upstream volume = initial upstream volume
    holds exactly, to round-off.

    Volumes are per unit width: divided by the mesh thickness in 2D, by
    the grid's width across the axis and the vertical in 3D.

    Written every time step to
    postProcessing/<name>/<startTime>/overtopping.dat, four columns per
    section: the volume that crossed since the run's start time (m^3/m),
    the rate over the last step (m^2/s), and the volumes upstream and
    downstream of the section's plane (m^3/m). The first line is the start
    time's. A restarted run counts from its own start time, in its own
    file (postProcessing/<name>/<restart time>/), as OpenFOAM's function
    objects do: add the last volume of the previous file for the total.

Usage
    \verbatim
    overtopping
    {
        type            overtopping;
        libs            (picinFunctionObjects);
        sections
        {
            crest
            {
                axis        x;      // the plane's normal
                position    2.02;   // the plane x = 2.02 ...
                above       0.5;    // ... above this height
                // below    3;      // ... and below this one
            }
        }
    }
    \endverbatim

    Entries of a section:
    \table
        Property  | Description                             | Required | Default
        axis      | normal of the plane, a solved grid axis | yes      |
        position  | coordinate of the plane along axis      | yes      |
        above     | lower end of the section (height along -g) | no | bottom of the grid
        below     | upper end of the section (height along -g) | no | top of the grid
    \endtable

    The plane must lie inside the grid, the axis must not be the vertical
    and the section must have a positive length inside the grid: otherwise
    the dictionary is refused before the first step. The rate and volumes
    need a time step: executeControl and executeInterval are refused (the
    sections are counted inside every step).

SourceFiles
    overtopping.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_overtopping_H
#define functionObjects_overtopping_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "picinModel.H"
#include "DynamicList.H"
#include "point.H"
#include "dictionaryReader.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class overtopping Declaration
\*---------------------------------------------------------------------------*/

class overtopping
:
    public fvMeshFunctionObject,
    public writeFile,
    public picinModel
{
public:

    //- A section: the part of the plane x[axis] = position between the
    //  heights lower and upper
    struct section
    {
        word name;
        direction axis;
        scalar position;
        scalar lower;
        scalar upper;

        //- Particles crossed since the start (net, along the axis)
        label nCrossed;

        //- Particles crossed in the last step (net)
        label nStep;

        //- Particles upstream and downstream of the plane now
        label nUpstream;
        label nDownstream;
    };


private:

    // Private Data

        picinSolver& picin_;

        List<section> sections_;

        //- The vertical (grid axis opposite to gravity)
        direction up_;

        //- Volume of a particle per unit width
        scalar particleVolume_;

        //- Particle positions after the grid-to-particle transfer: the
        //  start of each particle's path over the step
        DynamicList<point> xStart_;


    // Private Member Functions

        //- Read and check one section
        section readSection(const dictionaryReader& dict) const;

        //- The width across which volumes are per unit width
        scalar width() const;

        //- Count the particles on each side of the section's plane now
        //  and, given the starts of the particles' paths over the step,
        //  the crossings of the step
        void count(section& s, const UList<point>* start = nullptr) const;

        //- Write the file's header
        void writeFileHeader();

        overtopping(const overtopping&) = delete;
        void operator=(const overtopping&) = delete;


public:

    //- Runtime type information
    TypeName("overtopping");


    // Constructors

        overtopping
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~overtopping() = default;


    // Member Functions

        //- The sections and their counts
        const List<section>& sections() const { return sections_; }

        //- Volume of a particle per unit width
        scalar particleVolume() const { return particleVolume_; }


        // picinModel

            virtual const word& modelName() const { return name(); }

            //- Keep the particles' positions at the start of their paths
            virtual void correctParticles(picinSolver&);

            //- Count the crossings of the step
            virtual void endStep(picinSolver&);


        // functionObject

            virtual bool read(const dictionary&);
            virtual bool execute() { return true; }
            virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
