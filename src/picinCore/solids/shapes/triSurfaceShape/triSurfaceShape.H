/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::solidShapes::triSurfaceShape

Description
    A solid bounded by a closed triangulated surface (STL, OBJ, or any
    format OpenFOAM's triSurface reads), for instance written by gmsh from
    a .geo file: `gmsh -2 bar.geo -o constant/triSurface/bar.stl`.

    In 2D the surface is cut by the mid-plane of the mesh slab; the section
    is a planarRegion and the fractions are exact, the same as those of a
    polygon with the section's corners. In 3D the fractions are sampled on
    resolution^3 points per cut cell (resolution^2 per cut face), through
    OpenFOAM's triSurfaceSearch; cells and faces farther from the surface
    than their half diagonal are wholly in or out. The error of a sampled
    fraction is of order 1/resolution of the cut cell's, and falls with
    resolution.

    The surface must be closed: every edge shared by two triangles.

    In 3D the surface turns as a whole (setOrientation, a moving body's
    roll, pitch and yaw): the queries turn their points back into the frame
    of the surface as given, so the search structure is built once.

Usage
    \table
        Property   | Description                          | Required | Default
        type       | triSurface                           | yes      |
        file       | surface file, in constant/triSurface unless absolute | yes |
        resolution | samples per direction per cut cell (3D) | no    | 8
    \endtable

    \verbatim
    bar { type triSurface; file "bar.stl"; }
    \endverbatim

SourceFiles
    triSurfaceShape.C

\*---------------------------------------------------------------------------*/

#ifndef solidShapes_triSurfaceShape_H
#define solidShapes_triSurfaceShape_H

#include "planarSolid.H"
#include "triSurface.H"
#include "triSurfaceSearch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidShapes
{

/*---------------------------------------------------------------------------*\
                       Class triSurfaceShape Declaration
\*---------------------------------------------------------------------------*/

class triSurfaceShape
:
    public planarSolid
{
    // Private Data

        //- The surface (kept in 3D)
        autoPtr<triSurface> surface_;

        //- Search structure (3D)
        autoPtr<triSurfaceSearch> search_;

        //- Bounds of the surface
        boundBox bb_;

        //- Samples per direction per cut cell (3D)
        label resolution_;

        //- 3D: the rotation about pivot_ that turns the surface as given
        //  into its current orientation (setOrientation), whether it is
        //  other than the identity, and the bounds of the turned surface
        tensor R_;
        point pivot_;
        bool turned_;
        boundBox bbTurned_;


    // Private Member Functions

        //- The surface file of dict's entry file (constant/triSurface
        //  unless absolute); FatalIOError naming dict if it is missing
        static fileName surfaceFile
        (
            const word& name,
            const dictionaryReader& dict,
            const uniformGrid& grid
        );

        //- The shape of surf (2D: its section; 3D: the surface and its
        //  search structure), checked; file names it in messages
        void build
        (
            autoPtr<triSurface>& surf,
            const dictionary& dict,
            const string& file
        );

        //- A point of the turned surface (reference coordinates) in the
        //  frame of the surface as given
        point toReference(const point& p) const
        {
            return turned_ ? pivot_ + ((p - pivot_) & R_) : p;
        }

        //- FatalIOError naming dict unless every edge has two triangles
        void checkClosed(const triSurface& surf, const dictionary& dict) const;

        //- The crossing point (projected) of each edge of surf that
        //  crosses the plane x_e = z0, and which edges cross
        void crossings
        (
            const triSurface& surf,
            const scalar z0,
            List<vector2D>& xp,
            List<bool>& crosses
        ) const;

        //- The two crossing edges each crossing edge is joined to through
        //  its cut triangles; FatalIOError naming dict unless two
        List<labelPair> joinCrossings
        (
            const triSurface& surf,
            const List<bool>& crosses,
            const dictionary& dict
        ) const;

        //- The closed outlines the joins form; FatalIOError naming dict
        //  for an open one
        DynamicList<List<vector2D>> walkOutlines
        (
            const List<vector2D>& xp,
            const List<bool>& crosses,
            const List<labelPair>& adj,
            const dictionary& dict
        ) const;

        //- Outer outlines counter-clockwise, holes clockwise
        static void orientOutlines(UList<List<vector2D>>& loops);

        //- The loops of the surface's section by the plane x_e = z0
        List<List<vector2D>> slice
        (
            const triSurface& surf,
            const scalar z0,
            const dictionary& dict
        ) const;

        //- Fraction of the samples of box bb (degenerate in d, or not if
        //  d < 0) inside the surface
        scalar sampledFraction(const boundBox& bb, const label d) const;


protected:

    // Protected Member Functions

        virtual boundBox localBounds() const;
        virtual scalar localSolidFraction(const boundBox& cell) const;
        virtual scalar localFaceSolidFraction
        (
            const direction d,
            const boundBox& face
        ) const;
        virtual scalar localDistance(const point& p, vector& n) const;


        //- From surf, named in messages by description
        triSurfaceShape
        (
            const word& name,
            const triSurface& surf,
            const dictionaryReader& dict,
            const uniformGrid& grid,
            const string& description
        );


public:

    //- Runtime type information
    TypeName("triSurface");


    // Constructors

        //- From the dictionary: the surface of entry file
        triSurfaceShape
        (
            const word& name,
            const dictionaryReader& dict,
            const uniformGrid& grid
        );

        //- From a surface in memory (dict for resolution and messages)
        triSurfaceShape
        (
            const word& name,
            const triSurface& surf,
            const dictionaryReader& dict,
            const uniformGrid& grid
        );


    //- Destructor
    virtual ~triSurfaceShape() = default;


    // Member Functions


        //- 2D about the extrusion axis, 3D any rotation
        virtual bool canRotate() const { return true; }

        //- 3D: turn the surface (the sampled fractions are those of the
        //  sample points turned back); 2D: about the extrusion axis
        virtual void setOrientation(const tensor& R, const point& pivot);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidShapes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
