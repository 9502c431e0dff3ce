/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Application
    Test-uniformGrid

Description
    Checks Foam::uniformGrid on the mesh of a case:
      - the grid box (origin, spacing, counts) against the mesh bounds;
      - 2D/3D detection and the empty direction, against the mesh's own
        solutionD() and against the value given with -emptyDir;
      - cell label -> (i,j,k) -> index -> cell label round trips and cell
        centres and volumes;
      - for every solved direction: face label -> structured index ->
        (i,j,k) -> face label round trips, face centres and areas, the
        owner/neighbour of each face against the structured cells on either
        side, and the counts of mapped faces;
      - findCell on random points (OpenFOAM's Random, fixed seed) against
        fvMesh::findCell.
    With -benchmark, both findCell methods are timed on the same points and
    their speed ratio is printed (lines starting with "benchmark:").

    One line per check is printed, starting with "PASS: " or "FAIL: ".
    The exit code is 1 when a check failed, or when uniformGrid refused the
    mesh (its FatalError message is printed first).

Usage
    Test-uniformGrid [-emptyDir x|y|z|none] [-nPoints N] [-seed N]
        [-benchmark [-benchTime s] [-repeat N]]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "fvMesh.H"
#include "volMesh.H"
#include "columnFvMesh.H"
#include "emptyPolyPatch.H"
#include "Random.H"
#include "cpuTime.H"
#include "clockTime.H"
#include "OStringStream.H"
#include "bitSet.H"
#include "treeDataCell.H"
#include "indexedOctree.H"
#include "uniformGrid.H"

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

label nPass = 0;
label nFail = 0;

const char* dirNames[3] = {"x", "y", "z"};

//- Print one PASS/FAIL line and count it
bool check(const bool ok, const std::string& what)
{
    Info<< (ok ? "PASS: " : "FAIL: ") << what.c_str() << endl;
    ++(ok ? nPass : nFail);
    return ok;
}


//- Print the summary and end the run: exit code 1 if a check failed.
//  The code must be set here: in OpenFOAM v1912 the destructor of argList
//  (its ParRunControl) ends every run with UPstream::exit(0), whatever main
//  returns.
int finish()
{
    Info<< nl << nPass << " passed, " << nFail << " failed" << nl
        << "End" << nl << endl;

    if (nFail)
    {
        UPstream::exit(1);
    }
    return 0;
}


//- Largest component of |a - b|, in units of h (per component)
scalar errInH(const vector& a, const vector& b, const vector& h)
{
    return cmptMax(cmptDivide(cmptMag(a - b), h));
}


//- Unit vector of a direction as labelVector
labelVector unitIJK(const direction d)
{
    labelVector e(Zero);
    e[d] = 1;
    return e;
}


//- Is p within tol*h of a grid plane of a solved direction?
bool nearGridPlane(const uniformGrid& grid, const point& p, const scalar tol)
{
    const point o(grid.localOrigin());
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid.solved(d)) continue;
        const scalar s = (p[d] - o[d])*grid.rSpacing()[d];
        if (mag(s - std::round(s)) < tol)
        {
            return true;
        }
    }
    return false;
}


//- Lookups by fvMesh::findCell (octree of cells, tet decomposition)
struct meshLookup
{
    const fvMesh& mesh;
    label operator()(const point& p) const { return mesh.findCell(p); }
};


//- Lookups by uniformGrid::findCell
struct gridLookup
{
    const uniformGrid& grid;
    label operator()(const point& p) const { return grid.findCell(p); }
};


//- Time repeated loops of lookups over all points: at least minLoops loops
//  and at least minTime seconds of CPU time
template<class Lookup>
void timeLookups
(
    const Lookup& lookup,
    const pointField& pts,
    const label minLoops,
    const scalar minTime,
    label& nLoops,
    double& cpuSeconds,
    double& wallSeconds,
    label& checksum
)
{
    nLoops = 0;
    checksum = 0;
    cpuTime cpu;
    clockTime wall;
    do
    {
        label sum = 0;
        forAll(pts, i)
        {
            sum += lookup(pts[i]);
        }
        checksum = sum;
        ++nLoops;
    }
    while (nLoops < minLoops || cpu.elapsedCpuTime() < minTime);

    cpuSeconds = cpu.elapsedCpuTime();
    wallSeconds = wall.elapsedTime();
}


//- Add the options of this test
void addOptions()
{
    argList::addNote
    (
        "Check uniformGrid addressing and findCell on the mesh of a case"
    );
    argList::noParallel();
    argList::noFunctionObjects();

    argList::addOption
    (
        "emptyDir",
        "x|y|z|none",
        "Expected empty direction of a 2D mesh, none for 3D"
    );
    argList::addOption
    (
        "nPoints",
        "N",
        "Number of random points for findCell (default 100000)"
    );
    argList::addOption
    (
        "seed",
        "N",
        "Seed of the random points (default 1234)"
    );
    argList::addOption
    (
        "tol",
        "scalar",
        "Tolerance on positions, relative to the cell size (default 1e-9)"
    );
    argList::addBoolOption
    (
        "benchmark",
        "Time uniformGrid::findCell against fvMesh::findCell"
    );
    argList::addOption
    (
        "benchTime",
        "s",
        "Benchmark: minimum CPU seconds per method (default 1)"
    );
    argList::addOption
    (
        "repeat",
        "N",
        "Benchmark: minimum number of loops over the points (default 1)"
    );
}


//- Construct the grid; a refusal is reported (null pointer), not a crash
autoPtr<uniformGrid> constructGrid(const fvMesh& mesh)
{
    autoPtr<uniformGrid> gridPtr;
    const bool prevThrow = FatalError.throwExceptions();
    try
    {
        gridPtr.reset(new uniformGrid(mesh));
    }
    catch (const Foam::error& err)
    {
        Info<< nl << "uniformGrid refused the mesh:" << nl
            << err << nl << endl;
    }
    FatalError.throwExceptions(prevThrow);
    return gridPtr;
}


//- The grid box (origin, spacing, counts) against the mesh bounds
void checkGridBox(const uniformGrid& grid, const boundBox& bb, const scalar tol)
{
    const vector& h = grid.spacing();
    OStringStream os;
    const scalar eMin = errInH(grid.origin(), bb.min(), h);
    const point hi(grid.origin() + cmptMultiply(vector(grid.globalN()), h));
    const scalar eMax = errInH(hi, bb.max(), h);
    const bool ok =
        eMin < tol && eMax < tol
     && grid.globalN() == grid.n()
     && grid.offset() == labelVector::zero
     && errInH(grid.localOrigin(), grid.origin(), h) < tol;
    os  << "grid box matches mesh bounds (origin " << grid.origin()
        << " spacing " << h << " cells " << grid.globalN()
        << ", errors " << eMin << " " << eMax << " h)";
    check(ok, os.str());
}


//- 2D/3D and the empty direction against the mesh's solutionD()
void checkDimensions(const fvMesh& mesh, const uniformGrid& grid)
{
    const Vector<label>& solD = mesh.solutionD();
    bool ok = true;
    label nSolved = 0;
    for (direction d = 0; d < 3; ++d)
    {
        ok = ok && (grid.solved(d) == (solD[d] == 1));
        if (solD[d] == 1) ++nSolved;
    }
    ok = ok && grid.nDim() == nSolved;
    if (grid.emptyDir() >= 0)
    {
        const direction e = grid.emptyDir();
        ok = ok && !grid.solved(e) && grid.n()[e] == 1;
    }
    OStringStream os;
    os  << "solved directions " << grid.nDim() << "D agree with"
        << " mesh.solutionD() " << solD;
    check(ok, os.str());
}


//- The empty direction against the one given with -emptyDir
void checkEmptyDir(const word& expected, const uniformGrid& grid)
{
    label expDir = -2;
    if (expected == "none") expDir = -1;
    else if (expected == "x") expDir = 0;
    else if (expected == "y") expDir = 1;
    else if (expected == "z") expDir = 2;
    else
    {
        FatalErrorInFunction
            << "-emptyDir " << expected << ": expected x, y, z or none"
            << exit(FatalError);
    }
    const word found
    (
        grid.emptyDir() < 0 ? word("none") : word(dirNames[grid.emptyDir()])
    );
    OStringStream os;
    os  << "empty direction " << found << " (expected " << expected
        << "), " << grid.nDim() << "D (expected "
        << (expDir < 0 ? 3 : 2) << "D)";
    check
    (
        grid.emptyDir() == expDir && grid.nDim() == (expDir < 0 ? 3 : 2),
        os.str()
    );
}


//- Cell label -> (i,j,k) -> index -> cell label round trips, cell centres
//  and volumes
void checkCells(const fvMesh& mesh, const uniformGrid& grid, const scalar tol)
{
    const vector& h = grid.spacing();
    const vectorField& C = mesh.cellCentres();
    const scalarField& V = mesh.V();

    label nBad = 0;
    label firstBad = -1;
    scalar maxErrC = 0;
    scalar maxErrV = 0;
    forAll(C, celli)
    {
        const label idx = grid.cellIndex(celli);
        const labelVector c(grid.cellIJK(celli));
        const bool ok =
            idx >= 0 && idx < grid.nIndex()
         && grid.inBox(c)
         && grid.index(c) == idx
         && grid.index(c.x(), c.y(), c.z()) == idx
         && grid.ijk(idx) == c
         && grid.cellLabel(idx) == celli
         && grid.cellLabel(c) == celli
         && grid.whichIJK(C[celli]) == c;
        if (!ok)
        {
            if (firstBad < 0) firstBad = celli;
            ++nBad;
        }
        maxErrC = max(maxErrC, errInH(grid.cellCentre(c), C[celli], h));
        maxErrV = max
        (
            maxErrV,
            mag(V[celli] - grid.cellVolume())/grid.cellVolume()
        );
    }
    {
        OStringStream os;
        os  << "cell label -> ijk -> index -> cell label round trip ("
            << mesh.nCells() << " cells, " << nBad << " bad";
        if (firstBad >= 0) os << ", first " << firstBad;
        os  << ")";
        check(nBad == 0, os.str());
    }
    {
        OStringStream os;
        os  << "cell centres from ijk equal mesh C (max error "
            << maxErrC << " h, tolerance " << tol << " h)";
        check(maxErrC <= tol, os.str());
    }
    {
        OStringStream os;
        os  << "cell volumes equal h.x h.y h.z (max relative error "
            << maxErrV << ")";
        check(maxErrV <= tol, os.str());
    }
}


//- The structured cell map holds exactly the mesh cells
void checkCellMap(const fvMesh& mesh, const uniformGrid& grid)
{
    label nMapped = 0;
    label nBadMap = 0;
    for (label idx = 0; idx < grid.nIndex(); ++idx)
    {
        const label celli = grid.cellLabel(idx);
        if (celli < 0) continue;
        ++nMapped;
        if
        (
            celli >= mesh.nCells()
         || grid.cellIndex(celli) != idx
         || grid.index(grid.ijk(idx)) != idx
        )
        {
            ++nBadMap;
        }
    }
    OStringStream os;
    os  << "structured cell map: " << nMapped << " of " << grid.nIndex()
        << " indices hold a cell, " << mesh.nCells() << " cells in mesh, "
        << nBadMap << " bad";
    check
    (
        nMapped == mesh.nCells()
     && nBadMap == 0
     && grid.cellLabels().size() == grid.nIndex(),
        os.str()
    );
}


//- The faces of the empty patches
bitSet emptyPatchFaces(const fvMesh& mesh)
{
    bitSet isEmptyFace(mesh.nFaces());
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (isA<emptyPolyPatch>(pp))
        {
            forAll(pp, i)
            {
                isEmptyFace.set(pp.start() + i);
            }
        }
    }
    return isEmptyFace;
}


//- Number of mesh faces normal to each direction, by their area vectors,
//  empty-patch faces left out
labelVector facesNormalTo(const fvMesh& mesh, const bitSet& isEmptyFace)
{
    const vectorField& Sf = mesh.faceAreas();
    labelVector nNormal(Zero);
    forAll(Sf, facei)
    {
        if (!isEmptyFace[facei])
        {
            nNormal[findMax(cmptMag(Sf[facei]))]++;
        }
    }
    return nNormal;
}


//- Face directions: -1 exactly on the empty-patch faces
void checkFaceDirections(const uniformGrid& grid, const bitSet& isEmptyFace)
{
    label nBadDir = 0;
    forAll(isEmptyFace, facei)
    {
        const label d = grid.faceDir(facei);
        if (isEmptyFace[facei] ? d != -1 : (d < 0 || !grid.solved(d)))
        {
            ++nBadDir;
        }
    }
    OStringStream os;
    os  << "face directions: -1 exactly on the " << isEmptyFace.count()
        << " empty-patch faces, a solved direction elsewhere ("
        << nBadDir << " bad)";
    check(nBadDir == 0, os.str());
}


//- Counts of the mesh face -> structured face checks of one direction
struct faceCounts
{
    label nFaces = 0;
    label nBadTrip = 0;
    label nBadCells = 0;
    label nBadArea = 0;
    label firstBad = -1;
    scalar maxErrCf = 0;
};


//- Are the owner and neighbour of a face the structured cells on its low
//  (c - ed) and high (c) side?
bool faceCellsAgree
(
    const fvMesh& mesh,
    const uniformGrid& grid,
    const label facei,
    const labelVector& c,
    const labelVector& ed
)
{
    const label own = mesh.faceOwner()[facei];
    const label cLo = grid.cellLabel(c - ed);
    const label cHi = grid.cellLabel(c);
    if (mesh.isInternalFace(facei))
    {
        const label nei = mesh.faceNeighbour()[facei];
        return
            cLo >= 0 && cHi >= 0
         && ((own == cLo && nei == cHi) || (own == cHi && nei == cLo));
    }
    return (own == cLo && cHi == -1) || (own == cHi && cLo == -1);
}


//- Mesh face -> structured face -> mesh face round trips of the faces normal
//  to d, their centres, areas and cells
faceCounts meshToGridFaces
(
    const fvMesh& mesh,
    const uniformGrid& grid,
    const direction d,
    const scalar tol
)
{
    const vector& h = grid.spacing();
    const vectorField& Cf = mesh.faceCentres();
    const vectorField& Sf = mesh.faceAreas();
    const labelVector ed(unitIJK(d));
    const scalar faceArea = grid.cellVolume()/h[d];
    const labelList& faceLabels = grid.faceLabels(d);
    const labelVector nf(grid.nFaces(d));

    faceCounts fc;
    forAll(Cf, facei)
    {
        if (grid.faceDir(facei) != label(d)) continue;
        ++fc.nFaces;

        const label idx = grid.faceIndexOf(facei);
        const labelVector c(grid.faceIJK(d, idx));
        const bool inFaceBox =
            c.x() >= 0 && c.x() < nf.x()
         && c.y() >= 0 && c.y() < nf.y()
         && c.z() >= 0 && c.z() < nf.z();
        if
        (
            idx < 0 || idx >= grid.nFaceIndex(d)
         || !inFaceBox
         || grid.faceIndex(d, c) != idx
         || grid.faceIndex(d, c.x(), c.y(), c.z()) != idx
         || faceLabels[idx] != facei
        )
        {
            ++fc.nBadTrip;
            if (fc.firstBad < 0) fc.firstBad = facei;
            continue;
        }

        fc.maxErrCf = max
        (
            fc.maxErrCf,
            errInH(grid.faceCentre(d, c), Cf[facei], h)
        );

        if
        (
            mag(mag(Sf[facei]) - faceArea) > tol*faceArea
         || mag(Sf[facei][d]) < (1 - tol)*mag(Sf[facei])
        )
        {
            ++fc.nBadArea;
        }

        if (!faceCellsAgree(mesh, grid, facei, c, ed))
        {
            ++fc.nBadCells;
        }
    }
    return fc;
}


//- Structured face -> mesh face of the faces normal to d; a face exists
//  where a cell is on at least one side of it
void gridToMeshFaces
(
    const fvMesh& mesh,
    const uniformGrid& grid,
    const direction d,
    label& nMapped,
    label& nBadMap,
    label& nMissing
)
{
    const labelVector ed(unitIJK(d));
    const labelList& faceLabels = grid.faceLabels(d);
    nMapped = 0;
    nBadMap = 0;
    nMissing = 0;
    forAll(faceLabels, idx)
    {
        const labelVector c(grid.faceIJK(d, idx));
        const bool cellNext =
            grid.cellLabel(c - ed) >= 0 || grid.cellLabel(c) >= 0;
        const label facei = faceLabels[idx];
        if (facei < 0)
        {
            if (cellNext) ++nMissing;
            continue;
        }
        ++nMapped;
        if
        (
            facei >= mesh.nFaces()
         || grid.faceDir(facei) != label(d)
         || grid.faceIndexOf(facei) != idx
         || !cellNext
        )
        {
            ++nBadMap;
        }
    }
}


//- All checks of the faces normal to the solved direction d, given the
//  number of mesh faces normal to it; returns the number of mapped faces
label checkFacesNormalTo
(
    const fvMesh& mesh,
    const uniformGrid& grid,
    const direction d,
    const label nNormal,
    const scalar tol
)
{
    const faceCounts fc(meshToGridFaces(mesh, grid, d, tol));
    label nMapped, nBadMap, nMissing;
    gridToMeshFaces(mesh, grid, d, nMapped, nBadMap, nMissing);

    const word dn(dirNames[d]);
    {
        OStringStream os;
        os  << "faces normal to " << dn << ": face label -> index -> "
            << "faceIJK -> face label round trip (" << fc.nFaces
            << " faces, " << fc.nBadTrip << " bad";
        if (fc.firstBad >= 0) os << ", first " << fc.firstBad;
        os  << ")";
        check(fc.nBadTrip == 0, os.str());
    }
    {
        OStringStream os;
        os  << "faces normal to " << dn << ": faceCentre equals mesh"
            << " Cf (max error " << fc.maxErrCf << " h), areas and"
            << " normals (" << fc.nBadArea << " bad)";
        check(fc.maxErrCf <= tol && fc.nBadArea == 0, os.str());
    }
    {
        OStringStream os;
        os  << "faces normal to " << dn << ": owner/neighbour are the"
            << " structured cells on either side (" << fc.nBadCells
            << " bad)";
        check(fc.nBadCells == 0, os.str());
    }
    {
        OStringStream os;
        os  << "faces normal to " << dn << ": structured map holds "
            << nMapped << " faces of " << grid.nFaceIndex(d)
            << " indices, " << nNormal << " mesh faces normal to "
            << dn << " (" << nBadMap << " bad, " << nMissing
            << " missing next to a cell)";
        check
        (
            nMapped == fc.nFaces && nMapped == nNormal
         && nBadMap == 0 && nMissing == 0,
            os.str()
        );
    }
    return nMapped;
}


//- For every solved direction the face addressing against the mesh; no
//  structured faces normal to the empty direction
void checkFaces(const fvMesh& mesh, const uniformGrid& grid, const scalar tol)
{
    const bitSet isEmptyFace(emptyPatchFaces(mesh));
    const label nEmptyFaces = isEmptyFace.count();
    const labelVector nNormal(facesNormalTo(mesh, isEmptyFace));

    checkFaceDirections(grid, isEmptyFace);

    label nMappedAll = 0;
    for (direction d = 0; d < 3; ++d)
    {
        if (grid.solved(d))
        {
            nMappedAll += checkFacesNormalTo(mesh, grid, d, nNormal[d], tol);
        }
        else
        {
            check
            (
                grid.faceLabels(d).empty(),
                std::string("no structured faces normal to the empty ")
              + "direction " + dirNames[d]
            );
        }
    }

    OStringStream os;
    os  << "mapped faces " << nMappedAll << " = mesh faces "
        << mesh.nFaces() << " - empty faces " << nEmptyFaces;
    check(nMappedAll == mesh.nFaces() - nEmptyFaces, os.str());
}


//- findCell against fvMesh::findCell on points in the bounding box; points
//  within tol of a grid plane may fall either side
void checkFindCellInside
(
    const fvMesh& mesh,
    const uniformGrid& grid,
    const pointField& pts,
    const scalar tol,
    const label seed
)
{
    label nInside = 0;
    label nMismatch = 0;
    label nAmbiguous = 0;
    label nBadIJK = 0;
    forAll(pts, i)
    {
        const label cm = mesh.findCell(pts[i]);
        const label cg = grid.findCell(pts[i]);
        if (cm >= 0) ++nInside;
        if (cm != cg)
        {
            if (nearGridPlane(grid, pts[i], tol))
            {
                ++nAmbiguous;
            }
            else
            {
                if (nMismatch < 5)
                {
                    Info<< "    mismatch at " << pts[i] << ": fvMesh "
                        << cm << " uniformGrid " << cg << endl;
                }
                ++nMismatch;
            }
        }
        if (cg >= 0 && grid.cellLabel(grid.whichIJK(pts[i])) != cg)
        {
            ++nBadIJK;
        }
    }
    OStringStream os;
    os  << "findCell agrees with fvMesh::findCell on " << pts.size()
        << " random points in the bounding box (" << nInside
        << " inside cells, " << nMismatch << " mismatches, "
        << nAmbiguous << " on faces, seed " << seed << ")";
    check(nMismatch == 0 && nBadIJK == 0 && nInside > 0, os.str());
}


//- findCell on points of a box 20% larger in every direction: outside the
//  mesh both must give -1
void checkFindCellOutside
(
    const fvMesh& mesh,
    const uniformGrid& grid,
    Random& rnd,
    const label nPoints,
    const scalar tol
)
{
    const boundBox& bb = mesh.bounds();
    const vector ext(0.2*bb.span());
    const point lo(bb.min() - ext);
    const vector span(bb.span() + 2*ext);
    const label nOut = max(label(1000), nPoints/10);
    label nOutside = 0;
    label nMismatch = 0;
    for (label i = 0; i < nOut; ++i)
    {
        const point p(lo + cmptMultiply(rnd.sample01<vector>(), span));
        const label cm = mesh.findCell(p);
        const label cg = grid.findCell(p);
        if (cm < 0) ++nOutside;
        if (cm != cg && !nearGridPlane(grid, p, tol)) ++nMismatch;
    }
    OStringStream os;
    os  << "findCell agrees with fvMesh::findCell on " << nOut
        << " points of a box 20% larger (" << nOutside
        << " outside the mesh, " << nMismatch << " mismatches)";
    check(nMismatch == 0 && nOutside > 0, os.str());
}


//- Build the octree of fvMesh::findCell (it is built on first use) and
//  report its construction time and shape: the cells per leaf decide the
//  cost of a lookup
void reportCellTree(fvMesh& mesh)
{
    mesh.clearOut();
    cpuTime cpu;
    clockTime wall;
    (void)mesh.cellTree();
    (void)mesh.tetBasePtIs();
    const double tc = cpu.elapsedCpuTime();
    const double tw = wall.elapsedTime();
    Info<< "benchmark: fvMesh cellTree construction cpu " << tc
        << " s wall " << tw << " s" << endl;

    const labelListList& leaves = mesh.cellTree().contents();
    label nLeaves = 0;
    label nEntries = 0;
    label maxLeaf = 0;
    forAll(leaves, leafi)
    {
        if (leaves[leafi].empty()) continue;
        ++nLeaves;
        nEntries += leaves[leafi].size();
        maxLeaf = max(maxLeaf, leaves[leafi].size());
    }
    Info<< "benchmark: fvMesh cellTree "
        << mesh.cellTree().nodes().size() << " nodes, " << nLeaves
        << " non-empty leaves, cells per leaf mean "
        << scalar(nEntries)/max(nLeaves, label(1))
        << " max " << maxLeaf << ", duplicity "
        << scalar(nEntries)/mesh.nCells() << endl;
}


//- Time both findCell methods on the same points and print their speed
//  ratio (reported, not a pass/fail timing); their checksums must agree
void benchmark
(
    const argList& args,
    fvMesh& mesh,
    const uniformGrid& grid,
    const pointField& pts
)
{
    const scalar minTime = args.getOrDefault<scalar>("benchTime", 1.0);
    const label minLoops = args.getOrDefault<label>("repeat", 1);

    Info<< nl << "benchmark: " << pts.size() << " points, "
        << mesh.nCells() << " cells, " << grid.nDim() << "D" << endl;

    // Keep the octree's construction out of the lookups
    reportCellTree(mesh);

    label nLoopsM, nLoopsG, sumM, sumG;
    double cpuM, wallM, cpuG, wallG;
    timeLookups
    (
        meshLookup{mesh}, pts, minLoops, minTime,
        nLoopsM, cpuM, wallM, sumM
    );
    timeLookups
    (
        gridLookup{grid}, pts, minLoops, minTime,
        nLoopsG, cpuG, wallG, sumG
    );

    const double nM = double(nLoopsM)*pts.size();
    const double nG = double(nLoopsG)*pts.size();
    const double perM = cpuM/nM;
    const double perG = cpuG/nG;

    Info<< "benchmark: fvMesh::findCell      loops " << nLoopsM
        << " cpu " << cpuM << " s wall " << wallM << " s, "
        << 1e9*perM << " ns/lookup (cpu), "
        << 1e9*wallM/nM << " ns/lookup (wall)" << nl
        << "benchmark: uniformGrid::findCell loops " << nLoopsG
        << " cpu " << cpuG << " s wall " << wallG << " s, "
        << 1e9*perG << " ns/lookup (cpu), "
        << 1e9*wallG/nG << " ns/lookup (wall)" << nl
        << "benchmark: speed ratio " << perM/perG << " (cpu), "
        << (wallM/nM)/(wallG/nG) << " (wall)" << endl;

    OStringStream os;
    os  << "benchmark lookups give the same cells (checksums " << sumM
        << " " << sumG << ")";
    check(sumM == sumG, os.str());
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Main Program  * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    addOptions();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const label nPoints = args.getOrDefault<label>("nPoints", 100000);
    const label seed = args.getOrDefault<label>("seed", 1234);
    const scalar tol = args.getOrDefault<scalar>("tol", 1e-9);

    const autoPtr<uniformGrid> gridPtr(constructGrid(mesh));
    if (!check(gridPtr.valid(), "construct uniformGrid"))
    {
        return finish();
    }
    const uniformGrid& grid = *gridPtr;
    const boundBox& bb = mesh.bounds();

    Info<< nl << "Mesh: " << mesh.nCells() << " cells, " << mesh.nFaces()
        << " faces, bounds " << bb << nl
        << "Grid: origin " << grid.origin() << " spacing " << grid.spacing()
        << " cells " << grid.globalN() << " (local " << grid.n() << " at "
        << grid.offset() << "), " << grid.nDim() << "D, empty direction "
        << (grid.emptyDir() < 0 ? "none" : dirNames[grid.emptyDir()])
        << nl << endl;

    checkGridBox(grid, bb, tol);
    checkDimensions(mesh, grid);
    if (args.found("emptyDir"))
    {
        checkEmptyDir(args.get<word>("emptyDir"), grid);
    }
    checkCells(mesh, grid, tol);
    checkCellMap(mesh, grid);
    checkFaces(mesh, grid, tol);

    // The same random points for the lookups and their benchmark
    Random rnd(seed);
    pointField pts(nPoints);
    forAll(pts, i)
    {
        pts[i] = bb.min() + cmptMultiply(rnd.sample01<vector>(), bb.span());
    }
    checkFindCellInside(mesh, grid, pts, tol, seed);
    checkFindCellOutside(mesh, grid, rnd, nPoints, tol);

    if (args.found("benchmark"))
    {
        benchmark(args, mesh, grid, pts);
    }

    return finish();
}


// ************************************************************************* //
