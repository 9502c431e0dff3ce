/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::planarRegion

Description
    A region of the plane bounded by closed loops of straight edges (outer
    loops counter-clockwise, holes clockwise), with the exact measures the
    cut cells need:

      - area(lo, hi):      area of the region inside an axis-aligned
                           rectangle (Sutherland-Hodgman clipping of each
                           loop against the convex rectangle keeps its
                           winding number inside it, so the signed areas of
                           the clipped loops add up to the covered area);
      - length(...):       length of an axis-aligned segment inside the
                           region (crossings sorted, each piece classified
                           at its midpoint);
      - inside(p):         winding number > 0;
      - distance(p, n):    signed distance to the edges, negative inside,
                           and the unit normal pointing out of the region.

    Points on the boundary count as inside (the region is closed): a face
    that lies on a solid's edge is closed, as it is for a box.

SourceFiles
    planarRegion.C

\*---------------------------------------------------------------------------*/

#ifndef planarRegion_H
#define planarRegion_H

#include "vector2D.H"
#include "DynamicList.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class planarRegion Declaration
\*---------------------------------------------------------------------------*/

class planarRegion
{
    // Private Data

        //- The loops
        List<List<vector2D>> loops_;

        //- Bounding rectangle
        vector2D lo_;
        vector2D hi_;

        //- Distance under which a point counts as on the boundary
        scalar onTol_;

        //- Scratch for clipping and crossings (no allocation per query)
        mutable DynamicList<vector2D> clipA_;
        mutable DynamicList<vector2D> clipB_;
        mutable DynamicList<scalar> cuts_;


    // Private Member Functions

        //- Bounding rectangle and tolerance of the loops
        void calcBounds();

        //- Winding number of p
        label winding(const vector2D& p) const;

        //- Distance from p to the nearest edge, and the nearest point
        scalar nearest(const vector2D& p, vector2D& q, vector2D& t) const;


public:

    // Constructors

        //- Null region
        planarRegion();

        //- From loops; each is oriented so that the region has positive
        //  area (a single loop becomes counter-clockwise; several keep
        //  their relative orientation, flipped together if their total
        //  area is negative)
        explicit planarRegion(const List<List<vector2D>>& loops);


    // Member Functions

        //- Signed area of a loop (positive counter-clockwise)
        static scalar signedArea(const UList<vector2D>& loop);

        const List<List<vector2D>>& loops() const { return loops_; }

        //- Lower and upper corners of the bounding rectangle
        const vector2D& lo() const { return lo_; }
        const vector2D& hi() const { return hi_; }

        //- Area of the region
        scalar area() const;

        //- Area of the region inside the rectangle [lo, hi]
        scalar area(const vector2D& lo, const vector2D& hi) const;

        //- Length inside the region of the segment along component c
        //  (0 or 1) from a to b at the other component's value s
        scalar length
        (
            const label c,
            const scalar a,
            const scalar b,
            const scalar s
        ) const;

        //- Is p inside or on the boundary?
        bool inside(const vector2D& p) const;

        //- Signed distance (negative inside) and outward unit normal
        scalar distance(const vector2D& p, vector2D& n) const;

        //- Do two edges of the loops cross (other than at the vertex that
        //  adjacent edges share)? Sets the two edges' first vertices
        bool selfIntersects(label& loopi, label& edgei) const;

        //- Shift by d
        void translate(const vector2D& d);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
