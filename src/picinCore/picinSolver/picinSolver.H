/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::picinSolver

Description
    The full-particle PIC/FLIP free-surface method of PICIN (Kelly et al.
    2015; Chen et al. 2016, section 2) on a uniform fvMesh, one step per
    named function:

      setDeltaT()          dt from maxCo and maxDeltaT (timeStepControl)
      updateSolids()       models move solids / paddles, the solids cut the
                           grid (before the step)
      particleToGrid()     particle velocities onto the MAC faces, extrapolate
      reconstructSurface() particle volume fraction and level set
      applyForces()        gravity (constant/g), viscosity (nu)
      project()            pressure Poisson equation with ghost-fluid p = 0;
                           with rigid bodies the coupled projection
      gridToParticle()     FLIP/PIC blend or APIC; a step whose particle
                           Courant number went over maxCo is taken again
                           shorter (from updateSolids() on)
      advectParticles()    RK2/RK3 in the divergence-free field
      correctParticleDensity()  displace particles towards uniform density
      reseedParticles()    models act on the moved particles; particles
                           on an open patch leave; optional reseeding
      write()              U, p, p_rgh, alpha.water and the cloud

    U is the liquid's velocity, zero in cells without liquid; p is the
    pressure relative to the free surface; p_rgh is interFoam's, with the
    air's density of an interFoam-style transportProperties and
    constant/hRef. The start time gets U, p and p_rgh where it lacks them,
    the run itself unchanged. It is the IOdictionary
    constant/picinProperties, registered with the mesh: function objects
    find it with mesh.lookupObject<picinSolver>("picinProperties").

    The entries of constant/picinProperties, with their defaults:
    doc/picinProperties.md; the output fields, the log and the restart:
    doc/running.md.

See also
    Foam::timeStepControl
    Foam::picinParticles
    Foam::freeSurface
    Foam::pressureProjection
    Foam::rigidBodies
    Foam::solidGeometry

SourceFiles
    picinSolver.C

\*---------------------------------------------------------------------------*/

#ifndef picinSolver_H
#define picinSolver_H

#include "IOdictionary.H"
#include "dictionaryReader.H"
#include "uniformGrid.H"
#include "solidGeometry.H"
#include "faceVelocity.H"
#include "picinParticles.H"
#include "freeSurface.H"
#include "pressureProjection.H"
#include "viscousDiffusion.H"
#include "particleTransfer.H"
#include "timeStepControl.H"
#include "stepCost.H"
#include "picinModel.H"
#include "rigidBodies.H"
#include "volFields.H"
#include "uniformDimensionedFields.H"

#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class picinSolver Declaration
\*---------------------------------------------------------------------------*/

class picinSolver
:
    public IOdictionary
{
private:

    // Private Data

        fvMesh& mesh_;

        //- The reads of constant/picinProperties, each recorded: the
        //  entries that none read are warned about
        const dictionaryReader properties_;

        //- Uniform grid addressing
        uniformGrid grid_;

        //- Gravity
        vector g_;

        //- Density and kinematic viscosity of the liquid
        scalar rho_;
        scalar nu_;

        //- Density of the air (interFoam's other phase; 0 without one),
        //  for p_rgh only
        scalar rhoAir_;

        //- Reference of gh: ghRef = -mag(g) hRef (constant/hRef, or 0)
        scalar ghRef_;

        //- Phase name (alpha.<phase>)
        word phaseName_;

        //- The time step from the particles' Courant number
        timeStepControl timeControl_;

        //- Runge-Kutta order of the advection (2 or 3)
        label advectionOrder_;

        //- Cells a particle moves at most per advection sub-step
        scalar advectionCo_;

        //- Extrapolation layers
        label nExtrapolate_;

        //- Relaxation factor of the particle density correction (0: off)
        scalar densityRelax_;

        //- A particle moved by the density correction takes the change of
        //  the grid velocity along its displacement
        bool densityCarryVelocity_;

        //- Liquid volume enclosed by the level set at the first step of
        //  this run (-1 before), for the log
        scalar volume0_;

        //- The same at the start of the current step, the volume of the
        //  water that had left through open patches then, and its time
        //  index
        scalar volumeNow_;
        scalar leftVolumeNow_;
        label volumeIndex_;

        //- Write the particle volume fraction (field particleFraction)
        bool writeParticleFraction_;

        //- Time-centred kick: the forces act over the mean of the last
        //  and the current time step (variable-step leapfrog); false:
        //  over the current step
        bool centredKick_;

        //- The time step of the last step (-1 before the first)
        scalar lastDeltaT_;

        //- The time over which the forces of this step act
        scalar kickDeltaT_;

        //- Particles
        picinParticles particles_;

        //- Walls, fixed structures and moving solids
        solidGeometry solids_;

        //- MAC velocity
        faceVelocity U_;

        //- Face velocity after particleToGrid (FLIP needs it); after the
        //  transfer to the particles, scratch for the projected velocity
        FixedList<scalarField, 3> uOld_;

        //- Valid flags of the projected velocity, kept over the density
        //  correction
        FixedList<List<bool>, 3> validSave_;

        //- Free surface
        freeSurface surface_;

        //- Pressure projection
        pressureProjection projection_;

        //- The viscous term
        viscousDiffusion viscous_;

        //- Transfer scheme
        autoPtr<particleTransfer> transfer_;

        //- Output fields
        volVectorField Uc_;
        volScalarField p_;
        volScalarField p_rgh_;
        volScalarField alpha_;

        //- Potential of the particle density correction
        volScalarField q_;

        //- Models acting inside the step
        DynamicList<picinModel*> models_;

        //- Rigid bodies of constant/bodies (null without the file); one of
        //  the models, and the coupled projection
        autoPtr<rigidBodies> bodies_;

        //- Per particle PIC weight (only when a model asks)
        scalarField picWeight_;

        //- Were the particles seeded this run (not read from a cloud)?
        bool seeded_;

        //- Has the surface been rebuilt since the particles last moved?
        bool surfaceUpToDate_;

        //- Have the solids changed since the surface's reference filling?
        bool solidsChanged_;

        //- Courant numbers of the particles at the start of the step
        scalar CoMax_;
        scalar CoMean_;

        //- Largest particle speed at the start of the run
        scalar initialSpeed_;

        //- Particles at the first step of the run, and the last time
        //  written (the last state the end-of-step check passed)
        label nParticles0_;
        word lastWritten_;

        //- Particles that had left through open patches at the start of
        //  the run (a restart continues the counts)
        label nLeft0_;

        //- The particles' largest and mean Courant rates at the end of the
        //  last step (checkStep), for the next step's length
        mutable scalar endRateMax_;
        mutable scalar endRateMean_;
        mutable bool endRatesValid_;

        //- Has the velocity scale been reported?
        bool velocityScaleReported_;

        //- Has a fixed time step above maxFixedCourant been warned about?
        bool courantWarned_;

        //- At the start of the step, for a step taken again shorter: the
        //  particles' velocities and the last time step
        DynamicList<vector> uStart_;
        scalar lastDeltaTStart_;

        //- Largest rate of change of a particle's Courant rate over the
        //  last step (1/s^2)
        scalar accelRate_;

        //- The cost of the steps by phase
        stepCost cost_;

        //- Wall clock and simulated time at the start of the run, and the
        //  wall clock of the last progress line
        std::chrono::steady_clock::time_point runStart_;
        scalar runStartTime_;
        mutable std::chrono::steady_clock::time_point progressTick_;


    // Private Member Functions

        //- Read transportProperties
        void readTransport();

        //- Read constant/hRef (if present) into ghRef_
        void readhRef();

        //- p_rgh = p - rho gh from p_ and alpha_
        void updatePrgh();

        //- The cell velocity U from the face velocities, zero where
        //  alpha_ is zero (the liquid's velocity)
        void updateU();

        //- Particles take the grid velocity; the models correct them
        void transferToParticles();

        //- Write U, p and p_rgh into the start time directory where it
        //  lacks them (see the class description)
        void writeStartFields();

        //- Seed from alpha or read the cloud of the start time
        void initParticles();

        //- Write the cells' fluid fraction (field fluidFraction)
        void writeFluidFraction() const;

        //- Volume of the particles that left through open patches in the
        //  run (particle volume: cell volume over particlesPerCell)
        scalar leftVolume() const;

        //- Free fall across the domain (0 without gravity)
        scalar freeFallSpeed() const;


public:

    // Static Data

        //- A particle faster than this multiple of the velocity scale is
        //  a runaway solution
        static const scalar runawayFactor;

        //- Wall time between progress lines (s)
        static const scalar progressInterval;

        //- A particle count (with reseeding) beyond this factor of the
        //  initial one, or below its inverse, is a runaway
        static const scalar runawayCountFactor;

        //- Largest particle Courant number of a fixed time step
        //  (adjustTimeStep no) that passes without a warning
        static const scalar maxFixedCourant;


    //- Runtime type information
    TypeName("picinSolver");


    // Constructors

        //- Construct for the run's time and mesh, reading
        //  constant/picinProperties
        picinSolver(Time& runTime, fvMesh& mesh);


    //- Destructor: detaches the models
    virtual ~picinSolver();


    // Member Functions

        // Access

            const fvMesh& mesh() const { return mesh_; }
            const uniformGrid& grid() const { return grid_; }

            //- The picinSolver of a mesh; FatalIOError naming dict when
            //  the case is not run by picinFoam
            static picinSolver& New
            (
                const objectRegistry& obr,
                const dictionary& dict
            );
            const vector& g() const { return g_; }
            scalar rho() const { return rho_; }
            scalar rhoAir() const { return rhoAir_; }
            scalar nu() const { return nu_; }
            picinParticles& particles() { return particles_; }
            const picinParticles& particles() const { return particles_; }
            solidGeometry& solids() { return solids_; }
            const solidGeometry& solids() const { return solids_; }
            faceVelocity& U() { return U_; }
            const faceVelocity& U() const { return U_; }
            //- The face velocities of the step's start (after
            //  particleToGrid, before the forces), until gridToParticle
            const FixedList<scalarField, 3>& uOld() const { return uOld_; }
            //- The surface of the last reconstruction
            const freeSurface& surface() const { return surface_; }

            //- The surface of the particles as they are now (rebuilt if
            //  they moved; the next step then reuses it)
            const freeSurface& currentSurface();

            //- Particles were moved by a model: the surface is stale
            void particlesMoved() { surfaceUpToDate_ = false; }

            //- Were the particles seeded this run (not read from a cloud:
            //  a restart)?
            bool seeded() const { return seeded_; }
            const volScalarField& p() const { return p_; }
            scalar CoMax() const { return CoMax_; }

            //- The rigid bodies of constant/bodies (null without them)
            rigidBodies* bodies() { return bodies_.get(); }


        // Models

            void addModel(picinModel& model);
            void removeModel(picinModel& model);


        // Time step

            //- Velocity scale of the case (m/s): the largest of the initial
            //  particle speed, free fall across the domain (when there is
            //  gravity) and the models' velocityScale()
            scalar velocityScale() const;

            //- Courant number of the particles and the new deltaT; a
            //  particle faster than runawayFactor x velocityScale() stops
            //  the run
            void setDeltaT();

            //- The particles' largest and mean Courant rates (1/s): those
            //  of the end of the last step, else measured
            void courantRates(scalar& rateMax, scalar& rateMean);

            //- The velocity scale and the runaway limit, in the log
            void reportVelocityScale() const;

            //- Warn once when a fixed deltaT exceeds maxFixedCourant
            void warnFixedCourant();

            //- Where the fastest particle is (debug)
            void reportFastestParticle() const;

            //- deltaT from maxCo for the largest Courant rate, maxDeltaT,
            //  the models' limits, aligned with the next write time
            void adjustDeltaT(const scalar rateMax);


        // The step

            void updateSolids();
            void particleToGrid();
            void reconstructSurface();
            void applyForces();
            void project();
            void gridToParticle();
            void advectParticles();
            void correctParticleDensity();
            void reseedParticles();

            //- Print the step's particle line
            void report() const;

            //- A progress line (simulated time of the end time, wall time,
            //  ETA, particles, volume change) every progressInterval of
            //  wall time and at the last step
            void reportProgress() const;

            //- The end of a step: stop before anything is written when a
            //  particle is not finite, faster than the runaway limit, or
            //  the particle count ran away, naming the particle, its cell
            //  and the last time written (the last good state)
            void checkStep() const;

            //- Restart: the solvers' initial guesses (p, qDensity) and the
            //  step control's state of the restart time
            //  (uniform/picinState)
            void readRestartState();

            //- Write time: the step control's state (uniform/picinState)
            void writeRestartState() const;


        // Output

            //- At write times: update U, p_rgh, alpha and write the cloud
            void write();

            //- Cost per phase over the run
            void writeCost(Ostream& os) const;

            //- regIOobject: nothing extra (the dictionary is not rewritten)
            virtual bool writeData(Ostream&) const { return true; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
