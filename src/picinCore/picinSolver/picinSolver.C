/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "picinSolver.H"
#include "zeroGradientFvPatchFields.H"
#include "cloud.H"
#include "liquidCheck.H"
#include "uniformState.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(picinSolver, 0);

    //- Courant number up to which densityCorrection is the fraction
    //  relaxed per step. Beyond it, with m = Co/densityRelaxCo, the
    //  fraction is 1 - (1 - densityCorrection)^(m^2) and a particle may be
    //  displaced by densityShift*m cells (at most maxDensityShift): the
    //  particles that converge on a wall within one long step are
    //  compressed more than in m short ones, so long steps relax more and
    //  displace further (the level-set volume at large maxCo: REPORT.md,
    //  Method choices). The default 0.05 was chosen at maxCo 0.5, which
    //  this leaves as it is
    static const scalar densityRelaxCo = 0.5;

    //- Displacement of the density correction per step, in cells, per
    //  densityRelaxCo of motion, and at most
    static const scalar densityShift = 0.25;
    static const scalar maxDensityShift = 1;

    //- Redos of one step at most (one has sufficed in tutorials/damBreak)
    static const label maxStepRedos = 3;

    //- A redo aims this fraction of maxCo: the shorter step gives nearly
    //  the velocities of the longer one where the pressure turns the flow
    //  at once (a second redo otherwise)
    static const scalar redoTarget = 0.98;
}

// Two orders of magnitude above any speed the case can produce (free fall
// from far above the domain, the paddle, the initial flow): only a solution
// that has blown up gets there
const Foam::scalar Foam::picinSolver::runawayFactor = 100;

// A progress line every half minute of wall time: one line for a short
// test run, some forty for the hour of the full wave tank
const Foam::scalar Foam::picinSolver::progressInterval = 30;

// Reseeding keeps each interior cell between minParticlesPerCell and
// maxParticlesPerCell: the count of a sound run stays within a few percent
// of the initial one (water enters or leaves no cell but by the flow); a
// factor of two either way is particles created or lost by a failed step
const Foam::scalar Foam::picinSolver::runawayCountFactor = 2;

// A particle that crosses more than a cell per step skips the cells between:
// the transfers and the surface lose it (the damBreak tutorial at a fixed
// deltaT 0.02, Courant 25, lost 46% of its water)
const Foam::scalar Foam::picinSolver::maxFixedCourant = 1;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

static IOobject picinPropertiesIO(const fvMesh& mesh)
{
    return IOobject
    (
        "picinProperties",
        mesh.time().constant(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE
    );
}


static vector readGravity(const fvMesh& mesh)
{
    const uniformDimensionedVectorField g
    (
        IOobject
        (
            "g",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    return g.value();
}

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::picinSolver::readTransport()
{
    const IOdictionary transport
    (
        IOobject
        (
            "transportProperties",
            mesh_.time().constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    // interFoam cases: the liquid's subdictionary
    const dictionary& dict =
        transport.found(phaseName_) && transport.isDict(phaseName_)
      ? transport.subDict(phaseName_)
      : transport;

    nu_ = dimensionedScalar("nu", dimViscosity, dict).value();
    rho_ =
        dict.found("rho")
      ? dimensionedScalar("rho", dimDensity, dict).value()
      : 1000.0;

    if (nu_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "nu " << nu_ << " must not be negative" << exit(FatalIOError);
    }
    if (rho_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "rho " << rho_ << " must be positive" << exit(FatalIOError);
    }

    // interFoam cases: the other phase is the air; its density enters
    // p_rgh's mixture density only (the particles carry the liquid)
    rhoAir_ = 0;
    if (transport.found("phases"))
    {
        const wordList phases(transport.get<wordList>("phases"));
        for (const word& ph : phases)
        {
            if (ph != phaseName_ && transport.isDict(ph))
            {
                const dictionary& air = transport.subDict(ph);
                if (air.found("rho"))
                {
                    rhoAir_ =
                        dimensionedScalar("rho", dimDensity, air).value();
                }
            }
        }
    }
    if (rhoAir_ < 0)
    {
        FatalIOErrorInFunction(transport)
            << "rho " << rhoAir_ << " of the air must not be negative"
            << exit(FatalIOError);
    }
}


void Foam::picinSolver::readhRef()
{
    // As interFoam's readhRef.H
    const uniformDimensionedScalarField hRef
    (
        IOobject
        (
            "hRef",
            mesh_.time().constant(),
            mesh_,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        ),
        dimensionedScalar(dimLength, Zero)
    );
    ghRef_ = -mag(g_)*hRef.value();
}


void Foam::picinSolver::updatePrgh()
{
    const vectorField& C = mesh_.C().primitiveField();
    const scalarField& p = p_.primitiveField();
    const scalarField& alpha = alpha_.primitiveField();
    scalarField& prgh = p_rgh_.primitiveFieldRef();
    forAll(prgh, celli)
    {
        const scalar rho = alpha[celli]*rho_ + (1 - alpha[celli])*rhoAir_;
        prgh[celli] = p[celli] - rho*((g_ & C[celli]) - ghRef_);
    }
    p_rgh_.correctBoundaryConditions();

    // Open patches: p = 0 at the face, the density of the cell inside
    const boundaryConditions& bcs = solids_.boundaries();
    forAll(p_rgh_.boundaryField(), patchi)
    {
        if (bcs.kind(patchi) != boundaryConditions::OPEN) continue;
        const labelUList& fc = mesh_.boundary()[patchi].faceCells();
        const vectorField& Cf = mesh_.C().boundaryField()[patchi];
        scalarField pb(fc.size());
        forAll(fc, i)
        {
            const scalar a = alpha[fc[i]];
            pb[i] = -(a*rho_ + (1 - a)*rhoAir_)*((g_ & Cf[i]) - ghRef_);
        }
        p_rgh_.boundaryFieldRef()[patchi] == pb;
    }
}


void Foam::picinSolver::updateU()
{
    U_.reconstruct(Uc_);

    // The face velocities extrapolated into the air serve the transfer and
    // the advection only; written, they show a flow where there is no
    // liquid (the short flume at 1 s: 0.49 m/s in the air against 0.18 m/s
    // in the water; tutorials/damBreak at 1 s: up to 2.9 m/s in cells
    // without liquid)
    const scalarField& alpha = alpha_.primitiveField();
    vectorField& U = Uc_.primitiveFieldRef();
    forAll(U, celli)
    {
        if (alpha[celli] <= 0)
        {
            U[celli] = Zero;
        }
    }
    Uc_.correctBoundaryConditions();
}


void Foam::picinSolver::initParticles()
{
    particles_.setAffine(transfer_->affine());

    if (particles_.read())
    {
        return;
    }

    const word alphaName(IOobject::groupName("alpha", phaseName_));
    IOobject alphaIO
    (
        alphaName,
        mesh_.time().timeName(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!alphaIO.typeHeaderOk<volScalarField>(true))
    {
        FatalErrorInFunction
            << "Neither a cloud in " << mesh_.time().timeName()/cloud::prefix
            /particles_.cloudName() << " nor the field "
            << mesh_.time().timeName()/alphaName << " to seed particles from"
            << nl << "    Write " << alphaName << " (e.g. with setFields) in"
            << " the start time directory" << exit(FatalError);
    }

    const volScalarField alpha0(alphaIO, mesh_);
    const volVectorField U0
    (
        IOobject
        (
            "U",
            mesh_.time().timeName(),
            mesh_,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensionedVector(dimVelocity, Zero)
    );

    particles_.seed(alpha0, U0, g_, solids_.cellFraction());
    seeded_ = true;
    const label nInSolids = solids_.removeInside(particles_);
    const label nThinned = solids_.thinCutCells(particles_);

    Info<< "Seeded " << returnReduce(particles_.size(), sumOp<label>())
        << " particles from " << alphaName << " ("
        << particles_.particlesPerCell() << " per cell";
    if (solids_.any())
    {
        Info<< "; " << returnReduce(nInSolids, sumOp<label>())
            << " that fell inside solids left out, "
            << returnReduce(nThinned, sumOp<label>())
            << " more left out of cut cells";
    }
    Info<< ")" << endl;

    // No liquid to start from: refused before anything is written, but
    // for bodies in air (a body sliding on a dry bed, external forces)
    if (returnReduce(particles_.size(), sumOp<label>()) > 0)
    {
        return;
    }
    if (isFile(mesh_.time().constantPath()/"bodies"))
    {
        Info<< "No liquid: the bodies of constant/bodies move in air"
            << endl;
    }
    else
    {
        const liquidCheck check(grid_);
        check.checkLiquid(alpha0);
        check.refuseCovered
        (
            alpha0,
            mesh_.time().constantPath()/"solids",
            solids_.fixed(),
            "solid"
        );
    }
}


void Foam::picinSolver::readRestartState()
{
    // The solvers' initial guesses: the pressure and the density
    // correction's potential of the step before (without them the first
    // step after a restart starts from zero and the run departs from the
    // uninterrupted one by the solvers' tolerance)
    const auto readGuess = [this](volScalarField& f)
    {
        IOobject io
        (
            f.name(),
            mesh_.time().timeName(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
        if (io.typeHeaderOk<volScalarField>(true))
        {
            f.primitiveFieldRef() = volScalarField(io, mesh_).primitiveField();
            return true;
        }
        return false;
    };
    const bool pRead = readGuess(p_);
    const bool qRead = readGuess(q_);

    // The step control's state of the last step
    const uniformState state("picinState", mesh_);
    if (state.found())
    {
        accelRate_ = state.get<scalar>("accelRate");
        volume0_ = state.getOrDefault<scalar>("levelSetVolume0", -1);
        lastDeltaT_ = state.getOrDefault<scalar>("lastDeltaT", lastDeltaT_);
        solids_.boundaries().readLeft(state);
    }
    timeControl_.restart(lastDeltaT_);
    Info<< "Restart at " << mesh_.time().timeName() << ": initial guesses "
        << (pRead ? "p" : "") << (qRead ? " qDensity" : "")
        << (pRead || qRead ? " read" : "none (p and qDensity missing)")
        << ", step control state "
        << (state.found() ? "read" : "missing (uniform/picinState)") << endl;
}


void Foam::picinSolver::writeRestartState() const
{
    uniformState state("picinState", mesh_, false);
    state.note() = "picinFoam's state for a restart from this time";
    state.add("accelRate", accelRate_);
    state.add("levelSetVolume0", volume0_);
    state.add("lastDeltaT", lastDeltaT_);
    solids_.boundaries().writeLeft(state);
    state.regIOobject::write();
}


void Foam::picinSolver::writeStartFields()
{
    const fileName dir(mesh_.time().timePath());
    const auto missing = [&dir](const word& name)
    {
        return !isFile(dir/name) && !isFile(dir/name + ".gz");
    };
    const bool needU = missing(Uc_.name());
    const bool needP = missing(p_.name());
    const bool needPrgh = missing(p_rgh_.name());
    if (!needU && !needP && !needPrgh)
    {
        return;
    }

    // A first step without its motion: the particles' velocities onto the
    // grid and the surface (for U and the alpha of p_rgh, not written),
    // then gravity over the first time step and the projection (p). The
    // working state it touches is either rebuilt by the first step
    // (face velocities, surface) or put back (p: the first step's initial
    // guess, costs)
    const stepCost cost0(cost_);
    particleToGrid();
    reconstructSurface();

    // U is masked and p_rgh's density taken with the alpha beside them:
    // the start time's own (e.g. from setFields), else the particles'
    IOobject alphaIO
    (
        alpha_.name(),
        mesh_.time().timeName(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (alphaIO.typeHeaderOk<volScalarField>(true))
    {
        alpha_.primitiveFieldRef() =
            volScalarField(alphaIO, mesh_).primitiveField();
        alpha_.correctBoundaryConditions();
    }
    else
    {
        surface_.writeAlpha(alpha_);
    }
    updateU();

    const scalar dt = mesh_.time().deltaTValue();
    U_.addAcceleration(g_, dt);
    projection_.solve(U_, surface_, p_, rho_, dt);
    updatePrgh();

    wordList written;
    if (needU) { Uc_.write(); written.append(Uc_.name()); }
    if (needP) { p_.write(); written.append(p_.name()); }
    if (needPrgh) { p_rgh_.write(); written.append(p_rgh_.name()); }
    Info<< "Wrote " << written << " into the start time "
        << mesh_.time().timeName() << " (U from the particles, p of a"
        << " first step of " << dt << " s)" << endl;

    p_ = dimensionedScalar(dimPressure, Zero);
    surfaceUpToDate_ = false;
    cost_ = cost0;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::picinSolver::picinSolver(Time& runTime, fvMesh& mesh)
:
    IOdictionary(picinPropertiesIO(mesh)),
    mesh_(mesh),
    properties_(*this),
    grid_(mesh),
    g_(readGravity(mesh)),
    rho_(1000),
    nu_(0),
    rhoAir_(0),
    ghRef_(0),
    phaseName_(properties_.getOrDefault<word>("phase", "water")),
    timeControl_(runTime),
    advectionOrder_(2),
    advectionCo_(properties_.getOrDefault<scalar>("advectionCo", 1)),
    nExtrapolate_(properties_.getOrDefault<label>("extrapolationLayers", -1)),
    densityRelax_(properties_.getOrDefault<scalar>("densityCorrection", 0.05)),
    densityCarryVelocity_
    (
        properties_.getOrDefault<bool>("densityCarryVelocity", true)
    ),
    volume0_(-1),
    volumeNow_(-1),
    leftVolumeNow_(0),
    volumeIndex_(-1),
    writeParticleFraction_
    (
        properties_.getOrDefault<bool>("writeParticleFraction", false)
    ),
    centredKick_(properties_.getOrDefault<bool>("centredKick", true)),
    lastDeltaT_(-1),
    kickDeltaT_(0),
    particles_(grid_, properties_),
    solids_(grid_),
    U_(solids_),
    surface_(grid_, properties_),
    projection_(grid_),
    viscous_(grid_, properties_),
    transfer_(particleTransfer::New(grid_, properties_)),
    Uc_
    (
        IOobject
        (
            "U",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        solids_.boundaries().velocityTypes()
    ),
    p_
    (
        IOobject
        (
            "p",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimPressure, Zero),
        solids_.boundaries().pressureTypes()
    ),
    p_rgh_
    (
        IOobject
        (
            "p_rgh",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimPressure, Zero),
        solids_.boundaries().pressureTypes()
    ),
    alpha_
    (
        IOobject
        (
            IOobject::groupName("alpha", phaseName_),
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    q_
    (
        IOobject
        (
            "qDensity",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimArea, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    seeded_(false),
    surfaceUpToDate_(false),
    solidsChanged_(true),
    CoMax_(0),
    CoMean_(0),
    initialSpeed_(0),
    nParticles0_(0),
    lastWritten_(mesh.time().timeName()),
    nLeft0_(0),
    endRateMax_(0),
    endRateMean_(0),
    endRatesValid_(false),
    velocityScaleReported_(false),
    courantWarned_(false),
    lastDeltaTStart_(-1),
    accelRate_(0),
    cost_(),
    runStart_(std::chrono::steady_clock::now()),
    runStartTime_(mesh.time().value()),
    progressTick_(runStart_)
{
    if (Pstream::parRun())
    {
        // The grid addressing already works on decomposed meshes; the
        // particle exchange and the transfers across processor patches
        // do not yet: refuse rather than give a wrong answer
        FatalErrorInFunction
            << "picinFoam does not run in parallel yet (-parallel): the"
            << " particle transfer across processor boundaries is not"
            << " implemented. Run serially." << exit(FatalError);
    }

    readTransport();
    readhRef();
    solids_.boundaries().setWallVelocities(Uc_);

    // A restarted run continues the leapfrog and the step control: the
    // step before the restart is the one of picinState (else Time's)
    if (mesh.time().timeIndex() > 0)
    {
        lastDeltaT_ = mesh.time().deltaTValue();
        readRestartState();
    }

    const word adv(properties_.getOrDefault<word>("advection", "RK2"));
    if (adv == "RK2")
    {
        advectionOrder_ = 2;
    }
    else if (adv == "RK3")
    {
        advectionOrder_ = 3;
    }
    else
    {
        FatalIOErrorInFunction(*this)
            << "advection " << adv << " unknown: RK2 or RK3"
            << exit(FatalIOError);
    }

    if (advectionCo_ < 0)
    {
        FatalIOErrorInFunction(*this)
            << "advectionCo " << advectionCo_ << " must not be negative"
            << exit(FatalIOError);
    }

    if (densityRelax_ < 0 || densityRelax_ > 1)
    {
        FatalIOErrorInFunction(*this)
            << "densityCorrection " << densityRelax_
            << " out of range [0, 1]" << exit(FatalIOError);
    }

    if (nExtrapolate_ < 0)
    {
        nExtrapolate_ = label(ceil(timeControl_.maxCo())) + 3;
    }

    for (direction d = 0; d < 3; ++d)
    {
        uOld_[d].setSize(U_.u(d).size(), 0);
        validSave_[d].setSize(U_.valid(d).size(), false);
    }

    Info<< "picinFoam grid: " << grid_.globalN() << " cells of "
        << grid_.spacing() << " from " << grid_.origin() << " ("
        << grid_.nDim() << "D)" << nl
        << "Liquid: rho " << rho_ << ", nu " << nu_ << "; gravity " << g_
        << nl << "p_rgh: air rho " << rhoAir_ << ", ghRef " << ghRef_
        << endl;
    solids_.boundaries().report(Info);

    // Misspelt entries would be ignored and their defaults used
    properties_.warn();

    initParticles();

    // Rigid bodies: only with constant/bodies
    bodies_ = rigidBodies::New(*this);

    forAll(particles_.u(), i)
    {
        initialSpeed_ = max(initialSpeed_, mag(particles_.u()[i]));
    }
    reduce(initialSpeed_, maxOp<scalar>());
    nParticles0_ = returnReduce(particles_.size(), sumOp<label>());
    nLeft0_ = solids_.boundaries().nLeftTotal();

    writeStartFields();
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::picinSolver::~picinSolver()
{
    forAll(models_, i)
    {
        models_[i]->solver_ = nullptr;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::picinSolver& Foam::picinSolver::New
(
    const objectRegistry& obr,
    const dictionary& dict
)
{
    if (!obr.foundObject<picinSolver>("picinProperties"))
    {
        FatalIOErrorInFunction(dict)
            << "Function object " << dict.dictName() << " needs the"
            << " picinFoam solver (no picinSolver registered)"
            << exit(FatalIOError);
    }
    return obr.lookupObjectRef<picinSolver>("picinProperties");
}


void Foam::picinSolver::addModel(picinModel& model)
{
    models_.append(&model);
}


void Foam::picinSolver::removeModel(picinModel& model)
{
    DynamicList<picinModel*> kept;
    forAll(models_, i)
    {
        if (models_[i] != &model) kept.append(models_[i]);
    }
    models_.transfer(kept);
}


Foam::scalar Foam::picinSolver::leftVolume() const
{
    return solids_.boundaries().nLeftTotal()*particles_.particleVolume();
}


Foam::scalar Foam::picinSolver::freeFallSpeed() const
{
    // Gravity-driven flow in this box cannot go faster than free fall
    // across it
    const vector L(cmptMultiply(vector(grid_.globalN()), grid_.spacing()));
    return sqrt(2*mag(g_)*mag(L));
}


Foam::scalar Foam::picinSolver::velocityScale() const
{
    scalar u =
        max
        (
            max(initialSpeed_, freeFallSpeed()),
            solids_.boundaries().wallSpeed()
        );
    forAll(models_, i)
    {
        u = max(u, models_[i]->velocityScale());
    }
    return u;
}


void Foam::picinSolver::courantRates(scalar& rateMax, scalar& rateMean)
{
    // The particles' Courant rates: those checkStep() measured at the end
    // of the last step (nothing moves them in between), else measured now
    // (the first step of the run)
    rateMax = endRateMax_;
    rateMean = endRateMean_;
    if (!endRatesValid_)
    {
        particles_.courantRates(rateMax, rateMean);
        if (!std::isfinite(rateMean) || !std::isfinite(rateMax))
        {
            particles_.checkFinite("seeding or reading");
        }
    }
    endRatesValid_ = false;
}


void Foam::picinSolver::reportVelocityScale() const
{
    // Nothing in the case moves the water faster than its velocity scale:
    // far beyond it is a runaway solution, which checkStep() stops at the
    // end of every step
    const scalar uScale = velocityScale();
    const scalar uLimit = runawayFactor*uScale + SMALL;
    Info<< "Velocity scale " << uScale << " m/s (initial particle"
        << " speed " << initialSpeed_ << ", free fall "
        << freeFallSpeed();
    if (solids_.boundaries().wallSpeed() > 0)
    {
        Info<< ", moving walls " << solids_.boundaries().wallSpeed();
    }
    forAll(models_, i)
    {
        Info<< ", " << models_[i]->modelName() << " "
            << models_[i]->velocityScale();
    }
    Info<< "): a particle faster than " << uLimit
        << " m/s is a runaway" << endl;
}


void Foam::picinSolver::warnFixedCourant()
{
    const Time& runTime = mesh_.time();
    const scalar dt0 = runTime.deltaTValue();

    const scalar maxCo = timeControl_.maxCo();
    if (!timeControl_.adjust() && CoMax_ > maxFixedCourant && !courantWarned_)
    {
        IOWarningInFunction(runTime.controlDict())
            << "adjustTimeStep no with deltaT " << dt0 << ": the particle"
            << " Courant number is " << CoMax_ << " at time "
            << runTime.timeName() << ", above " << maxFixedCourant
            << " (particles cross more than a cell per step; water is lost)"
            << nl << "    Set adjustTimeStep yes (maxCo " << maxCo << ")"
            << " or a deltaT that keeps it below " << maxFixedCourant
            << " in the fastest flow (now deltaT " << dt0*maxCo/CoMax_
            << " for Courant " << maxCo << "). Warned once." << endl;
        courantWarned_ = true;
    }
}


void Foam::picinSolver::reportFastestParticle() const
{
    const vector& rh = grid_.rSpacing();
    label iMax = -1;
    scalar rMax = -1;
    forAll(particles_.u(), i)
    {
        const scalar r = cmptMax(cmptMultiply(cmptMag(particles_.u()[i]), rh));
        if (r > rMax) { rMax = r; iMax = i; }
    }
    if (iMax >= 0)
    {
        Info<< "    fastest particle at " << particles_.x()[iMax]
            << " velocity " << particles_.u()[iMax] << endl;
    }
}


void Foam::picinSolver::adjustDeltaT(const scalar rateMax)
{
    scalar dt = timeControl_.courantDeltaT(rateMax, accelRate_);
    forAll(models_, i)
    {
        models_[i]->limitDeltaT(*this, dt);
    }
    timeControl_.setDeltaT(dt);
}


void Foam::picinSolver::setDeltaT()
{
    const Time& runTime = mesh_.time();

    // The step's start, should it be taken again
    timeControl_.startStep();
    lastDeltaTStart_ = lastDeltaT_;

    scalar rateMax, rateMean;
    courantRates(rateMax, rateMean);
    if (!velocityScaleReported_)
    {
        reportVelocityScale();
        velocityScaleReported_ = true;

        // The particles the first step starts from: the moving solids of
        // the function objects (a paddle) removed theirs since seeding
        // (the short flume's paddle 4800 of 288000), and the particle
        // balance and the runaway count are taken from here
        nParticles0_ = returnReduce(particles_.size(), sumOp<label>());
    }

    const scalar dt0 = runTime.deltaTValue();
    CoMax_ = rateMax*dt0;
    CoMean_ = rateMean*dt0;
    Info<< "Courant Number mean: " << CoMean_ << " max: " << CoMax_ << endl;

    warnFixedCourant();
    if (debug)
    {
        reportFastestParticle();
    }
    if (timeControl_.adjust())
    {
        adjustDeltaT(rateMax);
    }
}


void Foam::picinSolver::updateSolids()
{
    if (models_.empty())
    {
        return;
    }
    forAll(models_, i)
    {
        models_[i]->updateSolids(*this);
    }
    solids_.update();
    // The liquid cells depend on the cut cells: rebuild the surface
    surfaceUpToDate_ = false;
    if (solids_.anyMoving()) solidsChanged_ = true;
}


void Foam::picinSolver::particleToGrid()
{
    // The liquid cells of the particles now, for the faces near the surface
    // (the surface does not depend on the face velocities)
    reconstructSurface();
    cost_.start();
    transfer_->particleToGrid(particles_, U_);
    if (bodies_.valid()) bodies_->keepParticleWeights(U_);
    U_.extrapolate(nExtrapolate_);
    U_.constrain(surface_.liquid());
    for (direction d = 0; d < 3; ++d)
    {
        uOld_[d] = U_.u(d);
    }
    cost_.stop(stepCost::TRANSFER);
}


void Foam::picinSolver::reconstructSurface()
{
    cost_.start();
    if (!surfaceUpToDate_)
    {
        if (solidsChanged_)
        {
            surface_.updateReference(solids_, g_, particles_);
            solidsChanged_ = false;
        }
        surface_.update(particles_, U_.cellFraction(), &U_);
        surfaceUpToDate_ = true;
    }

    // The first surface of a step (of the particles at its start) gives
    // the volume for the log, also when it was built at the end of the
    // step before (by write() or a function object): a run restarted
    // from a write time logs the same volumes as the run it continues
    if (mesh_.time().timeIndex() != volumeIndex_)
    {
        volumeNow_ = surface_.enclosedVolume();
        if (volume0_ < 0) volume0_ = volumeNow_;
        leftVolumeNow_ = leftVolume();
        volumeIndex_ = mesh_.time().timeIndex();
    }
    cost_.stop(stepCost::SURFACE);
}


const Foam::freeSurface& Foam::picinSolver::currentSurface()
{
    reconstructSurface();
    return surface_;
}


void Foam::picinSolver::applyForces()
{
    cost_.start();
    // The particle velocities live half a step behind the positions
    // (symplectic Euler is leapfrog): with a changing time step the
    // velocity must be kicked over the mean of the steps either side, or
    // the time step that follows the fastest particle feeds energy in and
    // out with every change (a standing wave lost 7% of its height per
    // period under the Courant control, 1% with a fixed step)
    const scalar dt = mesh_.time().deltaTValue();
    kickDeltaT_ =
        (centredKick_ && lastDeltaT_ > 0) ? 0.5*(lastDeltaT_ + dt) : dt;
    lastDeltaT_ = dt;
    U_.addAcceleration(g_, kickDeltaT_);
    cost_.stop(stepCost::OTHER);

    cost_.start();
    viscous_.apply(U_, nu_, kickDeltaT_);
    cost_.stop(stepCost::VISCOSITY);
}


void Foam::picinSolver::project()
{
    cost_.start();
    if (bodies_.valid())
    {
        bodies_->project(projection_, U_, surface_, p_, rho_, kickDeltaT_);
    }
    else
    {
        projection_.solve(U_, surface_, p_, rho_, kickDeltaT_);
    }
    U_.extrapolate(nExtrapolate_);
    U_.constrain(surface_.liquid());
    cost_.stop(stepCost::PRESSURE);
}


void Foam::picinSolver::transferToParticles()
{
    bool anyPIC = false;
    forAll(models_, i)
    {
        if (!anyPIC)
        {
            picWeight_.setSize(particles_.size());
            picWeight_ = 0;
        }
        if (models_[i]->picWeight(*this, picWeight_))
        {
            anyPIC = true;
        }
    }
    transfer_->gridToParticle
    (
        particles_,
        U_,
        uOld_,
        anyPIC ? &picWeight_ : nullptr
    );

    forAll(models_, i)
    {
        models_[i]->correctParticles(*this);
    }
}


void Foam::picinSolver::gridToParticle()
{
    cost_.start();
    // The particles' velocities at the start of the step, for a redo
    if (timeControl_.adjust())
    {
        // (APIC's affine matrices are not kept: the transfer makes them
        // anew from the grid, whatever they were)
        uStart_ = particles_.u();
    }
    transferToParticles();

    // The Courant number of the step is that of the velocities the
    // particles have now: the pressure can change them at once (a jet
    // hitting a wall is turned in one step: the largest particle velocity
    // of tutorials/damBreak rose by 42% in the step to 0.6026 s, and by
    // 33% at the steps over maxCo that a bound on the last steps'
    // accelerations let through), so no bound from the start of the step
    // holds. A step that went beyond maxCo is taken again, shortened to
    // reach it: from the particles at its start, the solids, the transfer,
    // the forces and the projection on. tutorials/damBreak to 1 s: largest
    // Courant number 0.5 (0.705 before), 174 of 1668 steps taken again,
    // 37.6 s against 32.4 s. (The density correction that follows carries
    // no particle beyond maxCo: correctParticleDensity())
    for (label redo = 0; timeControl_.adjust() && redo < maxStepRedos; ++redo)
    {
        scalar rateMax, rateMean;
        particles_.courantRates(rateMax, rateMean);
        const scalar dt = mesh_.time().deltaTValue();
        const scalar Co = rateMax*dt;
        if (Co <= timeControl_.maxCo() || uStart_.size() != particles_.size())
        {
            break;
        }
        const scalar dtNew = redoTarget*dt*timeControl_.maxCo()/Co;
        Info<< "Particle Courant number " << Co << " over maxCo " << timeControl_.maxCo()
            << ": step taken again with deltaT = " << dtNew << endl;

        particles_.u() = uStart_;
        timeControl_.shortenStep(dtNew);
        lastDeltaT_ = lastDeltaTStart_;
        cost_.stop(stepCost::TRANSFER);

        updateSolids();
        particleToGrid();
        reconstructSurface();
        applyForces();
        project();

        cost_.start();
        transferToParticles();
    }

    // The largest rate of change of a particle's Courant rate, for the
    // next step's length
    accelRate_ = 0;
    if (timeControl_.adjust() && uStart_.size() == particles_.size())
    {
        const vector& rh = grid_.rSpacing();
        const DynamicList<vector>& u = particles_.u();
        forAll(u, i)
        {
            const vector du(cmptMag(u[i] - uStart_[i]));
            accelRate_ = max(accelRate_, cmptMax(cmptMultiply(du, rh)));
        }
        accelRate_ /= mesh_.time().deltaTValue();
        reduce(accelRate_, maxOp<scalar>());
    }
    cost_.stop(stepCost::TRANSFER);
}


void Foam::picinSolver::advectParticles()
{
    cost_.start();
    particles_.advect
    (
        U_,
        mesh_.time().deltaTValue(),
        advectionOrder_,
        advectionCo_
    );
    surfaceUpToDate_ = false;
    cost_.stop(stepCost::ADVECTION);
}


void Foam::picinSolver::correctParticleDensity()
{
    if (densityRelax_ <= 0)
    {
        return;
    }
    reconstructSurface();

    cost_.start();
    // The face arrays carry the displacement; the projected velocity is
    // swapped aside (uOld_ is not needed after gridToParticle) and back for
    // the models and the reseeding that follow (reseeded particles took
    // the displacement as their velocity before)
    for (direction d = 0; d < 3; ++d)
    {
        uOld_[d].swap(U_.u(d));
        validSave_[d].swap(U_.valid(d));
    }
    // The density errors grow with the particles' motion: beyond
    // densityRelaxCo, relax more and displace further (densityRelaxCo)
    scalar rateMax, rateMean;
    particles_.courantRates(rateMax, rateMean);
    const scalar Co = rateMax*mesh_.time().deltaTValue();
    const scalar motion = max(Co/densityRelaxCo, scalar(1));
    const scalar relax =
        motion > 1 ? 1 - pow(1 - densityRelax_, sqr(motion)) : densityRelax_;
    const scalar shift = min(densityShift*motion, maxDensityShift);
    projection_.solveDensity(U_, surface_, q_, relax, shift);
    U_.extrapolate(2);
    U_.closeSolids();
    U_.closeOpen();

    // A particle moved across the flow keeps its velocity relative to the
    // flow: without that, the correction mixes the velocities of
    // neighbouring particles (a small damping: 45 m tank, FLIP, first
    // harmonic 5 m from the paddle 1.9% higher with it, 7.5 m 0.5%)
    // The carried change takes no particle beyond maxCo: the Courant check
    // of gridToParticle() is behind (tutorials/damBreak at maxCo 5: 5.73
    // without the limit)
    const vector uMax
    (
        timeControl_.adjust()
      ? vector(timeControl_.maxCo()*grid_.spacing()/mesh_.time().deltaTValue())
      : vector::uniform(VGREAT)
    );
    particles_.displace
    (
        U_,
        densityCarryVelocity_ ? &uOld_ : nullptr,
        uMax
    );

    for (direction d = 0; d < 3; ++d)
    {
        uOld_[d].swap(U_.u(d));
        validSave_[d].swap(U_.valid(d));
    }
    surfaceUpToDate_ = false;
    cost_.stop(stepCost::DENSITY);
}


void Foam::picinSolver::reseedParticles()
{
    cost_.start();
    // Particles out of the solids, models that act on the advected
    // particles (relaxation zones) next, then the particle count per cell
    solids_.keepOut(particles_);
    forAll(models_, i)
    {
        models_[i]->endStep(*this);
    }
    // Particles on an open face have left the domain (after the models,
    // which follow each particle over the step)
    solids_.boundaries().removeLeft(particles_);
    particles_.sortByCell();
    particles_.reseed(surface_.interior(), U_);
    surfaceUpToDate_ = false;
    checkStep();
    cost_.endStep
    (
        particles_.size(),
        mesh_.time().deltaTValue(),
        mesh_.time().value()
    );
    cost_.stop(stepCost::OTHER);
}


void Foam::picinSolver::report() const
{
    Info<< "Particles: " << returnReduce(particles_.size(), sumOp<label>())
        << "  liquid cells: "
        << returnReduce(surface_.nLiquid(), sumOp<label>());
    if (volume0_ > 0)
    {
        Info<< "  level-set volume: "
            << 100*(volumeNow_/volume0_ - 1) << "%";
    }
    const label nAdd = returnReduce(particles_.nAdded(), sumOp<label>());
    const label nRem = returnReduce(particles_.nRemoved(), sumOp<label>());
    const label nCl = returnReduce(particles_.nClamped(), sumOp<label>());
    if (nAdd || nRem)
    {
        Info<< "  reseeded: +" << nAdd << " -" << nRem;
    }
    if (nCl)
    {
        Info<< "  put back into the fluid region: " << nCl;
    }
    const label nOut = returnReduce(solids_.nMoved(), sumOp<label>());
    if (nOut)
    {
        Info<< "  moved out of solids: " << nOut;
    }
    const boundaryConditions& bcs = solids_.boundaries();
    if (bcs.anyOpen())
    {
        forAll(mesh_.boundaryMesh(), patchi)
        {
            if (bcs.nLeft(patchi))
            {
                Info<< "  left through " << mesh_.boundaryMesh()[patchi].name()
                    << ": " << bcs.nLeft(patchi);
            }
        }
        Info<< "  left in all: " << bcs.nLeftTotal();
        if (volume0_ > 0)
        {
            Info<< "  level-set volume + left: "
                << 100*((volumeNow_ + leftVolumeNow_)/volume0_ - 1) << "%";
        }
    }
    Info<< endl;

    reportProgress();
}


void Foam::picinSolver::checkStep() const
{
    const Time& runTime = mesh_.time();
    const string restart
    (
        "    Nothing of this step is written: the last time written, "
      + lastWritten_ + ", is the last good state. Restart from it with a"
        " smaller maxCo or maxDeltaT in system/controlDict"
    );

    scalar& rateMax = endRateMax_;
    scalar& rateMean = endRateMean_;
    particles_.courantRates(rateMax, rateMean);
    endRatesValid_ = true;
    if (!std::isfinite(rateMax) || !std::isfinite(rateMean))
    {
        particles_.checkFinite
        (
            "the time step to " + runTime.timeName() + "\n" + restart
        );
    }

    const scalar uLimit = runawayFactor*velocityScale() + SMALL;
    const scalar uMax = rateMax*cmptMax(grid_.spacing());
    if (uMax > uLimit)
    {
        // The fastest particle, for the place
        const vector& rh = grid_.rSpacing();
        const DynamicList<vector>& u = particles_.u();
        label iMax = 0;
        scalar rMax = -1;
        forAll(u, i)
        {
            const scalar r = cmptMax(cmptMultiply(cmptMag(u[i]), rh));
            if (r > rMax) { rMax = r; iMax = i; }
        }
        FatalErrorInFunction
            << "Runaway solution in the time step to " << runTime.timeName()
            << ": particle " << particles_.id()[iMax] << " at "
            << particles_.x()[iMax] << " (cell "
            << grid_.cellLabel(particles_.cell()[iMax]) << ") moves at "
            << mag(u[iMax]) << " m/s, beyond " << uLimit << " m/s ("
            << runawayFactor << " x the velocity scale " << velocityScale()
            << " m/s of the case: initial particle speed, free fall across"
            << " the domain, moving walls, paddles)" << nl << restart.c_str()
            << exit(FatalError);
    }

    // The particles that left through open patches are not lost
    const label n =
        returnReduce(particles_.size(), sumOp<label>())
      + solids_.boundaries().nLeftTotal() - nLeft0_;
    if
    (
        nParticles0_ > 0
     && (
            n > runawayCountFactor*nParticles0_
         || n*runawayCountFactor < nParticles0_
        )
    )
    {
        FatalErrorInFunction
            << "Runaway particle count in the time step to "
            << runTime.timeName() << ": " << n << " particles, "
            << nParticles0_ << " at the start (reseeding added "
            << returnReduce(particles_.nAdded(), sumOp<label>())
            << " and removed "
            << returnReduce(particles_.nRemoved(), sumOp<label>())
            << " in this step)" << nl << restart.c_str()
            << exit(FatalError);
    }
}


void Foam::picinSolver::reportProgress() const
{
    using clock = std::chrono::steady_clock;
    const clock::time_point now = clock::now();
    const Time& runTime = mesh_.time();
    const bool last =
        runTime.value() > runTime.endTime().value() - 0.5*runTime.deltaTValue();
    if
    (
        !last
     && std::chrono::duration<double>(now - progressTick_).count()
      < progressInterval
    )
    {
        return;
    }
    progressTick_ = now;

    const scalar wall = std::chrono::duration<double>(now - runStart_).count();
    const scalar t = runTime.value();
    const scalar tEnd = runTime.endTime().value();
    const scalar done = t - runStartTime_;
    const scalar eta =
        done > 0 ? wall*max(tEnd - t, scalar(0))/done : scalar(0);
    Info<< "Progress: t = " << t << " of " << tEnd << " s ("
        << label(100*(t - runStartTime_)/max(tEnd - runStartTime_, SMALL))
        << "%), wall " << label(wall + 0.5) << " s, ETA "
        << label(eta + 0.5) << " s, "
        << returnReduce(particles_.size(), sumOp<label>()) << " particles";
    if (volume0_ > 0)
    {
        Info<< ", level-set volume " << 100*(volumeNow_/volume0_ - 1) << "%";
    }
    Info<< endl;
}


void Foam::picinSolver::write()
{
    if (!mesh_.time().writeTime())
    {
        return;
    }
    lastWritten_ = mesh_.time().timeName();

    currentSurface().writeAlpha(alpha_);
    updateU();

    if (writeParticleFraction_)
    {
        // The unclipped particle volume fraction, to inspect the particle
        // density (1 where the particles are at their seeded spacing; in
        // cut cells relative to their fluid part)
        volScalarField pf
        (
            IOobject
            (
                "particleFraction",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh_,
            dimensionedScalar(dimless, Zero),
            zeroGradientFvPatchScalarField::typeName
        );
        const scalarField& a = surface_.alpha();
        scalarField& pfi = pf.primitiveFieldRef();
        forAll(pfi, celli)
        {
            pfi[celli] = a[grid_.cellIndex(celli)];
        }
        pf.correctBoundaryConditions();
        pf.write();
    }

    if (solids_.any())
    {
        writeFluidFraction();
    }

    updatePrgh();

    particles_.write();
    writeRestartState();

    if (bodies_.valid())
    {
        bodies_->write();
    }
}


void Foam::picinSolver::writeFluidFraction() const
{
    // The cells' fluid volume fraction: 0 inside solids, 1 in the open,
    // for ParaView (a contour at 0.5 draws the solids)
    volScalarField f
    (
        IOobject
        (
            "fluidFraction",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh_,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    scalarField& fi = f.primitiveFieldRef();
    forAll(fi, celli)
    {
        fi[celli] = solids_.cellFraction()[grid_.cellIndex(celli)];
    }
    f.correctBoundaryConditions();
    f.write();
}


void Foam::picinSolver::writeCost(Ostream& os) const
{
    if (!cost_.nSteps()) return;

    cost_.write(os, timeControl_.nShortened());
    if (nu_ > 0)
    {
        os  << "    viscous term: " << viscous_.nExplicit()
            << " explicit steps, " << viscous_.nImplicit()
            << " implicit solves (viscousScheme "
            << viscousDiffusion::schemeNames[viscous_.schemeType()] << ")"
            << nl;
    }
    const boundaryConditions& bcs = solids_.boundaries();
    if (bcs.anyOpen())
    {
        os  << "Particle balance: " << nParticles0_ << " at the start = "
            << particles_.size() << " inside + "
            << bcs.nLeftTotal() - nLeft0_ << " left; since the first"
            << " start (";
        forAll(mesh_.boundaryMesh(), patchi)
        {
            if (bcs.kind(patchi) == boundaryConditions::OPEN)
            {
                os  << " " << mesh_.boundaryMesh()[patchi].name() << " "
                    << bcs.nLeftTotal(patchi);
            }
        }
        os  << " ) " << leftVolume() << " m^3 of water left" << nl;
    }
}


// ************************************************************************* //
