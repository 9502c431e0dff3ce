/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::functionObjects::waveGauges

Group
    grpPicinFunctionObjects

Description
    Surface elevation at gauge positions from the particles' free surface,
    as a wetted-length gauge measures it: the depth of water in the vertical
    column of cells through the gauge (the integral of alpha.water along
    the direction opposite to gravity, interpolated between the
    neighbouring columns; the cells under the column's highest interior
    liquid cell count as water, so that a cell short of particles deep in
    the water makes no dip), minus the still water depth there.

    The still water depth is that of the start time, unless
    stillWaterLevel (the height of the still surface, along -g) is given:
    then eta = z_floor + depth + solid - stillWaterLevel with z_floor the
    lowest point of the grid and solid the height of solid in the column
    below the still water level (a bar, a mound; the cells' solid fractions
    in the cells whose centres lie below it).

    Written every time step (writeControl timeStep by default) to
    postProcessing/<name>/<startTime>/surfaceElevation.dat:
    \verbatim
    # Wave gauges: surface elevation (m) above the still water level
    # Gauge 0 (7.5 1.25 0.0125) still water depth 2.5
    # Time      gauge0      gauge1
    \endverbatim

Usage
    \verbatim
    gauges
    {
        type            waveGauges;
        libs            (picinFunctionObjects);
        gauges          ((7.5 0 0.0125) (7.9 0 0.0125));
        // stillWaterLevel 2.5;
        // particleVolume false;    // true: the particles' volume in the
                                    // column instead of alpha.water
    }
    \endverbatim

SourceFiles
    waveGauges.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_waveGauges_H
#define functionObjects_waveGauges_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class picinSolver;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                          Class waveGauges Declaration
\*---------------------------------------------------------------------------*/

class waveGauges
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        picinSolver& picin_;

        //- Gauge positions
        pointField gauges_;

        //- Grid axis opposite to gravity
        direction up_;

        //- Measure the particles' volume in the column (true) or the
        //  wetted length of alpha.water (false)
        bool particleVolume_;

        //- Still water depth per gauge
        scalarField stillDepth_;

        //- Given still water level, or -GREAT
        scalar stillWaterLevel_;

        //- Last elevations
        scalarField eta_;


    // Private Member Functions

        waveGauges(const waveGauges&) = delete;
        void operator=(const waveGauges&) = delete;


public:

    //- Runtime type information
    TypeName("waveGauges");


    // Constructors

        waveGauges
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~waveGauges() = default;


    // Member Functions

        //- Surface elevation at the gauges now
        tmp<scalarField> elevation() const;

        virtual bool read(const dictionary&);
        virtual bool execute();
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
