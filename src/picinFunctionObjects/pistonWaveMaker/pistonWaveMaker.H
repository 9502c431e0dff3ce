/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::functionObjects::pistonWaveMaker

Group
    grpPicinFunctionObjects

Description
    A piston wave paddle moving as a solid inside the fixed grid (Chen et
    al. 2016, section 3.1). The paddle is a moving solid of the solver's
    solidGeometry: the half-space (solidShapes::plane) on the low side of
    the plane normal to axis at
        x_p(t) = position + X(t).
    Faces normal to the axis behind the plane are closed and carry the
    paddle velocity; faces across the axis in the cell the plane cuts are
    open in proportion to the fluid part (cut cells, Batty et al. 2007), so
    the projection pushes the fluid with the paddle. The solidGeometry keeps
    the particles out of it: the few that the interpolated velocity near the
    face lets the paddle overtake in a step are mirrored at the face (at
    most a cell deep), which keeps their spacing.

    Displacement (first-order wavemaker theory, seed eqs. 6-7):
        X(t) = (H/(2C)) sin(w t),   C = 4 sinh^2(kh)/(2kh + sinh 2kh),
    w^2 = g k tanh(kh); or Madsen's (1971) second-order correction
        X(t) = (S0/2) sin(w t) + e2 sin(2 w t),  S0 = H/C,
        e2 = (H^2/(32 h)) (3 cosh kh/sinh^3 kh - 2/C);
    or a time series X(t) (any Function1, e.g. tableFile).

    Ramps multiply X(t): 'periods' as seed eq. 8 (up over the first period,
    full height until nWaves periods, down over the next period, then at
    rest: nWaves + 1 waves, the first and last ramped; without nWaves no
    down ramp), 'time' (linear over rampTime), or 'none'.

    The face velocity of a step is (x_p(t) - x_p(t - dt))/dt, so the
    volume the paddle sweeps is exactly the volume it pushes.

    Writes postProcessing/<name>/<startTime>/paddle.dat: time, X, velocity,
    and the number of particles pushed out of the paddle in the step.

Usage
    \verbatim
    paddle
    {
        type            pistonWaveMaker;
        libs            (picinFunctionObjects);
        axis            x;          // paddle normal, direction of the waves
        position        0.1;        // rest position of the paddle face
        depth           2.5;        // still water depth at the paddle
        waveHeight      0.1;
        wavePeriod      1.6393;     // or omega 3.833;
        theory          linear;     // linear | secondOrder | timeSeries
        ramp            periods;    // periods | time | none
        nWaves          3;          // ramp periods: periods before the down
                                    // ramp (4 waves, 2 at full height)
        // rampTime     3.2;        // ramp time
        // startTime    0;          // the motion starts here
        // displacement table ((0 0) (1 0.01) ...);   // theory timeSeries
    }
    \endverbatim

    The paddle is a solid in every time step: timeStart, timeEnd,
    executeControl and executeInterval are refused (startTime and the ramp
    say when it moves).

SourceFiles
    pistonWaveMaker.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_pistonWaveMaker_H
#define functionObjects_pistonWaveMaker_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "picinModel.H"
#include "Function1.H"
#include "Enum.H"
#include "plane.H"
#include "dictionaryReader.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class pistonWaveMaker Declaration
\*---------------------------------------------------------------------------*/

class pistonWaveMaker
:
    public fvMeshFunctionObject,
    public writeFile,
    public picinModel
{
public:

    enum theoryType { LINEAR, SECONDORDER, TIMESERIES };
    enum rampType { NONE, PERIODS, TIME };

    static const Enum<theoryType> theoryNames;
    static const Enum<rampType> rampNames;


private:

    // Private Data

        picinSolver& picin_;

        //- The paddle as a solid
        autoPtr<solidShapes::plane> solid_;

        //- Paddle normal
        direction axis_;

        //- Rest position of the paddle face
        scalar position_;

        //- Still water depth, wave height, angular frequency
        scalar depth_;
        scalar H_;
        scalar omega_;

        //- Wave number and Biesel transfer function H/S
        scalar k_;
        scalar C_;

        //- Madsen's second-order amplitude
        scalar e2_;

        theoryType theory_;
        rampType ramp_;
        label nWaves_;
        scalar rampTime_;

        //- Time series of the displacement
        autoPtr<Function1<scalar>> displacement_;

        //- Start time of the motion
        scalar t0_;

        //- Current displacement and face velocity
        scalar X_;
        scalar U_;

        //- Particles pushed in the last step
        label nPushed_;


    // Private Member Functions

        //- Ramp factor and its time derivative
        void ramp(const scalar t, scalar& f, scalar& df) const;

        //- Unramped displacement
        scalar X0(const scalar t) const;

        //- Largest paddle speed (for the time step)
        scalar maxSpeed() const;

        //- The axis: solved and horizontal
        void readAxis(const dictionaryReader& dict);

        //- depth, waveHeight, omega or wavePeriod of a periodic theory,
        //  and the wave number, transfer function and second-order term
        void readWave(const dictionaryReader& dict);

        //- nWaves (ramp periods) or rampTime (ramp time)
        void readRamp(const dictionaryReader& dict);

        //- Refuse a paddle whose stroke leaves the grid
        void checkStroke(const dictionaryReader& dict) const;

        //- The paddle's wave in the log
        void report() const;

        pistonWaveMaker(const pistonWaveMaker&) = delete;
        void operator=(const pistonWaveMaker&) = delete;


public:

    //- Runtime type information
    TypeName("pistonWaveMaker");


    // Constructors

        pistonWaveMaker
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor: detaches the paddle from the solids
    virtual ~pistonWaveMaker();


    // Member Functions

        //- Displacement X(t) with the ramp
        scalar displacement(const scalar t) const;

        //- Velocity dX/dt with the ramp (analytical where possible)
        scalar velocity(const scalar t) const;

        //- Paddle face position now
        scalar paddlePosition() const { return position_ + X_; }


        // picinModel

            virtual const word& modelName() const { return name(); }
            virtual void limitDeltaT(const picinSolver&, scalar& dt) const;
            virtual scalar velocityScale() const { return maxSpeed(); }
            virtual void updateSolids(picinSolver&);
            virtual void endStep(picinSolver&);


        // functionObject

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
