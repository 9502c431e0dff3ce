/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "uniformGrid.H"
#include "dictionaryReader.H"
#include "emptyPolyPatch.H"
#include "wedgePolyPatch.H"
#include "coupledPolyPatch.H"
#include "processorPolyPatch.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(uniformGrid, 0);
}

static const char* dirName[3] = {"x", "y", "z"};


namespace Foam
{

//- A face normal this close to an axis (1 - |n_d|) is along it: blockMesh
//  writes axis-aligned faces to round-off, a mesh rotated by 0.1 degrees
//  is off by 1.5e-6
static const scalar axisTol = 1e-6;

//- The extent over the spacing is a whole number of cells to this relative
//  tolerance (points written with 6 significant digits)
static const scalar wholeTol = 1e-4;

//- A cell centre lies on the grid to this fraction of a cell
static const scalar centreTol = 1e-3;

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::uniformGrid::checkAxisAligned() const
{
    // Every face normal along an axis
    const fileName meshDir
    (
        mesh_.time().path()/mesh_.facesInstance()/mesh_.meshDir()
    );
    const vectorField& Sf = mesh_.faceAreas();
    const scalarField magSf(mag(Sf));
    forAll(Sf, facei)
    {
        const vector n(Sf[facei]/magSf[facei]);
        const vector an(cmptMag(n));
        if (cmptMax(an) < 1 - axisTol)
        {
            FatalErrorInFunction
                << "Mesh " << meshDir << " is not axis-aligned:"
                << " face " << facei << " at " << mesh_.faceCentres()[facei]
                << " has unit normal " << n << nl
                << "    picinFoam needs a uniform Cartesian grid whose faces"
                << " are normal to x, y or z (e.g. an unrotated blockMesh)."
                << exit(FatalError);
        }
    }
}


void Foam::uniformGrid::calcEmptyDirection()
{
    // The empty direction from the empty patches; patches picinFoam cannot
    // treat are refused
    const fileName meshDir
    (
        mesh_.time().path()/mesh_.facesInstance()/mesh_.meshDir()
    );
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    emptyDir_ = -1;
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (isA<wedgePolyPatch>(pp))
        {
            FatalErrorInFunction
                << "Patch " << pp.name() << " is a wedge: axisymmetric meshes"
                << " are not supported by picinFoam" << exit(FatalError);
        }
        // Coupled patches other than the processor boundaries of a
        // decomposed mesh (cyclic, cyclicAMI, cyclicACMI, ...): the
        // transfers and the projection treat every boundary as a wall, so
        // a periodic flow would pile up against it
        if (isA<coupledPolyPatch>(pp) && !isA<processorPolyPatch>(pp))
        {
            FatalErrorInFunction
                << "Patch " << pp.name() << " in " << meshDir/"boundary"
                << " is of type " << pp.type() << ": picinFoam treats"
                << " boundaries as walls or open patches and cyclic"
                << " patches are not supported yet" << nl
                << "    Make " << pp.name() << " (and its neighbour) a wall"
                << " patch, e.g. type wall; in system/blockMeshDict"
                << exit(FatalError);
        }
        if (isA<emptyPolyPatch>(pp) && pp.size())
        {
            const vector n(cmptMag(pp.faceAreas()[0]));
            const label d = findMax(n);
            if (emptyDir_ != -1 && emptyDir_ != d)
            {
                FatalErrorInFunction
                    << "Empty patches are normal to both " << dirName[emptyDir_]
                    << " and " << dirName[d] << ": picinFoam solves 2D"
                    << " (one empty direction) or 3D" << exit(FatalError);
            }
            emptyDir_ = d;
        }
    }
    reduce(emptyDir_, maxOp<label>());

    nDim_ = 0;
    for (direction d = 0; d < 3; ++d)
    {
        solved_[d] = (label(d) != emptyDir_);
        if (solved_[d]) ++nDim_;
    }
}


void Foam::uniformGrid::calcSpacing()
{
    // Cell sizes: the extent of each cell's points, one per direction
    const fileName meshDir
    (
        mesh_.time().path()/mesh_.facesInstance()/mesh_.meshDir()
    );
    const pointField& pts = mesh_.points();
    vector hMin(vector::uniform(GREAT));
    vector hMax(vector::uniform(-GREAT));
    label worstCell[3] = {-1, -1, -1};
    label bestCell[3] = {-1, -1, -1};

    const labelListList& cellPts = mesh_.cellPoints();
    forAll(cellPts, celli)
    {
        const labelList& cp = cellPts[celli];
        if (cp.size() != 8)
        {
            FatalErrorInFunction
                << "Cell " << celli << " at " << mesh_.cellCentres()[celli]
                << " has " << cp.size() << " points: picinFoam needs a"
                << " hexahedral Cartesian grid (blockMesh, no refinement)"
                << exit(FatalError);
        }
        point lo(pts[cp[0]]), hi(pts[cp[0]]);
        forAll(cp, i)
        {
            lo = min(lo, pts[cp[i]]);
            hi = max(hi, pts[cp[i]]);
        }
        const vector ext(hi - lo);
        for (direction d = 0; d < 3; ++d)
        {
            if (ext[d] < hMin[d]) { hMin[d] = ext[d]; bestCell[d] = celli; }
            if (ext[d] > hMax[d]) { hMax[d] = ext[d]; worstCell[d] = celli; }
        }
    }

    vector hMinG(hMin), hMaxG(hMax);
    reduce(hMinG, minOp<vector>());
    reduce(hMaxG, maxOp<vector>());

    for (direction d = 0; d < 3; ++d)
    {
        if (hMaxG[d] - hMinG[d] > tol_*hMaxG[d])
        {
            FatalErrorInFunction
                << "Mesh " << meshDir << " is not uniform in "
                << dirName[d] << ": cell sizes range from " << hMinG[d]
                << " to " << hMaxG[d];
            if (!Pstream::parRun() && worstCell[d] >= 0)
            {
                FatalError
                    << " (cell " << bestCell[d] << " at "
                    << mesh_.cellCentres()[bestCell[d]] << " and cell "
                    << worstCell[d] << " at "
                    << mesh_.cellCentres()[worstCell[d]] << ")";
            }
            FatalError
                << nl << "    picinFoam needs one uniform spacing per"
                << " direction: remove simpleGrading/edge grading from"
                << " blockMeshDict and give all blocks the same cell size."
                << exit(FatalError);
        }
    }
    h_ = 0.5*(hMinG + hMaxG);
    rh_ = cmptDivide(vector::one, h_);
}


void Foam::uniformGrid::calcGlobalBox()
{
    // The global box: origin and whole numbers of cells
    const pointField& pts = mesh_.points();
    const point lo(gMin(pts));
    const point hi(gMax(pts));
    origin_ = lo;
    for (direction d = 0; d < 3; ++d)
    {
        const scalar nReal = (hi[d] - lo[d])*rh_[d];
        globalN_[d] = label(nReal + 0.5);
        if (mag(nReal - globalN_[d]) > wholeTol*max(scalar(1), nReal))
        {
            FatalErrorInFunction
                << "Mesh extent in " << dirName[d] << " (" << hi[d] - lo[d]
                << ") is not a whole number of cells of size " << h_[d]
                << exit(FatalError);
        }
    }
    if (emptyDir_ >= 0 && globalN_[emptyDir_] != 1)
    {
        FatalErrorInFunction
            << "2D mesh with empty patches normal to " << dirName[emptyDir_]
            << " must be one cell thick, found " << globalN_[emptyDir_]
            << " cells" << exit(FatalError);
    }
}


void Foam::uniformGrid::calcLocalBox()
{
    // The local box from the local cell centres, each on the grid
    labelVector cMin(labelVector::uniform(labelMax));
    labelVector cMax(labelVector::uniform(labelMin));
    const vectorField& C = mesh_.cellCentres();
    forAll(C, celli)
    {
        for (direction d = 0; d < 3; ++d)
        {
            const scalar s = (C[celli][d] - origin_[d])*rh_[d] - 0.5;
            const label i = label(floor(s + 0.5));
            if (mag(s - i) > centreTol)
            {
                FatalErrorInFunction
                    << "Cell " << celli << " centre " << C[celli]
                    << " is not on the uniform grid in " << dirName[d]
                    << " (origin " << origin_ << ", spacing " << h_ << ")"
                    << exit(FatalError);
            }
            cMin[d] = min(cMin[d], i);
            cMax[d] = max(cMax[d], i);
        }
    }
    if (C.empty())
    {
        cMin = labelVector::zero;
        cMax = labelVector(-1, -1, -1);
    }
    offset_ = cMin;
    n_ = cMax - cMin + labelVector::one;
}


void Foam::uniformGrid::calcGeometry()
{
    checkAxisAligned();
    calcEmptyDirection();
    calcSpacing();
    calcGlobalBox();
    calcLocalBox();
}


void Foam::uniformGrid::calcAddressing()
{
    const vectorField& C = mesh_.cellCentres();
    const point o(localOrigin());

    cellLabel_.setSize(nIndex(), -1);
    cellIndex_.setSize(mesh_.nCells());
    forAll(C, celli)
    {
        const labelVector c
        (
            label(floor((C[celli].x() - o.x())*rh_.x())),
            label(floor((C[celli].y() - o.y())*rh_.y())),
            label(floor((C[celli].z() - o.z())*rh_.z()))
        );
        const label idx = index(c);
        if (cellLabel_[idx] != -1)
        {
            FatalErrorInFunction
                << "Cells " << cellLabel_[idx] << " and " << celli
                << " occupy the same grid cell " << c
                << exit(FatalError);
        }
        cellLabel_[idx] = celli;
        cellIndex_[celli] = idx;
    }

    for (direction d = 0; d < 3; ++d)
    {
        faceLabel_[d].clear();
        if (solved_[d])
        {
            faceLabel_[d].setSize(nFaceIndex(d), -1);
        }
    }

    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    faceDir_.setSize(mesh_.nFaces());
    faceIndex_.setSize(mesh_.nFaces(), -1);
    forAll(Cf, facei)
    {
        const direction d = findMax(cmptMag(Sf[facei]));
        if (!solved_[d])
        {
            faceDir_[facei] = -1;
            continue;
        }
        labelVector c;
        for (direction e = 0; e < 3; ++e)
        {
            const scalar s = (Cf[facei][e] - o[e])*rh_[e];
            c[e] = (e == d) ? label(floor(s + 0.5)) : label(floor(s));
        }
        const label idx = faceIndex(d, c);
        if (faceLabel_[d][idx] != -1)
        {
            FatalErrorInFunction
                << "Faces " << faceLabel_[d][idx] << " and " << facei
                << " occupy the same grid face " << c << " normal to "
                << dirName[d] << exit(FatalError);
        }
        faceLabel_[d][idx] = facei;
        faceDir_[facei] = d;
        faceIndex_[facei] = idx;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::uniformGrid::uniformGrid(const fvMesh& mesh, const scalar tol)
:
    mesh_(mesh),
    tol_(tol),
    origin_(Zero),
    h_(Zero),
    rh_(Zero),
    globalN_(Zero),
    offset_(Zero),
    n_(Zero),
    solved_(true),
    nDim_(3),
    emptyDir_(-1)
{
    calcGeometry();
    calcAddressing();

    if (debug)
    {
        Info<< "uniformGrid: origin " << origin_ << " spacing " << h_
            << " cells " << globalN_ << " (" << nDim_ << "D)" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::direction Foam::uniformGrid::readAxis
(
    const dictionaryReader& dict,
    const word& key
)
{
    const word a(dict.getOrDefault<word>(key, "x"));
    if (a == "x") return 0;
    if (a == "y") return 1;
    if (a == "z") return 2;
    FatalIOErrorInFunction(dict)
        << key << " " << a << " is not x, y or z" << exit(FatalIOError);
    return 0;
}


Foam::label Foam::uniformGrid::findCell(const point& p) const
{
    const point o(localOrigin());
    labelVector c;
    for (direction d = 0; d < 3; ++d)
    {
        const scalar s = (p[d] - o[d])*rh_[d];
        if (s < 0 || s >= n_[d])
        {
            return -1;
        }
        c[d] = label(s);
    }
    return cellLabel_[index(c)];
}


// ************************************************************************* //
