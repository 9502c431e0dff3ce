/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "rigidBody.H"
#include "OFstream.H"
#include "unitConversion.H"
#include "triSurfaceShape.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// 256 boxes a side: the centroid of a unit box offset by a third of a box
// from the lattice comes out within 1e-6 of its size
const Foam::label Foam::rigidBody::massLattice = 256;

// 64^3 boxes: the volume of a box body is exact, its centroid off by the
// cut boxes' share (below 1e-4 of the size for the 64 boxes along it)
const Foam::label Foam::rigidBody::massLattice3D = 64;

// An orientation typed with 7 significant digits is orthonormal to a few
// 1e-7: accepted; a rotation tensor mistyped, or a scaled one, is off by
// far more than this
const Foam::scalar Foam::rigidBody::rotationTolerance = 1e-6;

namespace Foam
{

//- A body whose wall contact is closer than this share of a cell is at
//  the wall
static const scalar contactFraction = 1e-9;

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rigidBody::integrateShape
(
    const uniformGrid& grid,
    scalar& volume,
    point& centroid,
    symmTensor& inertia
) const
{
    // Lattice boxes over the bounds along the solved directions, one box
    // of the mesh's thickness along the empty one (2D)
    // The shape's bounds within the grid's box (a polygon's reach along
    // its axis is unbounded)
    boundBox bb(shape_->bounds());
    const point gLo(grid.origin());
    const point gHi
    (
        gLo + cmptMultiply(vector(grid.globalN()), grid.spacing())
    );
    bb.min() = max(bb.min(), gLo);
    bb.max() = min(bb.max(), gHi);
    const label e = grid.emptyDir();
    const label nBox = e < 0 ? massLattice3D : massLattice;
    labelVector n(1, 1, 1);
    point lo0(bb.min());
    vector h(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        if (grid.solved(d))
        {
            n[d] = nBox;
            h[d] = (bb.max()[d] - bb.min()[d])/nBox;
        }
        else
        {
            lo0[d] = grid.origin()[d];
            h[d] = grid.spacing()[d];
        }
    }
    // The box's own second moments per volume (2D: in the plane only)
    vector hs(h);
    if (e >= 0) hs[e] = 0;
    const symmTensor own
    (
        sqr(hs.x())/12, 0, 0, sqr(hs.y())/12, 0, sqr(hs.z())/12
    );

    scalar V = 0;
    vector first(Zero);
    symmTensor second(Zero);
    for (label k = 0; k < n.z(); ++k)
    {
        for (label j = 0; j < n.y(); ++j)
        {
            for (label i = 0; i < n.x(); ++i)
            {
                const point lo(lo0 + cmptMultiply(vector(i, j, k), h));
                const scalar f = shape_->solidFraction(boundBox(lo, lo + h));
                if (f <= 0) continue;
                const scalar dV = f*h.x()*h.y()*h.z();
                point c(lo + 0.5*h);
                V += dV;
                first += dV*c;
                if (e >= 0) c[e] = 0;
                second += dV*(sqr(c) + own);
            }
        }
    }

    volume = V;
    centroid = V > 0 ? first/V : bb.centre();
    point c2(centroid);
    if (e >= 0)
    {
        centroid[e] = bb.centre()[e];
        c2[e] = 0;
    }
    // Parallel axes: about the centroid, per unit density; the inertia of
    // the second moments S is tr(S) I - S
    const symmTensor S(second - V*sqr(c2));
    inertia = tr(S)*symmTensor::I - S;
    if (e >= 0)
    {
        // 2D: the slab turns about the empty axis only
        vector ne(Zero);
        ne[e] = 1;
        inertia = (ne & inertia & ne)*sqr(ne);
    }
}


void Foam::rigidBody::readDegreesOfFreedom
(
    const dictionaryReader& dict,
    const uniformGrid& grid,
    const vector& g
)
{
    setDirections(grid, g);
    const bool is3D = grid.nDim() == 3;
    const label e = grid.emptyDir();

    free_ = false;
    rotFree_ = false;
    const wordList dofs
    (
        dict.getOrDefault<wordList>
        (
            "degreesOfFreedom",
            is3D
          ? wordList({"surge", "sway", "heave"})
          : wordList({"surge", "heave"})
        )
    );
    for (const word& w : dofs)
    {
        if (w == "surge") free_[surgeDir_] = true;
        else if (w == "sway" && is3D) free_[swayDir_] = true;
        else if (w == "heave") free_[heaveDir_] = true;
        else if (w == "pitch") rotFree_[is3D ? swayDir_ : e] = true;
        else if (w == "roll" && is3D) rotFree_[surgeDir_] = true;
        else if (w == "yaw" && is3D) rotFree_[heaveDir_] = true;
        else
        {
            FatalIOErrorInFunction(dict)
                << "body " << name_ << ", degreesOfFreedom: unknown degree"
                << " of freedom " << w << nl << "    Valid in "
                << (is3D ? "3D" : "2D") << ": surge (along "
                << vector::componentNames[surgeDir_] << "), ";
            if (is3D)
            {
                FatalIOError
                    << "sway (along " << vector::componentNames[swayDir_]
                    << "), heave (along "
                    << vector::componentNames[heaveDir_] << "), roll, pitch"
                    << " and yaw (about them)";
            }
            else
            {
                FatalIOError
                    << "heave (along " << vector::componentNames[heaveDir_]
                    << "), pitch (bodies turn about the empty direction"
                    << " only in 2D)";
            }
            FatalIOError << exit(FatalIOError);
        }
    }
    if (!rotates() && dict.found("moment"))
    {
        FatalIOErrorInFunction(dict)
            << "body " << name_ << ": moment is given but "
            << (is3D ? "no rotation (roll, pitch, yaw) is" : "pitch is not")
            << " in degreesOfFreedom " << dofs << ": the moment would turn"
            << " nothing. Add " << (is3D ? "a rotation" : "pitch")
            << " to degreesOfFreedom or remove moment" << exit(FatalIOError);
    }
}


void Foam::rigidBody::setDirections(const uniformGrid& grid, const vector& g)
{
    // Heave is the solved direction nearest to gravity's; surge the first
    // other one, sway (3D) the last
    heaveDir_ = 0;
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid.solved(d)) continue;
        if (!grid.solved(heaveDir_) || mag(g[d]) > mag(g[heaveDir_]))
        {
            heaveDir_ = d;
        }
    }
    surgeDir_ = heaveDir_;
    swayDir_ = heaveDir_;
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid.solved(d) || d == heaveDir_) continue;
        if (surgeDir_ == heaveDir_) surgeDir_ = d;
        else swayDir_ = d;
    }

    // The pitch axis: 2D the section axes a ^ b, 3D surge ^ heave
    const label e = grid.emptyDir();
    vector u(Zero), w(Zero);
    if (e >= 0)
    {
        const label a = (e == 0 ? 1 : 0);
        const label b = (e == 2 ? 1 : 2);
        u[a] = 1;
        w[b] = 1;
    }
    else
    {
        u[surgeDir_] = 1;
        w[heaveDir_] = 1;
    }
    pitchAxis_ = u ^ w;
}


void Foam::rigidBody::readRotation
(
    const dictionaryReader& dict,
    const uniformGrid& grid
)
{
    const bool is3D = grid.nDim() == 3;
    const auto refuse = [&](const word& k, const char* instead)
    {
        if (dict.found(k))
        {
            FatalIOErrorInFunction(dict)
                << "body " << name_ << ": " << k << " is an entry of "
                << (is3D ? "2D" : "3D") << " bodies; " << instead
                << exit(FatalIOError);
        }
    };
    if (is3D)
    {
        refuse("angle", "in 3D give orientation, a rotation tensor");
        Q_ = dict.getOrDefault<tensor>("orientation", tensor::I);
        if (mag((Q_ & Q_.T()) - tensor::I) > rotationTolerance || det(Q_) <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "body " << name_ << ": orientation " << Q_ << " is not"
                << " a rotation (orthonormal, determinant 1, within "
                << rotationTolerance << ")"
                << exit(FatalIOError);
        }
        omega_ = dict.getOrDefault<vector>("angularVelocity", Zero);
        constantMoment_ = dict.getOrDefault<vector>("moment", Zero);
    }
    else
    {
        refuse("orientation", "in 2D give angle, the pitch in degrees");
        readPitch(dict, "moment", constantMoment_);
    }
    omega_ = constrainRotation(omega_);
    omegaNew_ = omega_;
}


void Foam::rigidBody::readPitch
(
    const dictionaryReader& d,
    const word& momentKey,
    vector& moment
)
{
    setPitchAngle(degToRad(d.getOrDefault<scalar>("angle", 0)));
    omega_ = d.getOrDefault<scalar>("angularVelocity", 0)*pitchAxis_;
    moment = d.getOrDefault<scalar>(momentKey, 0)*pitchAxis_;
}


void Foam::rigidBody::readShape
(
    const dictionaryReader& dict,
    const uniformGrid& grid
)
{
    if (!dict.isDict("shape"))
    {
        FatalIOErrorInFunction(dict)
            << "body " << name_ << ": no shape dictionary; give e.g."
            << " shape { type box; min (0.4 0 0.3); max (0.6 0.1 0.5); }"
            << exit(FatalIOError);
    }
    shape_ = solidShape::New(name_, dict.subDict("shape"), grid);
}


bool Foam::rigidBody::checkTurnable
(
    const dictionaryReader& dict,
    const uniformGrid& grid
) const
{
    const dictionaryReader& sd = dict.subDict("shape");
    const bool turns =
        rotates() || dict.found("angle") || dict.found("orientation");
    if (!turns || shape_->canRotate()) return false;
    if (sd.getOrDefault<word>("type", word::null) != "box")
    {
        FatalIOErrorInFunction(sd)
            << "body " << name_ << ": a " << shape_->type() << " cannot"
            << " turn" << (grid.nDim() == 3 ? " in 3D" : "") << "; give "
            << (grid.nDim() == 3 ? "a triSurface or a box" : "a polygon,"
                " a triSurface or a box") << exit(FatalIOError);
    }
    return true;
}


void Foam::rigidBody::turnableShape
(
    const dictionaryReader& dict,
    const uniformGrid& grid
)
{
    const dictionaryReader& sd = dict.subDict("shape");
    const point lo(sd.get<point>("min")), hi(sd.get<point>("max"));
    if (grid.nDim() == 2)
    {
        // A box that turns in 2D is the polygon of its corners
        const direction e = grid.emptyDir();
        const direction a = (e == 0 ? 1 : 0);
        const direction b = (e == 2 ? 1 : 2);
        List<point> pts(4, lo);
        pts[1][a] = hi[a];
        pts[2][a] = hi[a];
        pts[2][b] = hi[b];
        pts[3][b] = hi[b];
        dictionary pd;
        pd.add("type", "polygon");
        pd.add("points", pts);
        shape_ = solidShape::New(name_, pd, grid);
    }
    else
    {
        // In 3D the triSurface of its six faces, two triangles each
        pointField pts(8);
        for (label i = 0; i < 8; ++i)
        {
            pts[i] = point
            (
                (i & 1) ? hi.x() : lo.x(),
                (i & 2) ? hi.y() : lo.y(),
                (i & 4) ? hi.z() : lo.z()
            );
        }
        const label quads[6][4] =
        {
            {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
            {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}
        };
        List<labelledTri> tris(12);
        for (label f = 0; f < 6; ++f)
        {
            const label* q = quads[f];
            tris[2*f] = labelledTri(q[0], q[1], q[2], 0);
            tris[2*f + 1] = labelledTri(q[0], q[2], q[3], 0);
        }
        shape_.reset
        (
            new solidShapes::triSurfaceShape
            (
                name_, triSurface(tris, pts), sd, grid
            )
        );
    }
}


void Foam::rigidBody::readMass
(
    const dictionaryReader& dict,
    const uniformGrid& grid
)
{
    // The mass properties of the shape as given (before its orientation)
    const bool is3D = grid.nDim() == 3;
    symmTensor unitInertia(Zero);
    integrateShape(grid, volume_, centre0_, unitInertia);
    if (volume_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "body " << name_ << ": the shape has no "
            << (is3D ? "volume" : "area in the plane of the mesh")
            << exit(FatalIOError);
    }

    const bool hasDensity = dict.found("density");
    const bool hasMass = dict.found("mass");
    if (hasDensity == hasMass)
    {
        FatalIOErrorInFunction(dict)
            << "body " << name_ << ": give either density or mass (one of"
            << " them)" << exit(FatalIOError);
    }
    if (hasDensity)
    {
        const scalar rho = dict.get<scalar>("density");
        if (rho <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "body " << name_ << ": density " << rho << " must be"
                << " positive" << exit(FatalIOError);
        }
        mass_ = rho*volume_;
    }
    else
    {
        mass_ = dict.get<scalar>("mass");
        if (mass_ <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "body " << name_ << ": mass " << mass_ << " must be"
                << " positive" << exit(FatalIOError);
        }
    }

    // Uniform density unless the centre of mass or inertia are given
    inertia0_ = unitInertia*mass_/volume_;
    if (dict.found("centreOfMass"))
    {
        const point c(dict.get<point>("centreOfMass"));
        // Parallel axes from the centroid to the given centre
        vector d(c - centre0_);
        if (!is3D) d[grid.emptyDir()] = 0;
        const symmTensor shift(mass_*(magSqr(d)*symmTensor::I - sqr(d)));
        inertia0_ += is3D ? shift : (pitchAxis_ & shift & pitchAxis_)*sqr(pitchAxis_);
        centre0_ = c;
    }
    if (is3D)
    {
        inertia0_ = dict.getOrDefault<symmTensor>("momentOfInertia", inertia0_);
        // Positive definite (Sylvester: the leading minors positive)
        const symmTensor& J = inertia0_;
        if (J.xx() <= 0 || J.xx()*J.yy() - sqr(J.xy()) <= 0 || det(J) <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "body " << name_ << ": momentOfInertia " << J
                << " is not positive definite" << exit(FatalIOError);
        }
    }
    else
    {
        const scalar I = dict.getOrDefault<scalar>
        (
            "momentOfInertia", pitchAxis_ & inertia0_ & pitchAxis_
        );
        if (I <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "body " << name_ << ": momentOfInertia " << I
                << " must be positive" << exit(FatalIOError);
        }
        inertia0_ = I*sqr(pitchAxis_);
    }
}


void Foam::rigidBody::place()
{
    shape_->setPlacement(X_);
    // 2D the shape takes Q's angle about the empty direction
    if (shape_->canRotate()) shape_->setOrientation(Q_, centre0_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidBody::rigidBody
(
    const word& name,
    const dictionaryReader& dict,
    const uniformGrid& grid,
    const vector& g
)
:
    name_(name),
    is3D_(grid.nDim() == 3),
    mass_(0),
    volume_(0),
    centre0_(Zero),
    inertia0_(Zero),
    heaveDir_(1),
    surgeDir_(0),
    swayDir_(2),
    free_(false),
    rotFree_(false),
    pitchAxis_(Zero),
    X_(Zero),
    V_(dict.getOrDefault<vector>("velocity", Zero)),
    Vnew_(V_),
    Q_(tensor::I),
    angle_(0),
    omega_(Zero),
    omegaNew_(Zero),
    fluidMoment_(Zero),
    constantForce_(dict.getOrDefault<vector>("force", Zero)),
    constantMoment_(Zero),
    fluidForce_(Zero),
    viscousForce_(Zero),
    viscousMoment_(Zero),
    externalForce_(Zero),
    externalMoment_(Zero),
    holdDir_(Zero),
    holdLimit_(-1),
    holdForce_(Zero),
    kickForce_(Zero)
{
    readDegreesOfFreedom(dict, grid, g);
    readRotation(dict, grid);
    readShape(dict, grid);
    const bool boxTurns = checkTurnable(dict, grid);
    readMass(dict, grid);
    if (boxTurns) turnableShape(dict, grid);

    V_ = constrain(V_);
    Vnew_ = V_;
    place();

    Info<< "Body " << name_ << ": " << shape_->type() << ", mass " << mass_
        << " kg, volume " << volume_ << " m^3 (density "
        << mass_/volume_ << "), centre of mass " << centre0_
        << ", moment of inertia ";
    if (is3D_) Info<< inertia0_;
    else Info<< momentOfInertia();
    Info<< " kg m^2, free:";
    if (free_[surgeDir_]) Info<< " surge";
    if (is3D_ && free_[swayDir_]) Info<< " sway";
    if (free_[heaveDir_]) Info<< " heave";
    if (is3D_ && rotFree_[surgeDir_]) Info<< " roll";
    if (rotFree_[is3D_ ? swayDir_ : grid.emptyDir()]) Info<< " pitch";
    if (is3D_ && rotFree_[heaveDir_]) Info<< " yaw";
    Info<< endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tensor Foam::rigidBody::rotation(const vector& n, const scalar angle)
{
    const scalar c = cos(angle), s = sin(angle);
    // c I + s [n]x + (1 - c) n n, [n]x v = n ^ v
    const tensor W
    (
        0, -n.z(), n.y(),
        n.z(), 0, -n.x(),
        -n.y(), n.x(), 0
    );
    return c*tensor::I + s*W + (1 - c)*(n*n);
}


Foam::vector Foam::rigidBody::rotationVector(const tensor& Q)
{
    // The skew part of Q is sin(angle) [n]x, its trace 1 + 2 cos(angle)
    const vector w
    (
        0.5*(Q.zy() - Q.yz()),
        0.5*(Q.xz() - Q.zx()),
        0.5*(Q.yx() - Q.xy())
    );
    const scalar s = mag(w);
    const scalar c = 0.5*(tr(Q) - 1);
    const scalar angle = atan2(s, c);
    if (s > SMALL)
    {
        return angle/s*w;
    }
    if (c > 0)
    {
        return w;   // no rotation (to first order)
    }
    // A half turn: the axis from Q + I = 2 n n
    const tensor P(0.5*(Q + tensor::I));
    vector n(P.x());
    if (magSqr(P.y()) > magSqr(n)) n = P.y();
    if (magSqr(P.z()) > magSqr(n)) n = P.z();
    return constant::mathematical::pi*n/mag(n);
}


Foam::vector Foam::rigidBody::rotationVector() const
{
    return is3D_ ? rotationVector(Q_) : angle_*pitchAxis_;
}


Foam::tensor Foam::rigidBody::inertia() const
{
    return Q_ & inertia0_ & Q_.T();
}


Foam::vector Foam::rigidBody::angularResponse
(
    const vector& L,
    const vector& D
) const
{
    if (!rotates()) return Zero;
    // The free block of I + diag(D); identity rows for the held axes
    tensor A(inertia());
    for (direction i = 0; i < 3; ++i)
    {
        A(i, i) += D[i];
        if (rotFree_[i]) continue;
        for (direction j = 0; j < 3; ++j)
        {
            A(i, j) = (i == j);
            A(j, i) = (i == j);
        }
    }
    return constrainRotation(inv(A) & constrainRotation(L));
}


Foam::vector Foam::rigidBody::constrain(const vector& v) const
{
    vector r(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        if (free_[d]) r[d] = v[d];
    }
    return r;
}


Foam::vector Foam::rigidBody::constrainRotation(const vector& w) const
{
    vector r(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        if (rotFree_[d]) r[d] = w[d];
    }
    return r;
}


void Foam::rigidBody::addForce(rigidBodyForce& f)
{
    forces_.append(&f);
}


void Foam::rigidBody::removeForce(rigidBodyForce& f)
{
    DynamicList<rigidBodyForce*> kept;
    for (rigidBodyForce* p : forces_)
    {
        if (p != &f) kept.append(p);
    }
    forces_.transfer(kept);
}


const Foam::vector& Foam::rigidBody::updateExternalForce
(
    const vector& g,
    const scalar dt
)
{
    externalForce_ = constantForce_;
    externalMoment_ = constrainRotation(constantMoment_);
    holdLimit_ = -1;
    holdForce_ = Zero;
    for (const rigidBodyForce* f : forces_)
    {
        vector n(Zero);
        const scalar limit = f->holdingLimit(*this, n);
        if (limit >= 0)
        {
            if (holding() || mag(n) < SMALL)
            {
                FatalErrorInFunction
                    << "body " << name_ << ": " << f->forceName()
                    << (holding() ? " holds it as another hook does"
                        : " holds it along a direction of no length")
                    << nl << "    One hook at most may hold a body"
                    << " (rigidBodyForce::holdingLimit)" << exit(FatalError);
            }
            holdLimit_ = limit;
            holdDir_ = n/mag(n);
        }
        // The last step's fluid forces, pressure and viscous
        const vector applied
        (
            mass_*g + fluidForce_ + viscousForce_ + externalForce_
        );
        externalForce_ += f->force(*this, applied, dt);
        if (rotates())
        {
            externalMoment_ += constrainRotation
            (
                f->moment
                (
                    *this, fluidMoment_ + viscousMoment_ + externalMoment_, dt
                )
            );
        }
    }
    return externalForce_;
}


void Foam::rigidBody::setHoldingForce(const vector& F)
{
    externalForce_ += F - holdForce_;
    holdForce_ = F;
}


void Foam::rigidBody::kick
(
    const vector& dV,
    const vector& dL,
    const scalar dt
)
{
    vector dv(constrain(dV));
    kickForce_ = dt > 0 ? mass_*dv/dt : vector(Zero);
    if (heldAtRest() && dt > 0)
    {
        const scalar R = holdForce_ & holdDir_;
        // The body is held at rest (the projection's holding force R is
        // within the limit): the hold absorbs the kick along its
        // direction as far as the limit allows, R becoming R - M dv_n/dt
        const scalar Rnew =
            max(-holdLimit_, min(holdLimit_, R - mass_*(dv & holdDir_)/dt));
        dv -= (R - Rnew)*dt/mass_*holdDir_;
        setHoldingForce(Rnew*holdDir_);
    }
    Vnew_ += dv;
    omegaNew_ += angularResponse(dL);
}


void Foam::rigidBody::advance(const scalar dt, const uniformGrid& grid)
{
    V_ = constrain(Vnew_);
    if (heldAtRest())
    {
        // Held at rest: the hold zeroes the velocity along it to round-off
        V_ -= (V_ & holdDir_)*holdDir_;
    }
    X_ += dt*V_;
    omega_ = constrainRotation(omegaNew_);
    if (is3D_)
    {
        const scalar w = mag(omega_);
        if (w > 0) Q_ = rotation(omega_/w, w*dt) & Q_;
    }
    else
    {
        setPitchAngle(angle_ + dt*pitch(omega_));
    }

    // The body stops at the walls of the grid's box
    place();
    const boundBox bb(shape_->bounds());
    const point gLo(grid.origin());
    const point gHi
    (
        gLo + cmptMultiply(vector(grid.globalN()), grid.spacing())
    );
    for (direction d = 0; d < 3; ++d)
    {
        if (!free_[d]) continue;
        const scalar tol = contactFraction*grid.spacing()[d];
        if (bb.min()[d] < gLo[d] + tol)
        {
            X_[d] += gLo[d] - bb.min()[d];
            V_[d] = max(V_[d], scalar(0));
        }
        else if (bb.max()[d] > gHi[d] - tol)
        {
            X_[d] -= bb.max()[d] - gHi[d];
            V_[d] = min(V_[d], scalar(0));
        }
    }
    Vnew_ = V_;
    omegaNew_ = omega_;
    place();
}


void Foam::rigidBody::setPlacement
(
    const vector& X,
    const scalar angle,
    const tensor& Q
)
{
    X_ = X;
    if (is3D_)
    {
        Q_ = Q;
    }
    else
    {
        setPitchAngle(angle);
    }
    place();
}


void Foam::rigidBody::placeBetween
(
    const vector& X,
    const scalar angle0,
    const tensor& Q0,
    const scalar s,
    const scalar angle1,
    const tensor& Q1
)
{
    // 3D: the share s of the rotation that takes Q0 to Q1
    const vector w(rotationVector(Q1 & Q0.T()));
    const scalar a = mag(w);
    const tensor Qs(a > 0 ? (rotation(w/a, s*a) & Q0) : Q0);
    setPlacement(X, angle0 + s*(angle1 - angle0), Qs);
}


void Foam::rigidBody::stop(const direction d)
{
    V_[d] = 0;
    Vnew_[d] = 0;
}


void Foam::rigidBody::stopRotation()
{
    omega_ = Zero;
    omegaNew_ = Zero;
}


void Foam::rigidBody::writeState(dictionary& dict) const
{
    dictionary d;
    d.add("displacement", X_);
    d.add("velocity", V_);
    if (is3D_)
    {
        d.add("orientation", Q_);
        d.add("angularVelocity", omega_);
        d.add("fluidMoment", fluidMoment_);
    }
    else
    {
        d.add("angle", radToDeg(angle_));
        d.add("angularVelocity", pitch(omega_));
        d.add("fluidMoment", pitch(fluidMoment_));
    }
    d.add("centreOfMass", centre());
    d.add("fluidForce", fluidForce_);
    dict.add(name_, d);
}


void Foam::rigidBody::readState(const dictionary& dict)
{
    if (!dict.isDict(name_))
    {
        return;
    }
    const dictionary& d = dict.subDict(name_);
    X_ = d.get<vector>("displacement");
    V_ = constrain(d.get<vector>("velocity"));
    Vnew_ = V_;
    if (is3D_)
    {
        Q_ = d.getOrDefault<tensor>("orientation", tensor::I);
        omega_ = d.getOrDefault<vector>("angularVelocity", Zero);
        fluidMoment_ = d.getOrDefault<vector>("fluidMoment", Zero);
    }
    else
    {
        readPitch(d, "fluidMoment", fluidMoment_);
    }
    omega_ = constrainRotation(omega_);
    omegaNew_ = omega_;
    fluidForce_ = d.getOrDefault<vector>("fluidForce", Zero);
    place();
    Info<< "Body " << name_ << ": restarted at displacement " << X_
        << ", velocity " << V_ << endl;
}


void Foam::rigidBody::openFile(const objectRegistry& obr)
{
    file_.reset
    (
        new functionObjects::writeFile(obr, name_, "body", dictionary())
    );
    OFstream& os = file_->file();
    os.precision(max(label(os.precision()), label(10)));
    file_->writeHeader(os, "Rigid body " + name_);
    file_->writeHeader
    (
        os,
        "mass " + Foam::name(mass_) + " kg, volume " + Foam::name(volume_)
      + " m^3; angle: pitch (degrees), omega (rad/s), F, M: fluid"
        " (pressure) force and moment about the centre of mass, Fext,"
        " Mext: external, Fv, Mv: viscous; the scalar angle, omega and"
        " moments about the pitch axis " + Foam::name(pitchAxis_)
      + ", w, M*X..Z and rot (rotation vector, degrees) world components"
    );
    file_->writeCommented(os, "Time");
    for (const char* c : {"x", "y", "z", "angle", "Ux", "Uy", "Uz",
        "Fx", "Fy", "Fz", "FextX", "FextY", "FextZ", "omega", "M", "Mext",
        "FvX", "FvY", "FvZ", "Mv", "wX", "wY", "wZ", "MX", "MY", "MZ",
        "MextX", "MextY", "MextZ", "MvX", "MvY", "MvZ", "rotX", "rotY",
        "rotZ"})
    {
        file_->writeTabbed(os, c);
    }
    os << endl;
}


void Foam::rigidBody::writeLine(const scalar t)
{
    if (!file_.valid() || !Pstream::master()) return;
    OFstream& os = file_->file();
    const point c(centre());
    const vector rot(rotationVector());
    const auto put = [&os](const vector& v)
    {
        for (direction d = 0; d < 3; ++d) os << tab << v[d];
    };
    os  << setw(file_->charWidth()) << t;
    put(c);
    os  << tab << radToDeg(pitch(rot));
    put(V_);
    put(fluidForce_);
    put(externalForce_);
    os  << tab << pitch(omega_) << tab << pitch(fluidMoment_)
        << tab << pitch(externalMoment_);
    put(viscousForce_);
    os  << tab << pitch(viscousMoment_);
    put(omega_);
    put(fluidMoment_);
    put(externalMoment_);
    put(viscousMoment_);
    put(radToDeg(1)*rot);
    os  << endl;
}


// ************************************************************************* //
