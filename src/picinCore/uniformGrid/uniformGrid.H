/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::uniformGrid

Description
    O(1) structured addressing of an fvMesh that forms one uniform,
    axis-aligned Cartesian grid (any number of blockMesh blocks, regions
    may be left out).

    Cells are numbered by (i,j,k) in a box of n cells per direction, with
    structured index c = i + n.x()*(j + n.y()*k). Faces normal to direction d
    are numbered by the (i,j,k) of the cell on their high side, in a box of
    n + e_d faces, so face (i,j,k) of direction d lies at
        x_d = origin_d + i_d h_d,  x_e = origin_e + (i_e + 1/2) h_e  (e != d).
    This is the staggered MAC grid: a face of direction d carries the d
    component of velocity.

    A 2D mesh is one cell thick with empty patches normal to one axis
    (any of the three); that direction is not solved and has n = 1.

    A mesh that is not uniform or not axis-aligned is refused with a
    FatalError that names the direction and the sizes found; so are wedge
    patches and coupled patches other than processor boundaries (cyclic,
    cyclicAMI, ...: every boundary is a wall or open for picinFoam, see
    boundaryConditions.H).

    Parallel: on a decomposed mesh each processor addresses the box of its
    own cells inside the global grid: origin(), spacing() and globalN() are
    global, offset() is the (i,j,k) of the local box in the global one, and
    faces on processor patches are boundary faces of the local box.

SourceFiles
    uniformGrid.C

\*---------------------------------------------------------------------------*/

#ifndef uniformGrid_H
#define uniformGrid_H

#include "fvMesh.H"
#include "labelVector.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class dictionaryReader;

/*---------------------------------------------------------------------------*\
                         Class uniformGrid Declaration
\*---------------------------------------------------------------------------*/

class uniformGrid
{
    // Private Data

        //- The mesh
        const fvMesh& mesh_;

        //- Relative tolerance on lengths
        scalar tol_;

        //- Lower corner of the global grid
        point origin_;

        //- Cell size per direction
        vector h_;

        //- 1/h per direction
        vector rh_;

        //- Cells per direction in the global grid
        labelVector globalN_;

        //- (i,j,k) of the local box's lower corner in the global grid
        labelVector offset_;

        //- Cells per direction in the local box
        labelVector n_;

        //- Solved directions (1) and the empty one (0)
        FixedList<bool, 3> solved_;

        //- Number of solved directions (2 or 3)
        label nDim_;

        //- The empty direction, -1 in 3D
        label emptyDir_;

        //- Structured cell index -> cell label (-1: no cell there)
        labelList cellLabel_;

        //- Cell label -> structured cell index
        labelList cellIndex_;

        //- Per direction: structured face index -> mesh face label (-1: none)
        FixedList<labelList, 3> faceLabel_;

        //- Mesh face label -> direction (-1 for faces of empty patches)
        List<signed char> faceDir_;

        //- Mesh face label -> structured face index in its direction
        labelList faceIndex_;


    // Private Member Functions

        //- Find origin, spacing and counts; refuse non-uniform meshes
        void calcGeometry();

        //- Refuse faces not normal to an axis
        void checkAxisAligned() const;

        //- The empty direction (2D), refusing wedge and cyclic patches
        void calcEmptyDirection();

        //- The uniform spacing per direction; refuse graded meshes
        void calcSpacing();

        //- Origin and cell counts of the global grid
        void calcGlobalBox();

        //- The local box (this processor's cells) in the global grid
        void calcLocalBox();

        //- Fill the cell and face maps
        void calcAddressing();

        //- No copy construct
        uniformGrid(const uniformGrid&) = delete;

        //- No copy assignment
        void operator=(const uniformGrid&) = delete;


public:

    //- Runtime type information
    ClassName("uniformGrid");


    // Constructors

        //- Construct from mesh; FatalError when the mesh is not a uniform
        //  axis-aligned Cartesian grid
        explicit uniformGrid(const fvMesh& mesh, const scalar tol = 1e-6);


    // Member Functions

        // Geometry

            const fvMesh& mesh() const { return mesh_; }

            //- Lower corner of the global grid
            const point& origin() const { return origin_; }

            //- Cell sizes
            const vector& spacing() const { return h_; }

            //- Inverse cell sizes
            const vector& rSpacing() const { return rh_; }

            //- Cells per direction, global grid
            const labelVector& globalN() const { return globalN_; }

            //- Local box lower corner in global (i,j,k)
            const labelVector& offset() const { return offset_; }

            //- Cells per direction, local box
            const labelVector& n() const { return n_; }

            //- Is direction d solved (not the empty direction)?
            bool solved(const direction d) const { return solved_[d]; }

            //- 2 or 3
            label nDim() const { return nDim_; }

            //- Empty direction or -1
            label emptyDir() const { return emptyDir_; }

            //- Volume of one cell
            scalar cellVolume() const { return h_.x()*h_.y()*h_.z(); }

            //- Lower corner of the local box
            point localOrigin() const
            {
                return origin_ + cmptMultiply(vector(offset_), h_);
            }


        // Cells

            //- Number of structured cells in the local box
            label nIndex() const { return n_.x()*n_.y()*n_.z(); }

            //- Structured index of (i,j,k) (local box)
            label index(const label i, const label j, const label k) const
            {
                return i + n_.x()*(j + n_.y()*k);
            }

            label index(const labelVector& ijk) const
            {
                return index(ijk.x(), ijk.y(), ijk.z());
            }

            //- Step of the structured cell index along direction d
            label cellStride(const direction d) const
            {
                return d == 0 ? 1 : (d == 1 ? n_.x() : n_.x()*n_.y());
            }

            //- (i,j,k) of a structured cell index
            labelVector ijk(const label idx) const
            {
                const label nxy = n_.x()*n_.y();
                const label k = idx/nxy;
                const label r = idx - k*nxy;
                return labelVector(r % n_.x(), r/n_.x(), k);
            }

            //- Is (i,j,k) inside the local box?
            bool inBox(const labelVector& c) const
            {
                return
                    c.x() >= 0 && c.x() < n_.x()
                 && c.y() >= 0 && c.y() < n_.y()
                 && c.z() >= 0 && c.z() < n_.z();
            }

            //- Cell label of a structured index (-1: no cell)
            label cellLabel(const label idx) const { return cellLabel_[idx]; }

            //- Cell label of (i,j,k); -1 outside the box or where no cell is
            label cellLabel(const labelVector& c) const
            {
                return inBox(c) ? cellLabel_[index(c)] : -1;
            }

            //- Structured index of a cell label
            label cellIndex(const label celli) const
            {
                return cellIndex_[celli];
            }

            //- (i,j,k) of a cell label
            labelVector cellIJK(const label celli) const
            {
                return ijk(cellIndex_[celli]);
            }

            //- Whole structured map (index -> cell label)
            const labelList& cellLabels() const { return cellLabel_; }

            //- Centre of structured cell (i,j,k)
            point cellCentre(const labelVector& c) const
            {
                const point o(localOrigin());
                return point
                (
                    o.x() + (c.x() + 0.5)*h_.x(),
                    o.y() + (c.y() + 0.5)*h_.y(),
                    o.z() + (c.z() + 0.5)*h_.z()
                );
            }

            //- (i,j,k) of the box cell containing p (may lie outside box)
            labelVector whichIJK(const point& p) const
            {
                const point o(localOrigin());
                return labelVector
                (
                    solved_[0] ? label(floor((p.x() - o.x())*rh_.x())) : 0,
                    solved_[1] ? label(floor((p.y() - o.y())*rh_.y())) : 0,
                    solved_[2] ? label(floor((p.z() - o.z())*rh_.z())) : 0
                );
            }

            //- Cell label containing p, -1 if none (as fvMesh::findCell).
            //  In the empty direction p must lie within the slab.
            label findCell(const point& p) const;


        // Faces

            //- Number of faces per direction in the local box
            labelVector nFaces(const direction d) const
            {
                labelVector nf(n_);
                nf[d] += 1;
                return nf;
            }

            //- Structured face index of face (i,j,k) of direction d
            label faceIndex
            (
                const direction d,
                const label i,
                const label j,
                const label k
            ) const
            {
                const labelVector nf(nFaces(d));
                return i + nf.x()*(j + nf.y()*k);
            }

            label faceIndex(const direction d, const labelVector& c) const
            {
                return faceIndex(d, c.x(), c.y(), c.z());
            }

            //- (i,j,k) of a structured face index of direction d
            labelVector faceIJK(const direction d, const label idx) const
            {
                const labelVector nf(nFaces(d));
                const label nxy = nf.x()*nf.y();
                const label k = idx/nxy;
                const label r = idx - k*nxy;
                return labelVector(r % nf.x(), r/nf.x(), k);
            }

            //- Number of structured faces of direction d
            label nFaceIndex(const direction d) const
            {
                const labelVector nf(nFaces(d));
                return nf.x()*nf.y()*nf.z();
            }

            //- Mesh face label of structured face (-1: no face there)
            const labelList& faceLabels(const direction d) const
            {
                return faceLabel_[d];
            }

            //- Direction of a mesh face (-1 for empty-patch faces)
            label faceDir(const label facei) const { return faceDir_[facei]; }

            //- Structured index (in its direction) of a mesh face
            label faceIndexOf(const label facei) const
            {
                return faceIndex_[facei];
            }

            //- Position of structured face (i,j,k) of direction d
            point faceCentre(const direction d, const labelVector& c) const
            {
                const point o(localOrigin());
                point x
                (
                    o.x() + (c.x() + 0.5)*h_.x(),
                    o.y() + (c.y() + 0.5)*h_.y(),
                    o.z() + (c.z() + 0.5)*h_.z()
                );
                x[d] -= 0.5*h_[d];
                return x;
            }

            //- Grid axis (0, 1, 2) of the word x, y or z in entry key of
            //  dict (default x); FatalIOError otherwise
            static direction readAxis
            (
                const dictionaryReader& dict,
                const word& key = "axis"
            );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
