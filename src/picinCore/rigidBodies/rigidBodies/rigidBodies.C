/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "rigidBodies.H"
#include "picinSolver.H"
#include "scalarMatrices.H"
#include "zeroGradientFvPatchFields.H"
#include "uniformState.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(rigidBodies, 0);

    //- A body travels at most this share of a cell per step: the cut cells
    //  of a step are those of its start
    static const scalar maxBodyTravel = 0.5;

    //- Overlap, as a share of the body's volume, above the round-off of
    //  the exact fractions (1e-9 of a cell per cell)
    static const scalar overlapTolerance = 1e-6;

    //- Halvings of a step's motion that find a contact: at most half a
    //  cell of motion per step, so 2^-30 of it is 1e-9 of a cell
    static const label contactBisections = 30;

    //- Overlap, as a share of the body's volume, that is a contact: a
    //  body of 5 cells penetrating by 1e-9 of its height (the bisection
    //  reaches 1e-9 of a cell; exact fractions of a body just touching
    //  give no overlap at all)
    static const scalar contactTolerance = 1e-9;

    //- Drag times the step, as a share of the body's mass (inertia for
    //  pitch), beyond which the viscous force takes the body's velocity
    //  implicitly. Below, the force is that of the step's start, the
    //  liquid's own (a light box in a liquid of nu = 0.001 m^2/s, dt
    //  drag/M = 0.08, balances its momentum with the liquid's to 0.002;
    //  with the velocity implicit a slightly other path met a glitch of
    //  the bed's force in the last short steps, 0.33); above it the
    //  explicit force overshoots (nu = 1 m^2/s, dt drag/M = 80: the box
    //  swung to 4.9 m/s)
    static const scalar stiffDrag = 0.5;

    //- Slots per body of J, Fc and the free directions: translation along
    //  x, y, z, then rotation about x, y, z
    static const label nSlot = 6;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rigidBodies::checkOverlap
(
    const rigidBody& b,
    const dictionary& bd
) const
{
    const solidGeometry& solids = picin_.solids();
    const scalar fixedOverlap = solids.overlapVolume(b.shape(), false);
    const scalar overlap = solids.overlapVolume(b.shape());
    const scalar tol = overlapTolerance*b.volume();
    if (overlap > tol)
    {
        FatalIOErrorInFunction(bd)
            << "body " << b.name() << " (bounds "
            << b.shape().bounds().min() << " "
            << b.shape().bounds().max() << ") ";
        if (fixedOverlap >= GREAT)
        {
            FatalIOError << "reaches beyond the mesh (overlaps a wall)";
        }
        else if (fixedOverlap > tol)
        {
            FatalIOError
                << "overlaps a wall of the mesh or a solid of"
                << " constant/solids by " << fixedOverlap << " m^3";
        }
        else
        {
            FatalIOError
                << "overlaps another body by " << overlap << " m^3";
        }
        FatalIOError
            << nl << "    Move its shape clear of them"
            << exit(FatalIOError);
    }
}


void Foam::rigidBodies::removeParticlesInside(const IOobject& io)
{
    solidGeometry& solids = picin_.solids();

    label nRemoved = 0;
    forAll(bodies_, bi)
    {
        nRemoved += solids.removeInside(picin_.particles(), &bodies_[bi].shape());
    }
    // The cells the bodies cut, freshly seeded (a restart keeps its
    // particles as they were written)
    const label nThinned =
        picin_.seeded() ? solids.thinCutCells(picin_.particles()) : 0;
    if (nRemoved || nThinned) picin_.particlesMoved();
    Info<< "Bodies: " << bodies_.size() << " in " << io.objectPath()
        << "; removed " << returnReduce(nRemoved, sumOp<label>())
        << " particles inside them and "
        << returnReduce(nThinned, sumOp<label>())
        << " more from the cells they cut" << endl;
}


void Foam::rigidBodies::setCoupling()
{
    const Time& runTime = picin_.mesh().time();

    // The free directions of the coupled solve
    DynamicList<label> dofs;
    forAll(bodies_, bi)
    {
        for (direction d = 0; d < 3; ++d)
        {
            if (bodies_[bi].free(d)) dofs.append(nSlot*bi + d);
        }
        for (direction a = 0; a < 3; ++a)
        {
            if (bodies_[bi].rotationFree(a)) dofs.append(nSlot*bi + 3 + a);
        }
    }
    dofs_.transfer(dofs);

    const fvMesh& mesh = picin_.mesh();
    forAll(dofs_, k)
    {
        Y_.append
        (
            new volScalarField
            (
                IOobject
                (
                    "pBody" + Foam::name(k),
                    runTime.timeName(),
                    mesh,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE,
                    false
                ),
                mesh,
                dimensionedScalar(dimless, Zero),
                zeroGradientFvPatchScalarField::typeName
            )
        );
    }

    Jcell_.setSize(nSlot*bodies_.size());
    Jvalue_.setSize(nSlot*bodies_.size());
    Fc_.setSize(nSlot*bodies_.size(), 0);
}


void Foam::rigidBodies::read(const IOobject& io)
{
    const IOdictionary dict(io);
    const uniformGrid& grid = picin_.grid();
    solidGeometry& solids = picin_.solids();

    // The state of a restart
    const uniformState state("bodies", picin_.mesh().time());

    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "entry " << e.keyword() << ": each body is a dictionary,"
                << " e.g. " << e.keyword() << " { shape { type box; min"
                << " (...); max (...); } density 500; }"
                << exit(FatalIOError);
        }
        const dictionaryReader bd(e.dict());
        bodies_.append(new rigidBody(e.keyword(), bd, grid, picin_.g()));
        bd.warn();
        rigidBody& b = bodies_.last();
        if (state.found()) b.readState(state);
        b.place();

        // Against the walls, the fixed solids and the bodies before it
        solids.update();
        checkOverlap(b, bd);
        solids.attach(b.shape());
    }
    solids.trackOwners();
    solids.update();

    removeParticlesInside(io);
    setCoupling();

    forAll(bodies_, bi)
    {
        bodies_[bi].openFile(picin_.mesh());
    }
}


template<class Visit>
void Foam::rigidBodies::forEachBodyFace
(
    const label bi,
    const direction d,
    const Visit& visit
) const
{
    const uniformGrid& grid = picin_.grid();
    const solidGeometry& solids = picin_.solids();
    const solidShape& shape = bodies_[bi].shape();
    labelVector lo, hi;
    if (!solids.cellRange(shape.bounds(), lo, hi)) return;

    // One cell beyond: the faces the body closes lie on or in its bounds,
    // the cells they serve on either side
    const labelVector& n = grid.n();
    for (direction e = 0; e < 3; ++e)
    {
        if (!grid.solved(e)) continue;
        lo[e] = max(lo[e] - 1, label(0));
        hi[e] = min(hi[e] + 1, n[e] - 1);
    }
    hi[d] += 1;

    const label id = solids.index(shape);
    const labelList& owner = solids.faceOwner(d);
    labelVector c;
    for (c.z() = lo.z(); c.z() <= hi.z(); ++c.z())
    {
        for (c.y() = lo.y(); c.y() <= hi.y(); ++c.y())
        {
            for (c.x() = lo.x(); c.x() <= hi.x(); ++c.x())
            {
                const label fi = grid.faceIndex(d, c);
                if (owner[fi] == id) visit(c, fi);
            }
        }
    }
}


void Foam::rigidBodies::buildJ
(
    const label bi,
    const label slot,
    const List<bool>& liquid,
    const scalar rho
)
{
    const label j = nSlot*bi + slot;
    DynamicList<label>& cells = Jcell_[j];
    DynamicList<scalar>& vals = Jvalue_[j];
    cells.clear();
    vals.clear();
    Fc_[j] = 0;

    const uniformGrid& grid = picin_.grid();
    const solidGeometry& solids = picin_.solids();
    const rigidBody& b = bodies_[bi];
    const labelVector& n = grid.n();

    // Translation along slot: the faces normal to it, velocity 1.
    // Rotation about axis slot - 3: the faces of every solved direction,
    // the rotation's velocity at the face centre
    const bool turn = slot >= 3;
    const direction axis = turn ? slot - 3 : slot;
    const point c0(b.centre());
    const scalarField& fluid = solids.cellFraction();

    for (direction d = 0; d < 3; ++d)
    {
        if (!grid.solved(d) || (!turn && d != axis)) continue;

        const scalarField& A = solids.open(d);
        const scalar rh = grid.rSpacing()[d];
        const scalar h = grid.spacing()[d];
        const scalar area = grid.cellVolume()*rh;
        const scalar gd = picin_.g()[d];

        // The cell on one side of the face: its J and sub-cell force
        // (times the lever for rotation)
        const auto add = [&]
        (
            const labelVector& c,
            const scalar closed,
            const scalar sign,
            const scalar lever
        )
        {
            if (c[d] < 0 || c[d] >= n[d]) return;
            const label ci = grid.index(c);
            if (grid.cellLabel(ci) < 0 || !liquid[ci]) return;
            cells.append(ci);
            vals.append(sign*rh*closed*lever);
            // The body surface in the cell, from its solid share over the
            // face's closed share: hydrostatic difference to the centre
            const scalar depth =
                min(max((1 - fluid[ci])/closed, scalar(0)), scalar(1));
            Fc_[j] += area*closed*rho*gd*(0.5 - depth)*h*lever;
        };

        forEachBodyFace(bi, d, [&](const labelVector& c, const label fi)
        {
            const scalar closed = 1 - A[fi];
            if (closed <= 0) return;
            const scalar lever =
                turn
              ? rotationLever(axis, d, solids.faceBox(d, c).centre() - c0)
              : 1;
            if (lever == 0) return;
            labelVector below(c);
            below[d] -= 1;
            add(below, closed, 1, lever);   // the body above the face
            add(c, closed, -1, lever);      // the body below it
        });
    }
}


Foam::scalar Foam::rigidBodies::rotationLever
(
    const direction a,
    const direction d,
    const vector& r
)
{
    // Component d of e_a ^ r
    vector ea(Zero);
    ea[a] = 1;
    return (ea ^ r)[d];
}


Foam::scalar Foam::rigidBodies::viscousFlux
(
    const direction d,
    const labelVector& c,
    scalar& coeff
) const
{
    const uniformGrid& grid = picin_.grid();
    const scalarField& A = picin_.solids().open(d);
    const List<bool>& valid = picin_.U().valid(d);
    const scalarField& W = particleWeight_[d];
    const scalarField& u0 = picin_.uOld()[d];
    const labelVector nf(grid.nFaces(d));
    const vector& rh = grid.rSpacing();
    const scalar ub = u0[grid.faceIndex(d, c)];
    scalar sum = 0;
    coeff = 0;
    for (direction e = 0; e < 3; ++e)
    {
        if (!grid.solved(e)) continue;
        for (const label side : {-1, 1})
        {
            labelVector cn(c);
            cn[e] += side;
            if (cn[e] < 0 || cn[e] >= nf[e]) continue;
            const label fn = grid.faceIndex(d, cn);
            if (A[fn] > 0 && valid[fn])
            {
                sum += W[fn]*(u0[fn] - ub)*sqr(rh[e]);
                coeff += W[fn]*sqr(rh[e]);
            }
        }
    }
    return sum;
}


void Foam::rigidBodies::viscousForce
(
    const label bi,
    const scalar rho,
    vector& drag,
    vector& dragMoment
)
{
    rigidBody& b = bodies_[bi];
    const scalar nu = picin_.nu();
    const uniformGrid& grid = picin_.grid();
    const solidGeometry& solids = picin_.solids();
    // The liquid mass per unit particle weight: the particle mass
    const scalar mp = rho*picin_.particles().particleVolume();

    vector F(Zero);
    vector M(Zero);
    drag = Zero;
    dragMoment = Zero;
    for (direction d = 0; d < 3 && nu > 0; ++d)
    {
        if (!grid.solved(d)) continue;
        const scalarField& A = solids.open(d);
        const List<bool>& valid = picin_.U().valid(d);
        forEachBodyFace(bi, d, [&](const labelVector& c, const label fi)
        {
            if (A[fi] > 0 || !valid[fi]) return;
            scalar coeff;
            const scalar f = mp*nu*viscousFlux(d, c, coeff);
            coeff *= mp*nu;
            F[d] += f;
            drag[d] += coeff;
            if (!b.rotates()) return;
            const vector r(solids.faceBox(d, c).centre() - b.centre());
            for (direction a = 0; a < 3; ++a)
            {
                if (!b.rotationFree(a)) continue;
                const scalar lever = rotationLever(a, d, r);
                M[a] += f*lever;
                dragMoment[a] += coeff*sqr(lever);
            }
        });
    }
    b.setViscousForce(b.constrain(F), M);
}


void Foam::rigidBodies::contact
(
    const label bi,
    const vector& X0,
    const scalar angle0,
    const tensor& Q0
)
{
    const solidGeometry& solids = picin_.solids();
    rigidBody& b = bodies_[bi];
    const scalar tol = contactTolerance*b.volume();
    const auto overlap = [&]()
    {
        return solids.overlapVolume(b.shape(), false);
    };
    if (overlap() <= tol)
    {
        return;
    }

    // The step's motion, one direction at a time from its start, the
    // rotation (all axes at once) last. A motion
    // that adds less than the tolerance to the overlap is taken whole: a
    // body sliding along a flat bed keeps its overlap but for the cells
    // whose sliver of it the fractions snap to zero (0.7% of it for the
    // block of applications/test/bodies). One that adds more is stopped
    // where the overlap reaches the tolerance: the body goes no deeper
    // than that, step after step
    const vector X1(b.displacement());
    const scalar angle1 = b.angle();
    const tensor Q1(b.orientation());
    vector X(X0);
    scalar turned = 0;   // the share of the rotation taken
    const auto at = [&](const direction k, const scalar s)
    {
        vector Xs(X);
        scalar ts = turned;
        if (k == 3) ts = s;
        else Xs[k] = X0[k] + s*(X1[k] - X0[k]);
        b.placeBetween(Xs, angle0, Q0, ts, angle1, Q1);
    };
    for (direction k = 0; k < 4; ++k)
    {
        if (k == 3 ? !b.rotates() : !b.free(k)) continue;
        at(k, 0);
        const scalar base = max(overlap(), tol) + tol;
        at(k, 1);
        scalar lo = 1;
        if (overlap() > base)
        {
            // The largest share of the motion within the tolerance
            lo = 0;
            scalar hi = 1;
            for (label i = 0; i < contactBisections; ++i)
            {
                const scalar mid = 0.5*(lo + hi);
                at(k, mid);
                if (overlap() > tol) hi = mid;
                else lo = mid;
            }
            if (k == 3) b.stopRotation();
            else b.stop(k);
        }
        if (k == 3) turned = lo;
        else X[k] = X0[k] + lo*(X1[k] - X0[k]);
    }
    b.placeBetween(X, angle0, Q0, turned, angle1, Q1);
}


Foam::scalar Foam::rigidBodies::dotJ(const label j, const scalarField& f) const
{
    const uniformGrid& grid = picin_.grid();
    scalar s = 0;
    forAll(Jcell_[j], i)
    {
        s += Jvalue_[j][i]*f[grid.cellLabel(Jcell_[j][i])];
    }
    return s;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidBodies::rigidBodies(picinSolver& picin, const IOobject& io)
:
    picinModel(),
    picin_(picin),
    name_("bodies")
{
    read(io);
    attach(picin);
}


Foam::autoPtr<Foam::rigidBodies> Foam::rigidBodies::New(picinSolver& picin)
{
    const fvMesh& mesh = picin.mesh();
    IOobject io
    (
        "bodies",
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return nullptr;
    }
    return autoPtr<rigidBodies>(new rigidBodies(picin, io));
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::rigidBodies::~rigidBodies()
{
    if (solver())
    {
        forAll(bodies_, bi)
        {
            solver()->solids().detach(bodies_[bi].shape());
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::rigidBody* Foam::rigidBodies::find(const word& name)
{
    forAll(bodies_, bi)
    {
        if (bodies_[bi].name() == name) return &bodies_[bi];
    }
    return nullptr;
}


Foam::wordList Foam::rigidBodies::names() const
{
    wordList n(bodies_.size());
    forAll(bodies_, bi) n[bi] = bodies_[bi].name();
    return n;
}


void Foam::rigidBodies::limitDeltaT(const picinSolver& solver, scalar& dt) const
{
    const scalar h = cmptMin(solver.grid().spacing());
    const label e = solver.grid().emptyDir();
    forAll(bodies_, bi)
    {
        // The fastest point: translation and the rotation at the corner
        // of the bounds farthest from the centre of mass
        const rigidBody& b = bodies_[bi];
        scalar u = mag(b.velocity());
        if (b.rotates())
        {
            const boundBox bb(b.shape().bounds());
            vector rHi(bb.max() - b.centre()), rLo(bb.min() - b.centre());
            if (e >= 0)
            {
                rHi[e] = 0;
                rLo[e] = 0;
            }
            u += mag(b.angularVelocity())*max(mag(rHi), mag(rLo));
        }
        if (u > SMALL) dt = min(dt, maxBodyTravel*h/u);
    }
}


void Foam::rigidBodies::updateSolids(picinSolver&)
{
    solidGeometry& solids = picin_.solids();
    forAll(bodies_, bi)
    {
        rigidBody& b = bodies_[bi];
        b.place();
        solids.setVelocity
        (
            b.shape(),
            b.velocity(),
            b.angularVelocity(),
            b.centre()
        );
    }
}


void Foam::rigidBodies::endStep(picinSolver&)
{
    const Time& runTime = picin_.mesh().time();
    const scalar mp = picin_.rho()*picin_.particles().particleVolume();
    forAll(bodies_, bi)
    {
        rigidBody& b = bodies_[bi];

        // The momentum the body gave the particles it pushed out
        // (solidGeometry::keepOut) is taken from the body, so that the
        // push conserves momentum (./Alltest bodies, momentum balance)
        vector dU, dMoment;
        picin_.solids().pushed(b.shape(), dU, dMoment);
        const vector P(mp*dU);
        const vector M(mp*(dMoment - (b.centre() ^ dU)));
        b.kick(-P/b.mass(), -M, runTime.deltaTValue());

        const vector X0(b.displacement());
        const scalar angle0 = b.angle();
        const tensor Q0(b.orientation());
        b.advance(runTime.deltaTValue(), picin_.grid());
        contact(bi, X0, angle0, Q0);
        b.writeLine(runTime.value());
        Info<< "Body " << b.name() << ": centre " << b.centre()
            << " velocity " << b.velocity() << " fluid force "
            << b.fluidForce() << endl;
    }
}


void Foam::rigidBodies::hold
(
    const label bi,
    const scalarSquareMatrix& LU,
    const labelList& pivot,
    vector& Vstar,
    volScalarField& p,
    const scalar rho,
    const scalar dt
)
{
    rigidBody& b = bodies_[bi];
    const vector& n = b.holdDirection();
    const scalar vol = picin_.grid().cellVolume();

    // r: the hold's direction over the free directions; Vn: the body's
    // velocity along it without the hold
    List<scalar> r(dofs_.size(), Zero);
    scalar Vn = 0;
    forAll(dofs_, k)
    {
        const label j = dofs_[k];
        if (j/nSlot != bi || j % nSlot >= 3) continue;
        const direction d = j % nSlot;
        r[k] = n[d];
        Vn += n[d]*(Vstar[d] + dt*dofForce(j, p)/b.mass());
    }

    // A force R r moves the free directions by dt/(rho Vol) S^-1 r R (S
    // the Woodbury matrix: the mass with the added mass, over rho Vol) and
    // the pressure by -(R/Vol) Y S^-1 r. The R that stops the body along
    // n, capped at the limit
    List<scalar> Sr(r);
    LUBacksubstitute(LU, pivot, Sr);
    scalar rSr = 0;
    forAll(r, k) rSr += r[k]*Sr[k];
    if (rSr <= 0)
    {
        // No free direction along the hold: the constraints hold the body
        b.setHoldingForce(Zero);
        return;
    }
    const scalar limit = b.holdLimit();
    const scalar R = max(-limit, min(limit, -Vn*rho*vol/(dt*rSr)));

    scalarField& pi = p.primitiveFieldRef();
    forAll(dofs_, k)
    {
        if (Sr[k] != 0) pi -= (R/vol*Sr[k])*Y_[k].primitiveField();
    }
    Vstar += b.constrain(dt*R/b.mass()*n);
    b.setHoldingForce(R*n);
}


Foam::scalar Foam::rigidBodies::dofMass(const label j, const label l) const
{
    if (j/nSlot != l/nSlot) return 0;
    const rigidBody& b = bodies_[j/nSlot];
    const label sj = j % nSlot, sl = l % nSlot;
    if (sj < 3 || sl < 3)
    {
        return sj == sl ? b.mass() : 0;
    }
    return b.inertia()(sj - 3, sl - 3);
}


Foam::scalar Foam::rigidBodies::dofForce
(
    const label j,
    const volScalarField& p
) const
{
    return picin_.grid().cellVolume()*dotJ(j, p.primitiveField()) + Fc_[j];
}


void Foam::rigidBodies::predictBody
(
    const label bi,
    const scalar rho,
    const scalar dt,
    vector& Vstar,
    vector& omegaStar
)
{
    rigidBody& b = bodies_[bi];
    const vector Fext(b.updateExternalForce(picin_.g(), dt));

    // The viscous force of the step's start; where its drag would change
    // the body's velocity by more than stiffDrag of itself in a step, with
    // the body's own velocity implicit in it
    vector drag, dragMoment;
    viscousForce(bi, rho, drag, dragMoment);
    const vector Fa(b.mass()*picin_.g() + Fext + b.viscousForce());
    vector dV(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        const scalar stiff = dt*drag[d] > stiffDrag*b.mass() ? drag[d] : 0;
        dV[d] = dt*Fa[d]/(b.mass() + dt*stiff);
        drag[d] = stiff;
    }
    dV = b.constrain(dV);
    Vstar = b.constrain(b.velocity() + dV);

    // The rotation: the external and viscous moments and the gyroscopic
    // one, -omega ^ (I omega), explicit (zero in 2D)
    vector dOmega(Zero);
    if (b.rotates())
    {
        const tensor I(b.inertia());
        const vector& w = b.angularVelocity();
        for (direction a = 0; a < 3; ++a)
        {
            if (dt*dragMoment[a] <= stiffDrag*I(a, a)) dragMoment[a] = 0;
        }
        const vector Ma
        (
            b.externalMoment() + b.viscousMoment() - (w ^ (I & w))
        );
        dOmega = b.angularResponse(dt*Ma, dt*dragMoment);
    }
    omegaStar = b.constrainRotation(b.angularVelocity() + dOmega);
    b.setViscousForce
    (
        b.viscousForce() - b.constrain(cmptMultiply(drag, dV)),
        b.viscousMoment() - cmptMultiply(dragMoment, dOmega)
    );
}


void Foam::rigidBodies::predict
(
    const List<bool>& liquid,
    const scalar rho,
    const scalar dt,
    List<vector>& Vstar,
    List<vector>& omegaStar
)
{
    solidGeometry& solids = picin_.solids();
    const uniformGrid& grid = picin_.grid();
    forAll(bodies_, bi)
    {
        rigidBody& b = bodies_[bi];
        predictBody(bi, rho, dt, Vstar[bi], omegaStar[bi]);
        solids.resetVelocity(b.shape(), Vstar[bi], omegaStar[bi], b.centre());
        for (direction d = 0; d < 3; ++d)
        {
            if (grid.solved(d)) buildJ(bi, d, liquid, rho);
            if (b.rotationFree(d)) buildJ(bi, 3 + d, liquid, rho);
        }
    }
}


void Foam::rigidBodies::solveRest
(
    pressureProjection& projection,
    faceVelocity& U,
    const freeSurface& surface,
    volScalarField& p,
    const scalarSquareMatrix& M,
    const scalar rho,
    const scalar dt
)
{
    const uniformGrid& grid = picin_.grid();
    fvScalarMatrix pEqn(p, p.dimensions()/dimArea);
    scalarField& source = pEqn.source();
    projection.liquidSource(U, surface, rho, dt, source);

    // M^-1 Fc over the free directions
    List<scalar> MinvFc(dofs_.size());
    forAll(dofs_, k) MinvFc[k] = Fc_[dofs_[k]];
    if (dofs_.size())
    {
        scalarSquareMatrix LU(M);
        LUsolve(LU, MinvFc);
    }
    forAll(dofs_, k)
    {
        const label j = dofs_[k];
        const scalar s = rho*MinvFc[k];
        forAll(Jcell_[j], i)
        {
            source[grid.cellLabel(Jcell_[j][i])] -= s*Jvalue_[j][i];
        }
    }
    projection.assemble(pEqn, U, surface);
    projection.solveMatrix(pEqn, p, "p");
}


void Foam::rigidBodies::solveResponses
(
    pressureProjection& projection,
    faceVelocity& U,
    const freeSurface& surface
)
{
    const uniformGrid& grid = picin_.grid();
    forAll(dofs_, k)
    {
        const label j = dofs_[k];
        volScalarField& Y = Y_[k];
        if (Jcell_[j].empty())
        {
            Y.primitiveFieldRef() = 0;
            continue;
        }
        fvScalarMatrix yEqn(Y, Y.dimensions()/dimArea);
        scalarField& source = yEqn.source();
        source = 0;
        forAll(Jcell_[j], i)
        {
            source[grid.cellLabel(Jcell_[j][i])] += Jvalue_[j][i];
        }
        projection.assemble(yEqn, U, surface);
        projection.solveMatrix(yEqn, Y, "p");
    }
}


void Foam::rigidBodies::woodbury
(
    volScalarField& p,
    const scalarSquareMatrix& M,
    const scalar rho,
    scalarSquareMatrix& S,
    labelList& pivot
)
{
    const label nDof = dofs_.size();
    if (!nDof) return;
    const scalar vol = picin_.grid().cellVolume();
    List<scalar> w(nDof);
    forAll(dofs_, k)
    {
        const label j = dofs_[k];
        forAll(dofs_, l)
        {
            S(k, l) = M(k, l)/(rho*vol) + dotJ(j, Y_[l].primitiveField());
        }
        w[k] = dotJ(j, p.primitiveField());
    }
    LUDecompose(S, pivot);
    LUBacksubstitute(S, pivot, w);
    scalarField& pi = p.primitiveFieldRef();
    forAll(dofs_, l)
    {
        pi -= w[l]*Y_[l].primitiveField();
    }
}


void Foam::rigidBodies::correctBodies
(
    const volScalarField& p,
    const List<vector>& Vstar,
    const List<vector>& omegaStar,
    const scalar dt
)
{
    solidGeometry& solids = picin_.solids();
    const uniformGrid& grid = picin_.grid();
    forAll(bodies_, bi)
    {
        rigidBody& b = bodies_[bi];
        vector F(Zero), moment(Zero);
        for (direction d = 0; d < 3; ++d)
        {
            if (grid.solved(d)) F[d] = dofForce(nSlot*bi + d, p);
            if (b.rotationFree(d)) moment[d] = dofForce(nSlot*bi + 3 + d, p);
        }
        b.setFluidForce(F);
        b.setNewVelocity(b.constrain(Vstar[bi] + dt*F/b.mass()));
        b.setFluidMoment(moment);
        b.setNewAngularVelocity(omegaStar[bi] + b.angularResponse(dt*moment));
        solids.resetVelocity
        (
            b.shape(),
            b.newVelocity(),
            b.newAngularVelocity(),
            b.centre()
        );
    }
}


void Foam::rigidBodies::keepParticleWeights(const faceVelocity& U)
{
    if (picin_.nu() <= 0) return;
    for (direction d = 0; d < 3; ++d)
    {
        if (picin_.grid().solved(d))
        {
            particleWeight_[d] = U.weight(d);
        }
    }
}


void Foam::rigidBodies::project
(
    pressureProjection& projection,
    faceVelocity& U,
    const freeSurface& surface,
    volScalarField& p,
    const scalar rho,
    const scalar dt
)
{
    // The bodies' velocities after gravity and the external forces and
    // moments, on the faces they close; their J and Fc
    List<vector> Vstar(bodies_.size());
    List<vector> omegaStar(bodies_.size());
    predict(surface.liquid(), rho, dt, Vstar, omegaStar);

    // L p0 = -(rho/dt) div(u*, V*) - rho J M^-1 Fc; L Y_k = J_k
    // The mass matrix of the free directions: block diagonal per body,
    // the mass and the inertia's free block
    scalarSquareMatrix M(dofs_.size(), Zero);
    forAll(dofs_, k)
    {
        forAll(dofs_, l) M(k, l) = dofMass(dofs_[k], dofs_[l]);
    }
    solveRest(projection, U, surface, p, M, rho, dt);
    solveResponses(projection, U, surface);

    // Woodbury: (M/(rho Vol) + J^T Y) w = J^T p0, p = p0 - Y w
    scalarSquareMatrix S(dofs_.size(), Zero);
    labelList pivot(dofs_.size());
    woodbury(p, M, rho, S, pivot);

    // The holds (static friction) with the step's own pressure
    forAll(bodies_, bi)
    {
        if (bodies_[bi].holding())
        {
            hold(bi, S, pivot, Vstar[bi], p, rho, dt);
        }
    }
    p.correctBoundaryConditions();

    // The fluid force and the new velocities
    correctBodies(p, Vstar, omegaStar, dt);

    projection.correctFaces(U, surface, p, dt/rho);
}


void Foam::rigidBodies::write() const
{
    uniformState state("bodies", picin_.mesh().time(), false);
    forAll(bodies_, bi)
    {
        bodies_[bi].writeState(state);
    }
    state.regIOobject::write();
}


// ************************************************************************* //
