/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "boundaryConditions.H"
#include "picinParticles.H"
#include "emptyPolyPatch.H"
#include "Time.H"
#include "IFstream.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

const Foam::wordList Foam::boundaryConditions::slipTypes
({
    "slip", "symmetryPlane", "symmetry"
});

const Foam::wordList Foam::boundaryConditions::noSlipTypes
({
    "noSlip"
});

const Foam::wordList Foam::boundaryConditions::movingTypes
({
    "fixedValue", "movingWallVelocity"
});

const Foam::wordList Foam::boundaryConditions::openTypes
({
    "pressureInletOutletVelocity", "inletOutlet"
});

const Foam::wordList Foam::boundaryConditions::pressureDirichletTypes
({
    "fixedValue", "totalPressure", "prghTotalPressure", "prghPressure",
    "uniformTotalPressure", "uniformFixedValue"
});

// Wall velocities are written by hand (0, 0.1, 1 m/s); 1e-9 m/s moves a
// wall by a micrometre in a quarter of an hour: nothing a user means
const Foam::scalar Foam::boundaryConditions::normalVelocityTol = 1e-9;

// Ten times the 1e-4 of a cell inside the box at which picinParticles
// puts a particle that would cross it; far below the 1/4 of a cell from a
// face at which particles are seeded
const Foam::scalar Foam::boundaryConditions::leaveGapFraction = 1e-3;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::autoPtr<Foam::dictionary> Foam::boundaryConditions::readField
(
    const word& name
) const
{
    const fvMesh& mesh = grid_.mesh();
    IOobject io
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(false))
    {
        return nullptr;
    }
    // The field file as a plain dictionary (an IOdictionary refuses its
    // class), in the format its header gives (picinFoam's own output may
    // be binary); its entries keep the file name and line for messages
    IFstream is(io.objectPath());
    io.readHeader(is);
    return autoPtr<dictionary>::New(is);
}


const Foam::dictionary* Foam::boundaryConditions::patchDict
(
    const dictionary& boundaryField,
    const label patchi
) const
{
    const polyPatch& pp = grid_.mesh().boundaryMesh()[patchi];
    const entry* e = boundaryField.findEntry(pp.name(), keyType::REGEX);
    for (label gi = 0; !e && gi < pp.inGroups().size(); ++gi)
    {
        e = boundaryField.findEntry(pp.inGroups()[gi], keyType::REGEX);
    }
    return e && e->isDict() ? &e->dict() : nullptr;
}


bool Foam::boundaryConditions::pressureDirichlet
(
    const autoPtr<dictionary>& f,
    const label patchi
) const
{
    if (!f.valid() || !f->isDict("boundaryField"))
    {
        return false;
    }
    const dictionary* pd = patchDict(f->subDict("boundaryField"), patchi);
    return
        pd
     && pressureDirichletTypes.found(pd->getOrDefault<word>("type", word()));
}


Foam::label Foam::boundaryConditions::classifyPatch
(
    const dictionary& dict,
    const label patchi,
    const autoPtr<dictionary>& prgh,
    const autoPtr<dictionary>& p
)
{
    const polyPatch& pp = grid_.mesh().boundaryMesh()[patchi];
    const word type(dict.get<word>("type"));

    if (slipTypes.found(type)) return SLIP;
    if (noSlipTypes.found(type)) return NOSLIP;
    if (openTypes.found(type)) return OPEN;
    if (type == "zeroGradient")
    {
        return
            pressureDirichlet(prgh, patchi) || pressureDirichlet(p, patchi)
          ? OPEN
          : SLIP;
    }
    if (!movingTypes.found(type))
    {
        FatalIOErrorInFunction(dict)
            << source_ << ": patch " << pp.name() << " has the type " << type
            << ", which picinFoam does not support." << nl
            << "    Supported U types: walls " << slipTypes << ", "
            << noSlipTypes << ", " << movingTypes << " (tangential value);"
            << " open " << openTypes << ", or zeroGradient with p_rgh one of "
            << pressureDirichletTypes << exit(FatalIOError);
    }

    // A wall that moves in its own plane: the normal component must be 0
    const vectorField value("value", dict, pp.size());
    scalar uMax = 0;
    forAll(value, i)
    {
        const label e = grid_.faceDir(pp.start() + i);
        if (mag(value[i][e]) > normalVelocityTol)
        {
            FatalIOErrorInFunction(dict)
                << source_ << ": patch " << pp.name() << ", entry value: "
                << type << " " << value[i] << " has the component "
                << value[i][e] << " m/s normal to the wall (along "
                << vector::componentNames[e] << ", face " << i << " at "
                << grid_.mesh().faceCentres()[pp.start() + i] << ")." << nl
                << "    picinFoam's walls move in their own plane only"
                << " (there are no inflow boundaries): set the normal"
                << " component to 0" << exit(FatalIOError);
        }
        uMax = max(uMax, mag(value[i]));
    }
    if (uMax <= normalVelocityTol)
    {
        return NOSLIP;
    }
    wallVelocity_[patchi] = value;
    return MOVING;
}


void Foam::boundaryConditions::classify()
{
    const polyBoundaryMesh& pbm = grid_.mesh().boundaryMesh();
    kind_.setSize(pbm.size(), NONE);
    wallVelocity_.setSize(pbm.size());
    forAll(pbm, patchi)
    {
        if (!isA<emptyPolyPatch>(pbm[patchi]) && !pbm[patchi].coupled())
        {
            kind_[patchi] = SLIP;
        }
    }

    // Without U every patch is a slip wall
    const autoPtr<dictionary> U(readField("U"));
    if (!U.valid())
    {
        return;
    }
    source_ = U->name();
    const autoPtr<dictionary> prgh(readField("p_rgh"));
    const autoPtr<dictionary> p(readField("p"));
    const dictionary& bf = U->subDict("boundaryField");

    forAll(pbm, patchi)
    {
        if (kind_[patchi] == NONE) continue;
        const dictionary* pd = patchDict(bf, patchi);
        if (!pd)
        {
            FatalIOErrorInFunction(bf)
                << source_ << ": no entry for patch " << pbm[patchi].name()
                << " in boundaryField" << exit(FatalIOError);
        }
        kind_[patchi] = classifyPatch(*pd, patchi, prgh, p);

        if (kind_[patchi] != OPEN) continue;

        // Open faces on the box of the grid only: the removal of leaving
        // particles and the projection's open faces take the box's sides
        const polyPatch& pp = pbm[patchi];
        forAll(pp, i)
        {
            const label facei = pp.start() + i;
            const label e = grid_.faceDir(facei);
            const labelVector f(grid_.faceIJK(e, grid_.faceIndexOf(facei)));
            if (f[e] != 0 && f[e] != grid_.n()[e])
            {
                FatalIOErrorInFunction(*pd)
                    << source_ << ": patch " << pp.name() << " is open ("
                    << pd->get<word>("type") << ") but its face " << i
                    << " at " << grid_.mesh().faceCentres()[facei]
                    << " lies inside the box of the grid (the wall of a"
                    << " region left out of the mesh)." << nl
                    << "    Open patches must lie on the sides of the"
                    << " grid's box; make this patch a wall (noSlip or"
                    << " slip)" << exit(FatalIOError);
            }
        }
    }
}


void Foam::boundaryConditions::calcWallLists()
{
    const fvMesh& mesh = grid_.mesh();
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    const vector& rh = grid_.rSpacing();

    FixedList<DynamicList<label>, 3> faces;
    FixedList<DynamicList<scalar>, 3> coeffs;
    FixedList<DynamicList<scalar>, 3> sources;
    forAll(pbm, patchi)
    {
        if (kind_[patchi] != NOSLIP && kind_[patchi] != MOVING) continue;
        const polyPatch& pp = pbm[patchi];
        forAll(pp, i)
        {
            const label facei = pp.start() + i;
            const label e = grid_.faceDir(facei);
            const labelVector c(grid_.cellIJK(mesh.faceOwner()[facei]));
            const vector uw
            (
                kind_[patchi] == MOVING ? wallVelocity_[patchi][i] : Zero
            );

            // The wall face of cell c is half of the wall of each of the
            // cell's two tangential faces of direction d: each takes
            // nu (u_w - u)/(h_e/2)/h_e over half its width
            const scalar r2 = sqr(rh[e]);
            for (direction d = 0; d < 3; ++d)
            {
                if (!grid_.solved(d) || label(d) == e) continue;
                labelVector hi(c);
                hi[d] += 1;
                for (const labelVector& f : {c, hi})
                {
                    faces[d].append(grid_.faceIndex(d, f));
                    coeffs[d].append(r2);
                    sources[d].append(r2*uw[d]);
                }
            }
        }
    }
    for (direction d = 0; d < 3; ++d)
    {
        wallFace_[d].transfer(faces[d]);
        wallCoeff_[d].transfer(coeffs[d]);
        wallSource_[d].transfer(sources[d]);
    }
}


void Foam::boundaryConditions::calcOpenFaces()
{
    const fvMesh& mesh = grid_.mesh();
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();

    FixedList<DynamicList<label>, 3> faces, cells, patches;
    FixedList<DynamicList<bool>, 3> upper;
    forAll(pbm, patchi)
    {
        if (kind_[patchi] != OPEN) continue;
        const polyPatch& pp = pbm[patchi];
        forAll(pp, i)
        {
            const label facei = pp.start() + i;
            const label e = grid_.faceDir(facei);
            const label idx = grid_.faceIndexOf(facei);
            faces[e].append(idx);
            cells[e].append(grid_.cellIndex(mesh.faceOwner()[facei]));
            upper[e].append(grid_.faceIJK(e, idx)[e] != 0);
            patches[e].append(patchi);
        }
    }
    const bool any = faces[0].size() || faces[1].size() || faces[2].size();
    for (direction d = 0; d < 3; ++d)
    {
        if (any && grid_.solved(d))
        {
            isOpen_[d].setSize(grid_.nFaceIndex(d), false);
            for (const label idx : faces[d]) isOpen_[d][idx] = true;
        }
        openFace_[d].transfer(faces[d]);
        openCell_[d].transfer(cells[d]);
        openUpper_[d].transfer(upper[d]);
        openPatch_[d].transfer(patches[d]);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::boundaryConditions::boundaryConditions(const uniformGrid& grid)
:
    grid_(grid),
    nLeft_(grid.mesh().boundaryMesh().size(), 0),
    nLeftTotal_(grid.mesh().boundaryMesh().size(), 0)
{
    classify();
    calcWallLists();
    calcOpenFaces();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::word Foam::boundaryConditions::kindName(const label k)
{
    switch (k)
    {
        case SLIP: return "slip";
        case NOSLIP: return "noSlip";
        case MOVING: return "moving";
        case OPEN: return "open";
        default: return "none";
    }
}


bool Foam::boundaryConditions::anyNoSlip() const
{
    return wallFace_[0].size() || wallFace_[1].size() || wallFace_[2].size();
}


bool Foam::boundaryConditions::anyOpen() const
{
    return openFace_[0].size() || openFace_[1].size() || openFace_[2].size();
}


bool Foam::boundaryConditions::openMeshFace(const label facei) const
{
    const label patchi = grid_.mesh().boundaryMesh().whichPatch(facei);
    return patchi >= 0 && kind_[patchi] == OPEN;
}


Foam::scalar Foam::boundaryConditions::wallSpeed() const
{
    scalar u = 0;
    forAll(wallVelocity_, patchi)
    {
        if (wallVelocity_[patchi].size())
        {
            u = max(u, max(mag(wallVelocity_[patchi])));
        }
    }
    return u;
}


Foam::wordList Foam::boundaryConditions::velocityTypes() const
{
    const polyBoundaryMesh& pbm = grid_.mesh().boundaryMesh();
    wordList types(pbm.size(), "zeroGradient");
    forAll(pbm, patchi)
    {
        if (polyPatch::constraintType(pbm[patchi].type()))
        {
            types[patchi] = pbm[patchi].type();
        }
        else if (kind_[patchi] == SLIP) types[patchi] = "slip";
        else if (kind_[patchi] == NOSLIP) types[patchi] = "noSlip";
        else if (kind_[patchi] == MOVING) types[patchi] = "fixedValue";
    }
    return types;
}


Foam::wordList Foam::boundaryConditions::pressureTypes() const
{
    const polyBoundaryMesh& pbm = grid_.mesh().boundaryMesh();
    wordList types(pbm.size(), "zeroGradient");
    forAll(pbm, patchi)
    {
        if (polyPatch::constraintType(pbm[patchi].type()))
        {
            types[patchi] = pbm[patchi].type();
        }
        else if (kind_[patchi] == OPEN) types[patchi] = "fixedValue";
    }
    return types;
}


void Foam::boundaryConditions::setWallVelocities(volVectorField& U) const
{
    forAll(kind_, patchi)
    {
        if (kind_[patchi] == MOVING)
        {
            U.boundaryFieldRef()[patchi] == wallVelocity_[patchi];
        }
    }
}


Foam::label Foam::boundaryConditions::removeLeft(picinParticles& particles)
{
    nLeft_ = 0;
    if (!anyOpen())
    {
        return 0;
    }

    const fvMesh& mesh = grid_.mesh();
    const point o(grid_.localOrigin());
    const vector& h = grid_.spacing();
    const labelVector& n = grid_.n();
    const DynamicList<point>& x = particles.x();
    const DynamicList<label>& cell = particles.cell();

    List<bool> drop;
    label nDrop = 0;
    forAll(x, i)
    {
        for (direction d = 0; d < 3; ++d)
        {
            if (isOpen_[d].empty()) continue;
            const scalar gap = leaveGapFraction*h[d];
            label side = -1;
            if (x[i][d] < o[d] + gap) side = 0;
            else if (x[i][d] > o[d] + n[d]*h[d] - gap) side = n[d];
            if (side < 0) continue;

            labelVector c(grid_.ijk(cell[i]));
            c[d] = side;
            const label fi = grid_.faceIndex(d, c);
            if (!isOpen_[d][fi]) continue;

            if (drop.empty()) drop.setSize(x.size(), false);
            drop[i] = true;
            ++nDrop;
            ++nLeft_[mesh.boundaryMesh().whichPatch(grid_.faceLabels(d)[fi])];
            break;
        }
    }
    if (nDrop)
    {
        particles.remove(drop);
        forAll(nLeft_, patchi)
        {
            nLeftTotal_[patchi] += nLeft_[patchi];
        }
    }
    return nDrop;
}


Foam::label Foam::boundaryConditions::nLeftTotal() const
{
    label n = 0;
    forAll(nLeftTotal_, patchi)
    {
        n += nLeftTotal_[patchi];
    }
    return n;
}


void Foam::boundaryConditions::readLeft(const dictionary& state)
{
    const dictionary* left = state.findDict("particlesLeft");
    if (!left) return;
    const polyBoundaryMesh& pbm = grid_.mesh().boundaryMesh();
    forAll(pbm, patchi)
    {
        nLeftTotal_[patchi] =
            left->getOrDefault<label>(pbm[patchi].name(), 0);
    }
}


void Foam::boundaryConditions::writeLeft(dictionary& state) const
{
    if (!anyOpen()) return;
    const polyBoundaryMesh& pbm = grid_.mesh().boundaryMesh();
    dictionary left;
    forAll(pbm, patchi)
    {
        if (kind_[patchi] == OPEN)
        {
            left.add(pbm[patchi].name(), nLeftTotal_[patchi]);
        }
    }
    state.add("particlesLeft", left);
}


void Foam::boundaryConditions::report(Ostream& os) const
{
    const polyBoundaryMesh& pbm = grid_.mesh().boundaryMesh();
    os  << "Boundaries (";
    if (source_.empty())
    {
        os  << "no U in the start time: slip walls";
    }
    else
    {
        os  << source_;
    }
    os  << "):";
    forAll(pbm, patchi)
    {
        if (kind_[patchi] == NONE) continue;
        os  << " " << pbm[patchi].name() << " " << kindName(kind_[patchi]);
    }
    os  << endl;
}


// ************************************************************************* //
