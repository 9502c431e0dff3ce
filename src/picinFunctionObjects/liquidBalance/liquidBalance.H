/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::functionObjects::liquidBalance

Group
    grpPicinFunctionObjects

Description
    The budget of the liquid the particles carry: their number, their
    volume, the level-set volume of the reconstructed surface, the
    momentum, the kinetic and potential energy and their sum.

    Each particle carries the mass rho cellVolume/particlesPerCell and its
    own velocity u_p (FLIP's or APIC's particle velocity, not the grid's):
    \verbatim
        momentum   M  = sum m u_p
        kinetic    Ek = sum m |u_p|^2/2
        potential  Ep = sum m (-g).(x_p - origin)
    \endverbatim
    with origin the lowest corner of the grid, so Ep is the potential
    energy above the grid's floor. In 2D every quantity is per unit width
    (divided by the thickness of the empty direction). Rigid bodies and
    the air are not included: in a closed tank without bodies, Ek + Ep can
    only fall (viscosity, the PIC part of the transfer); a rise is energy
    the numerics put in.

    The level-set volume is the one the log reports (the volume below the
    zero level of the surface reconstruction); the particles' volume
    changes only when particles are added or removed.

    Written every time step (writeControl timeStep by default) to
    postProcessing/<name>/<startTime>/liquidBalance.dat:
    \verbatim
    # Time  particles  volume  levelSetVolume  Mx  My  Mz  kinetic
    #       potential  total
    \endverbatim

    Cost: one pass over the particles and one surface reconstruction per
    execution when the particles moved since the last one (the same one
    that waveGauges reuse); nothing when the function object is absent.

Usage
    \verbatim
    balance
    {
        type            liquidBalance;
        libs            (picinFunctionObjects);
        // executeControl timeStep;  // OpenFOAM's controls act as usual
        // executeInterval 1;
    }
    \endverbatim

    \table
        Property  | Description                        | Required | Default
        type      | liquidBalance                      | yes      |
        libs      | (picinFunctionObjects)             | yes      |
    \endtable
    and the usual function-object and writeFile entries.

SourceFiles
    liquidBalance.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_liquidBalance_H
#define functionObjects_liquidBalance_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class picinSolver;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class liquidBalance Declaration
\*---------------------------------------------------------------------------*/

class liquidBalance
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        picinSolver& picin_;

        //- Number of particles (global)
        label nParticles_;

        //- Particles' volume, level-set volume
        scalar volume_;
        scalar levelSetVolume_;

        //- Momentum, kinetic and potential energy
        vector momentum_;
        scalar kinetic_;
        scalar potential_;


    // Private Member Functions

        //- 1 in 3D, the empty direction's thickness in 2D
        scalar width() const;

        liquidBalance(const liquidBalance&) = delete;
        void operator=(const liquidBalance&) = delete;


public:

    //- Runtime type information
    TypeName("liquidBalance");


    // Constructors

        liquidBalance
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~liquidBalance() = default;


    // Member Functions

        virtual bool read(const dictionary&);

        //- Sum over the particles as they are now
        virtual bool execute();

        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
