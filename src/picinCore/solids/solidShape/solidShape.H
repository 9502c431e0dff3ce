/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::solidShape

Description
    The shape of one solid in the uniform grid, run-time selected by its
    'type': what the cut cells need to know of it, in its current placement.

      - solidFraction(cell):  solid volume fraction of an axis-aligned cell
                              box (in 2D the area fraction in the solved
                              plane),
      - faceSolidFraction(d, face): solid area fraction of a face normal to
                              d (in 2D a length fraction),
      - distance(p, n):       signed distance, negative inside, with the
                              unit normal pointing out of the solid,
      - bounds():             a box that holds the solid.

    Points on the solid's boundary belong to the solid, so a face lying on
    a solid's side is closed.

    A solid moves rigidly by translation (setPlacement); the shape keeps its
    reference geometry and evaluates points relative to the placement, so
    the exact fractions stay exact when it moves. Shapes whose section is a
    planar region (polygon, triSurface in 2D) also rotate about the
    extrusion axis (setRotation, for the rigid bodies' pitch): the section
    is rebuilt from its reference outline, so its fractions stay exact. In
    3D a triSurface turns by any rotation (setOrientation, for the rigid
    bodies' roll, pitch and yaw): its sampled fractions are taken at the
    sample points turned back into the surface's reference frame.

    Shapes (type):
    \table
        Type         | Description                          | Fractions
        box          | axis-aligned box min/max             | exact
        polygon      | 2D polygon, extruded along an axis in 3D | exact
        plane        | half-space behind an axis-aligned plane | exact
        triSurface   | closed STL/OBJ surface in constant/triSurface | exact in 2D, sampled in 3D
    \endtable

SourceFiles
    solidShape.C

\*---------------------------------------------------------------------------*/

#ifndef solidShape_H
#define solidShape_H

#include "uniformGrid.H"
#include "boundBox.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "tensor.H"
#include "dictionaryReader.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class solidShape Declaration
\*---------------------------------------------------------------------------*/

class solidShape
{
protected:

    // Protected Data

        //- Name of the solid (its dictionary's name)
        word name_;

        //- The grid
        const uniformGrid& grid_;

        //- Displacement from the reference placement
        vector offset_;


    // Protected Member Functions

        //- Reference-frame versions of the queries (offset removed)
        virtual boundBox localBounds() const = 0;
        virtual scalar localSolidFraction(const boundBox& cell) const = 0;
        virtual scalar localFaceSolidFraction
        (
            const direction d,
            const boundBox& face
        ) const = 0;
        virtual scalar localDistance(const point& p, vector& n) const = 0;

        //- The solved directions of the grid other than e (the plane of a
        //  2D region), in order
        void planeAxes(const label e, label& a, label& b) const;


public:

    //- Runtime type information
    TypeName("solidShape");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            solidShape,
            dictionary,
            (
                const word& name,
                const dictionaryReader& dict,
                const uniformGrid& grid
            ),
            (name, dict, grid)
        );


    // Constructors

        solidShape(const word& name, const uniformGrid& grid);

        solidShape(const solidShape&) = delete;
        void operator=(const solidShape&) = delete;


    // Selectors

        //- The shape of dictionary dict (entry type); FatalIOError naming
        //  dict for an unknown type. The owner of dict warns about the
        //  entries nothing read (dictionaryReader::warn)
        static autoPtr<solidShape> New
        (
            const word& name,
            const dictionaryReader& dict,
            const uniformGrid& grid
        );


    //- Destructor
    virtual ~solidShape() = default;


    // Member Functions

        const word& name() const { return name_; }

        //- Displacement from the reference placement
        const vector& offset() const { return offset_; }

        //- Move to a displacement from the reference placement
        void setPlacement(const vector& offset) { offset_ = offset; }

        //- Can the shape rotate (setRotation)?
        virtual bool canRotate() const { return false; }

        //- Rotate the reference geometry by angle (radians) about the
        //  extrusion axis through pivot (reference coordinates), from the
        //  first section axis towards the second; FatalError for a shape
        //  that cannot rotate
        virtual void setRotation(const scalar angle, const point& pivot);

        //- Turn the reference geometry by the rotation tensor R about
        //  pivot (reference coordinates): a point x of the shape as given
        //  goes to pivot + (R & (x - pivot)), then the placement's offset.
        //  3D shapes that turn override it (triSurface); the default
        //  takes a rotation about the extrusion axis of a 2D grid to
        //  setRotation and refuses any other (FatalError)
        virtual void setOrientation(const tensor& R, const point& pivot);

        //- A box holding the solid (may reach beyond the grid)
        boundBox bounds() const;

        //- Solid volume fraction of the axis-aligned cell box
        scalar solidFraction(const boundBox& cell) const;

        //- Solid area fraction of the face box (degenerate in d)
        scalar faceSolidFraction(const direction d, const boundBox& face) const;

        //- Signed distance (negative inside), unit normal out of the solid
        scalar distance(const point& p, vector& n) const;

        //- Is p inside the solid or on its boundary?
        bool inside(const point& p) const
        {
            vector n;
            return distance(p, n) <= 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
