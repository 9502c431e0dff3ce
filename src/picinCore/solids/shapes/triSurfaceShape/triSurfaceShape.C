/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "triSurfaceShape.H"
#include "Time.H"
#include "orientedSurface.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidShapes
{
    defineTypeNameAndDebug(triSurfaceShape, 0);
    addToRunTimeSelectionTable(solidShape, triSurfaceShape, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::solidShapes::triSurfaceShape::checkClosed
(
    const triSurface& surf,
    const dictionary& dict
) const
{
    const labelListList& ef = surf.edgeFaces();
    label nOpen = 0, first = -1;
    forAll(ef, edgei)
    {
        if (ef[edgei].size() != 2)
        {
            if (first < 0) first = edgei;
            ++nOpen;
        }
    }
    if (nOpen)
    {
        const edge& e = surf.edges()[first];
        FatalIOErrorInFunction(dict)
            << "solid " << name_ << ": the surface " << dict.get<fileName>("file")
            << " is not closed: " << nOpen << " of its " << ef.size()
            << " edges do not have exactly two triangles, the first from "
            << surf.localPoints()[e.start()] << " to "
            << surf.localPoints()[e.end()] << nl
            << "    A solid needs a closed surface (in gmsh: mesh every"
            << " surface of the volume, e.g. an extruded section with its"
            << " front and back)" << exit(FatalIOError);
    }
}


void Foam::solidShapes::triSurfaceShape::crossings
(
    const triSurface& surf,
    const scalar z0,
    List<vector2D>& xp,
    List<bool>& crosses
) const
{
    const pointField& pts = surf.localPoints();
    const edgeList& edges = surf.edges();
    const label e = axis_;

    // The side of each point (a point on the plane counts as below, so
    // every crossing edge has one end strictly above)
    List<bool> above(pts.size());
    forAll(pts, i) above[i] = pts[i][e] > z0;

    // The crossing point of each edge, once, so that the two triangles of
    // an edge give the same point
    xp.setSize(edges.size());
    crosses = List<bool>(edges.size(), false);
    forAll(edges, edgei)
    {
        const edge& ed = edges[edgei];
        if (above[ed.start()] == above[ed.end()]) continue;
        const point& p = pts[ed.start()];
        const point& q = pts[ed.end()];
        const scalar t = (z0 - p[e])/(q[e] - p[e]);
        xp[edgei] = project(p + t*(q - p));
        crosses[edgei] = true;
    }
}


Foam::List<Foam::labelPair> Foam::solidShapes::triSurfaceShape::joinCrossings
(
    const triSurface& surf,
    const List<bool>& crosses,
    const dictionary& dict
) const
{
    // Each cut triangle joins its two crossing edges; on a closed surface
    // every crossing edge is joined to two others, and the joins form
    // closed outlines (whatever the orientation of the triangles)
    const labelListList& fe = surf.faceEdges();
    List<labelPair> adj(crosses.size(), labelPair(-1, -1));
    auto join = [&](const label a, const label b) -> bool
    {
        if (adj[a].first() < 0) adj[a].first() = b;
        else if (adj[a].second() < 0) adj[a].second() = b;
        else return false;
        return true;
    };
    forAll(fe, facei)
    {
        label e1 = -1, e2 = -1;
        for (const label edgei : fe[facei])
        {
            if (!crosses[edgei]) continue;
            if (e1 < 0) e1 = edgei;
            else e2 = edgei;
        }
        if (e1 < 0 || e2 < 0) continue;
        if (!join(e1, e2) || !join(e2, e1))
        {
            FatalIOErrorInFunction(dict)
                << "solid " << name_ << ": the surface is not a closed"
                << " manifold where the mesh's mid-plane cuts it, near "
                << surf.localPoints()[surf.edges()[e1].start()]
                << exit(FatalIOError);
        }
    }
    return adj;
}


Foam::DynamicList<Foam::List<Foam::vector2D>>
Foam::solidShapes::triSurfaceShape::walkOutlines
(
    const List<vector2D>& xp,
    const List<bool>& crosses,
    const List<labelPair>& adj,
    const dictionary& dict
) const
{
    DynamicList<List<vector2D>> loops;
    List<bool> used(adj.size(), false);
    forAll(adj, start)
    {
        if (!crosses[start] || used[start]) continue;
        DynamicList<vector2D> loop;
        label prev = -1, edgei = start;
        while (edgei >= 0 && !used[edgei])
        {
            used[edgei] = true;
            loop.append(xp[edgei]);
            const labelPair& nb = adj[edgei];
            const label nxt = (nb.first() != prev) ? nb.first() : nb.second();
            prev = edgei;
            edgei = nxt;
        }
        if (edgei != start)
        {
            FatalIOErrorInFunction(dict)
                << "solid " << name_ << ": the section of the surface by the"
                << " mesh's mid-plane is not a closed outline near ("
                << loop.last().x() << " " << loop.last().y() << ")" << nl
                << "    Check that the surface is closed" << exit(FatalIOError);
        }
        if (loop.size() >= 3) loops.append(loop);
    }
    return loops;
}


void Foam::solidShapes::triSurfaceShape::orientOutlines
(
    UList<List<vector2D>>& loops
)
{
    // Outer outlines counter-clockwise, holes (inside an odd number of
    // other outlines) clockwise
    forAll(loops, li)
    {
        label depth = 0;
        forAll(loops, lj)
        {
            if (lj == li) continue;
            const planarRegion other(List<List<vector2D>>(1, loops[lj]));
            if (other.inside(loops[li][0])) ++depth;
        }
        const bool ccw = planarRegion::signedArea(loops[li]) > 0;
        const bool wantCcw = (depth % 2 == 0);
        if (ccw != wantCcw)
        {
            List<vector2D>& L = loops[li];
            List<vector2D> r(L.size());
            forAll(L, i) r[i] = L[L.size() - 1 - i];
            L.transfer(r);
        }
    }
}


Foam::List<Foam::List<Foam::vector2D>>
Foam::solidShapes::triSurfaceShape::slice
(
    const triSurface& surf,
    const scalar z0,
    const dictionary& dict
) const
{
    List<vector2D> xp;
    List<bool> crosses;
    crossings(surf, z0, xp, crosses);
    const List<labelPair> adj = joinCrossings(surf, crosses, dict);
    DynamicList<List<vector2D>> loops = walkOutlines(xp, crosses, adj, dict);
    orientOutlines(loops);
    return List<List<vector2D>>(std::move(loops));
}


Foam::scalar Foam::solidShapes::triSurfaceShape::sampledFraction
(
    const boundBox& bb,
    const label d
) const
{
    const label r = resolution_;
    labelVector n(r, r, r);
    if (d >= 0) n[d] = 1;
    for (direction k = 0; k < 3; ++k)
    {
        if (!grid_.solved(k)) n[k] = 1;
    }
    pointField samples(n.x()*n.y()*n.z());
    const vector span(bb.span());
    label s = 0;
    for (label k = 0; k < n.z(); ++k)
    {
        for (label j = 0; j < n.y(); ++j)
        {
            for (label i = 0; i < n.x(); ++i)
            {
                const vector f((i + 0.5)/n.x(), (j + 0.5)/n.y(), (k + 0.5)/n.z());
                samples[s++] = toReference(bb.min() + cmptMultiply(f, span));
            }
        }
    }
    const boolList in(search_->calcInside(samples));
    label nIn = 0;
    for (const bool b : in) if (b) ++nIn;
    return scalar(nIn)/samples.size();
}


Foam::fileName Foam::solidShapes::triSurfaceShape::surfaceFile
(
    const word& name,
    const dictionaryReader& dict,
    const uniformGrid& grid
)
{
    fileName file(dict.get<fileName>("file"));
    file.expand();
    if (!file.isAbsolute())
    {
        file = grid.mesh().time().constant()/"triSurface"/file;
    }
    if (!isFile(file))
    {
        FatalIOErrorInFunction(dict)
            << "solid " << name << ": file " << dict.get<fileName>("file")
            << " not found (looked for " << file << ")" << nl
            << "    Put the surface in constant/triSurface, or give an"
            << " absolute path" << exit(FatalIOError);
    }
    return file;
}


void Foam::solidShapes::triSurfaceShape::build
(
    autoPtr<triSurface>& surf,
    const dictionary& dict,
    const string& file
)
{
    if (resolution_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "solid " << name_ << ": resolution " << resolution_
            << " must be at least 1" << exit(FatalIOError);
    }
    if (surf->empty())
    {
        FatalIOErrorInFunction(dict)
            << "solid " << name_ << ": the surface " << file
            << " has no triangles" << exit(FatalIOError);
    }
    checkClosed(surf(), dict);
    bb_ = boundBox(surf->localPoints());
    bbTurned_ = bb_;

    if (grid_.nDim() == 2)
    {
        setAxis(grid_.emptyDir());
        const scalar z0 =
            grid_.localOrigin()[axis_] + 0.5*grid_.spacing()[axis_];
        const List<List<vector2D>> loops(slice(surf(), z0, dict));
        if (loops.empty())
        {
            FatalIOErrorInFunction(dict)
                << "solid " << name_ << ": the surface " << file
                << " does not reach the mid-plane "
                << vector::componentNames[axis_] << " = " << z0
                << " of this 2D mesh (its bounds " << bb_ << ")" << nl
                << "    Extrude the section across the mesh's thickness"
                << exit(FatalIOError);
        }
        region_ = planarRegion(loops);
        checkRegion(dict);
        Info<< "solid " << name_ << ": section of " << file << " has "
            << loops.size() << " outline(s), area " << region_.area() << endl;
    }
    else
    {
        // Normals out of the solid: the inside test counts on them
        orientedSurface::orient(surf(), bb_.max() + bb_.span(), true);
        surface_ = std::move(surf);
        search_.reset(new triSurfaceSearch(surface_()));
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidShapes::triSurfaceShape::triSurfaceShape
(
    const word& name,
    const triSurface& surf,
    const dictionaryReader& dict,
    const uniformGrid& grid,
    const string& description
)
:
    planarSolid(name, grid),
    resolution_(dict.getOrDefault<label>("resolution", 8)),
    R_(tensor::I),
    pivot_(Zero),
    turned_(false)
{
    autoPtr<triSurface> s(new triSurface(surf));
    build(s, dict, description);
}


Foam::solidShapes::triSurfaceShape::triSurfaceShape
(
    const word& name,
    const dictionaryReader& dict,
    const uniformGrid& grid
)
:
    triSurfaceShape
    (
        name,
        triSurface(surfaceFile(name, dict, grid)),
        dict,
        grid,
        surfaceFile(name, dict, grid).name()
    )
{}


Foam::solidShapes::triSurfaceShape::triSurfaceShape
(
    const word& name,
    const triSurface& surf,
    const dictionaryReader& dict,
    const uniformGrid& grid
)
:
    triSurfaceShape(name, surf, dict, grid, "the surface of " + name)
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::boundBox Foam::solidShapes::triSurfaceShape::localBounds() const
{
    return grid_.nDim() == 2 ? planarSolid::localBounds() : bbTurned_;
}


Foam::scalar Foam::solidShapes::triSurfaceShape::localSolidFraction
(
    const boundBox& cell
) const
{
    if (grid_.nDim() == 2)
    {
        return planarSolid::localSolidFraction(cell);
    }
    if (!cell.overlaps(bbTurned_)) return 0;
    // nearest() searches within half the span: the cell's half diagonal
    const point c(toReference(cell.centre()));
    const pointIndexHit hit(search_->nearest(c, cell.span()));
    if (!hit.hit())
    {
        // The surface is farther than the cell's half span: wholly in or out
        return search_->calcInside(pointField(1, c))[0] ? 1 : 0;
    }
    return sampledFraction(cell, -1);
}


Foam::scalar Foam::solidShapes::triSurfaceShape::localFaceSolidFraction
(
    const direction d,
    const boundBox& face
) const
{
    if (grid_.nDim() == 2)
    {
        return planarSolid::localFaceSolidFraction(d, face);
    }
    if (!face.overlaps(bbTurned_)) return 0;
    const point c(toReference(face.centre()));
    const pointIndexHit hit(search_->nearest(c, face.span()));
    if (!hit.hit())
    {
        return search_->calcInside(pointField(1, c))[0] ? 1 : 0;
    }
    return sampledFraction(face, d);
}


Foam::scalar Foam::solidShapes::triSurfaceShape::localDistance
(
    const point& p,
    vector& n
) const
{
    if (grid_.nDim() == 2)
    {
        return planarSolid::localDistance(p, n);
    }
    const point q(toReference(p));
    // Within the distance to the bounds' centre and their diagonal (the
    // search radius is half the span's length): the
    // nearest point of the surface is within that of any point
    const scalar reach = mag(q - bb_.centre()) + bb_.mag();
    const pointIndexHit hit(search_->nearest(q, 2*reach*vector::one));
    const bool in = search_->calcInside(pointField(1, q))[0];
    const vector d(q - hit.hitPoint());
    const scalar dist = mag(d);
    if (dist > VSMALL)
    {
        n = (in ? -1.0 : 1.0)*d/dist;
    }
    else
    {
        n = surface_->faceNormals()[hit.index()];
    }
    if (turned_) n = R_ & n;
    return in ? -dist : dist;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::solidShapes::triSurfaceShape::setOrientation
(
    const tensor& R,
    const point& pivot
)
{
    if (grid_.nDim() == 2)
    {
        planarSolid::setOrientation(R, pivot);
        return;
    }
    if (R == R_ && pivot == pivot_)
    {
        return;   // placed every step: the bounds only when it turns
    }
    R_ = R;
    pivot_ = pivot;
    turned_ = mag(R - tensor::I) > 0;
    // The bounds of the turned surface: its points turned
    const pointField& pts = surface_->localPoints();
    bbTurned_ = boundBox::invertedBox;
    for (const point& x : pts)
    {
        bbTurned_.add(pivot + (R & (x - pivot)));
    }
}


// ************************************************************************* //
