/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::latticeJitter

Description
    The seeding's jitter that leaves the kernel's deposit of the lattice as
    it is: water seeded at rest reads as the field it was seeded from, with
    its surface flat and its density uniform.

    A particle jittered on its own shifts its volume between the cell
    centres around it: the level set of the surface row then has bumps of
    a fraction of a cell, and still water starts to slosh (with jitter 0.5,
    as fast as a wave of those bumps). Instead the particles are moved in
    groups, one group per grid vertex: the lattice points of the 2^nDim
    cells around the vertex that lie in the quadrant (octant) of their cell
    next to it. Those points lie in one box between cell centres, where the
    multilinear hat kernel is a polynomial in 1, x, y, z, xy, yz, zx, xyz
    (in unit cell coordinates about the vertex); their deposit stays that
    of the lattice as long as the group keeps its centroid, its mixed
    second moments and its third moment xyz. The group is centrally
    symmetric with an isotropic second moment, so any linear map L = D R
    about the vertex (R a rotation, D a diagonal stretch) keeps them all:
    the odd moments vanish by symmetry, and L L^T = D^2 is diagonal.

    Each group gets its own random map: a rotation by up to jitter pi/4
    (in 2D about the empty direction, in 3D about a random axis) and
    stretches by up to jitter/2 along the grid axes, halved until no
    particle moves more than jitter/2 of its sub-cell along any axis (the
    bound of a particle jittered on its own, which keeps it in its
    sub-cell). Only groups of whole, uncut cells seeded full are moved:
    next to the surface, a wall, a solid, a missing cell or a partly
    filled cell the particles stay on the lattice, where the reference
    filling (freeSurface) and the seeded surface are the lattice's.

SourceFiles
    latticeJitter.C

\*---------------------------------------------------------------------------*/

#ifndef latticeJitter_H
#define latticeJitter_H

#include "uniformGrid.H"
#include "tensor.H"
#include "Random.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class latticeJitter Declaration
\*---------------------------------------------------------------------------*/

class latticeJitter
{
    // Private Data

        const uniformGrid& grid_;

        //- Rows of the lattice per cell
        label m_;

        //- Jitter fraction of the sub-cell size
        scalar jitter_;

        //- Vertices per direction (one in the empty direction)
        labelVector nVertices_;

        //- The map of each vertex's group in unit cell coordinates about
        //  the vertex (identity where the group stays on the lattice)
        List<tensor> map_;

        //- Groups moved
        label nMoved_;


    // Private Member Functions

        //- Structured index of a vertex
        label vertexIndex(const labelVector& v) const;

        //- Whether all cells around vertex v are seeded full
        bool complete(const labelVector& v, const List<bool>& full) const;

        //- The lattice points of a group (unit cell coordinates about its
        //  vertex)
        List<vector> groupPoints() const;

        //- A random map D R of the group, its amplitude halved until the
        //  group's points stay within the bound
        tensor randomMap(Random& rnd, const List<vector>& points) const;


public:

    // Static Data

        //- Largest rotation at jitter 1: a particle next to the vertex
        //  turned by more would leave its quadrant
        static const scalar maxAngle;

        //- Largest stretch at jitter 1, relative
        static const scalar maxStretch;

        //- Halvings of a map's amplitude before its group is left on the
        //  lattice
        static const label maxHalvings;


    // Constructors

        //- Draw the maps of the vertices whose cells are all full (full:
        //  per structured cell, seeded with the whole lattice, uncut)
        latticeJitter
        (
            const uniformGrid& grid,
            const label rowsPerCell,
            const scalar jitter,
            const List<bool>& full,
            Random& rnd
        );


    // Member Functions

        //- The position in the unit cell of lattice point s of cell ijk
        point position(const labelVector& ijk, const point& s) const;

        //- Groups moved off the lattice
        label nMoved() const { return nMoved_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
