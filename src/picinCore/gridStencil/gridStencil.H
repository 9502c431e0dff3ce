/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::gridStencil

Description
    The one multilinear interpolation stencil of picinFoam: the 2^nDim
    corners around a point among values stored on a uniform lattice of the
    grid, at origin + (i + shift) h, i = 0 .. nPoints - 1 per direction,
    in the solved directions only.

    The lower corner is clamped to the lattice (a point beyond the last
    value takes the edge values) and the fractions to [0, 1]. Corner c has
    bit k set when it lies one value up along the k-th solved direction,
    so the first solved direction runs fastest; weights, gradients and the
    flat offsets of the corners follow that order.

    The face velocities of direction d use shift 0 along d and 1/2 across
    (uniformGrid::nFaces(d) values per direction), the cell-centred fields
    shift 1/2 everywhere (uniformGrid::n()): faceVelocity and freeSurface
    each keep their stencils, built once.

SourceFiles
    gridStencil.C

\*---------------------------------------------------------------------------*/

#ifndef gridStencil_H
#define gridStencil_H

#include "uniformGrid.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class gridStencil Declaration
\*---------------------------------------------------------------------------*/

class gridStencil
{
    // Private Data

        //- Number of solved directions and of corners (2^nDim)
        label nDim_;
        label nCorners_;

        //- The solved directions, in order
        label dim_[3];

        //- Per solved direction: the grid's origin, inverse spacing,
        //  shift of value 0 (in cells), largest lower index, flat stride
        scalar origin_[3];
        scalar rh_[3];
        scalar shift_[3];
        label nMax_[3];
        label stride_[3];

        //- Flat offsets of the corners from the lower one
        label offset_[8];


public:

    // Constructors

        //- An empty stencil (no solved direction, one corner)
        gridStencil();

        //- Stencil of values at origin + (i + shift) h, nPoints per
        //  direction, stored first direction fastest
        gridStencil
        (
            const uniformGrid& grid,
            const vector& shift,
            const labelVector& nPoints
        );

        //- The face values of direction d
        static gridStencil faces(const uniformGrid& grid, const direction d);

        //- The cell-centred values
        static gridStencil cells(const uniformGrid& grid);


    // Member Functions

        label nDim() const { return nDim_; }
        label nCorners() const { return nCorners_; }

        //- Flat offsets of the corners from the lower one
        const label* offsets() const { return offset_; }

        //- The k-th solved direction
        label dim(const label k) const { return dim_[k]; }

        //- Flat index of the lower corner at p, and the fraction of p
        //  between it and the next value per solved direction
        inline label locate(const point& p, scalar* f) const;

        //- Flat index of the lower corner at p and the nCorners weights
        inline label weights(const point& p, scalar* w) const;

        //- Same, and the gradients of the weights (APIC's affine matrix)
        inline label weights(const point& p, scalar* w, vector* gradW) const;

        //- The 2^nDim multilinear weights of the fractions f
        static inline void multilinear
        (
            const label nDim,
            const scalar* f,
            scalar* w
        );
};


// * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * * //

inline label gridStencil::locate(const point& p, scalar* f) const
{
    label base = 0;
    for (label k = 0; k < nDim_; ++k)
    {
        const scalar s = (p[dim_[k]] - origin_[k])*rh_[k] - shift_[k];
        label b = label(floor(s));
        b = b < 0 ? 0 : (b > nMax_[k] ? nMax_[k] : b);
        const scalar fk = s - b;
        f[k] = fk < 0 ? 0 : (fk > 1 ? 1 : fk);
        base += b*stride_[k];
    }
    return base;
}


inline void gridStencil::multilinear
(
    const label nDim,
    const scalar* f,
    scalar* w
)
{
    const scalar ab00 = (1 - f[0])*(1 - f[1]), ab10 = f[0]*(1 - f[1]);
    const scalar ab01 = (1 - f[0])*f[1], ab11 = f[0]*f[1];
    if (nDim == 3)
    {
        w[0] = ab00*(1 - f[2]); w[1] = ab10*(1 - f[2]);
        w[2] = ab01*(1 - f[2]); w[3] = ab11*(1 - f[2]);
        w[4] = ab00*f[2]; w[5] = ab10*f[2];
        w[6] = ab01*f[2]; w[7] = ab11*f[2];
    }
    else
    {
        w[0] = ab00; w[1] = ab10; w[2] = ab01; w[3] = ab11;
    }
}


inline label gridStencil::weights(const point& p, scalar* w) const
{
    scalar f[3] = {0, 0, 0};
    const label base = locate(p, f);
    multilinear(nDim_, f, w);
    return base;
}


inline label gridStencil::weights
(
    const point& p,
    scalar* w,
    vector* gradW
) const
{
    scalar f[3] = {0, 0, 0};
    const label base = locate(p, f);
    multilinear(nDim_, f, w);
    for (label c = 0; c < nCorners_; ++c)
    {
        gradW[c] = Zero;
        for (label k = 0; k < nDim_; ++k)
        {
            // d/dx_k of the product: the factor of direction k replaced
            // by its derivative, +-1/h
            scalar g = ((c >> k) & 1) ? rh_[k] : -rh_[k];
            for (label m = 0; m < nDim_; ++m)
            {
                if (m != k)
                {
                    g *= ((c >> m) & 1) ? f[m] : 1 - f[m];
                }
            }
            gradW[c][dim_[k]] = g;
        }
    }
    return base;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
