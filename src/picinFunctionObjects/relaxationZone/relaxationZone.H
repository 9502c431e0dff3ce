/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::functionObjects::relaxationZone

Group
    grpPicinFunctionObjects

Description
    Wave absorption by relaxation of the particle velocities (Chen et al.
    2016, section 3.2; Jacobsen, Fuhrman & Fredsoe 2012): after each step
    the particles in the zone take
        u = R(s) u_a + (1 - R(s)) u,      s = (x_axis - start)/(end - start)
    with R rising from 0 at start to 1 at end, u_a the target velocity
    (water at rest by default). Inside the zone the grid-to-particle update
    is pure PIC (Harlow 1964), whose numerical diffusion damps the waves
    further.

    Weights R(s), s in [0, 1]:
      - linear:       R = s
      - exponential:  R = (exp(s^p) - 1)/(e - 1), p = 3.5 by default (the
                      weight of waves2Foam, Jacobsen et al. 2012, written
                      as 1 - their alpha_R)
      - cosine:       R = (1 - cos(pi s))/2

Usage
    \verbatim
    absorption
    {
        type            relaxationZone;
        libs            (picinFunctionObjects);
        axis            x;          // a solved direction, not the empty one
        start           41.7;       // R = 0 here
        end             45;         // R = 1 here (end < start: reversed);
                                    // the zone must be at least a cell
                                    // long inside the grid
        weight          exponential;   // linear | exponential | cosine
        exponent        3.5;
        targetVelocity  (0 0 0);
        PIC             true;       // pure PIC inside the zone
        // relaxationTime 0.2;      // s: relaxation 1 - exp(-R dt/tau) per
                                    // step (default: R per step, eq. 9)
        // box          (0 0 -1) (45 3 1);   // limit the zone across
        // timeStart    0;          // relax only over [timeStart, timeEnd]
        // timeEnd      100;
    }
    \endverbatim

    The zone acts inside every time step: executeControl and
    executeInterval (other than every step) are refused.

SourceFiles
    relaxationZone.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_relaxationZone_H
#define functionObjects_relaxationZone_H

#include "fvMeshFunctionObject.H"
#include "picinModel.H"
#include "boundBox.H"
#include "Enum.H"
#include "dictionaryReader.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class relaxationZone Declaration
\*---------------------------------------------------------------------------*/

class relaxationZone
:
    public fvMeshFunctionObject,
    public picinModel
{
public:

    enum weightType { LINEAR, EXPONENTIAL, COSINE };
    static const Enum<weightType> weightNames;

    //- Smallest zone, in cells along the axis, inside the grid
    static const scalar minZoneCells;


private:

    // Private Data

        picinSolver& picin_;

        direction axis_;
        scalar start_;
        scalar end_;
        weightType weight_;
        scalar exponent_;
        vector uTarget_;
        bool PIC_;

        //- Relaxation time (s): the weight R becomes a rate R/tau, so the
        //  relaxation per step is 1 - exp(-R dt/tau) whatever the time
        //  step; <= 0: R per step (seed eq. 9)
        scalar tau_;

        //- Limits across the axis
        boundBox box_;


    // Private Member Functions

        //- Read the axis: a solved direction of the grid
        void readAxis(const dictionaryReader&);

        //- Read start, end and box: a zone of at least minZoneCells
        //  cells inside the grid
        void readExtent(const dictionaryReader&);

        //- Read the weight, its exponent, the target velocity, PIC and the
        //  relaxation time
        void readRelaxation(const dictionaryReader&);

        //- Print the zone read
        void report() const;

        //- Relative position s in the zone, or -1 outside
        inline scalar zoneCoordinate(const point& x) const;

        relaxationZone(const relaxationZone&) = delete;
        void operator=(const relaxationZone&) = delete;


public:

    //- Runtime type information
    TypeName("relaxationZone");


    // Constructors

        relaxationZone
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~relaxationZone() = default;


    // Member Functions

        //- Relaxation weight R at s in [0, 1]
        scalar weight(const scalar s) const;


        // picinModel

            virtual const word& modelName() const { return name(); }
            virtual bool picWeight(const picinSolver&, scalarField& w) const;
            virtual scalar velocityScale() const { return mag(uTarget_); }
            virtual void endStep(picinSolver&);


        // functionObject

            virtual bool read(const dictionary&);
            virtual bool execute() { return true; }
            virtual bool write() { return true; }
};


// * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * * //

inline scalar relaxationZone::zoneCoordinate(const point& x) const
{
    const scalar s = (x[axis_] - start_)/(end_ - start_);
    if (s < 0 || s > 1 || !box_.contains(x))
    {
        return -1;
    }
    return s;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
