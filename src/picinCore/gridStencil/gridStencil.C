/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "gridStencil.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::gridStencil::gridStencil()
:
    nDim_(0),
    nCorners_(1),
    dim_{0, 0, 0},
    origin_{0, 0, 0},
    rh_{0, 0, 0},
    shift_{0, 0, 0},
    nMax_{0, 0, 0},
    stride_{0, 0, 0},
    offset_{0, 0, 0, 0, 0, 0, 0, 0}
{}


Foam::gridStencil::gridStencil
(
    const uniformGrid& grid,
    const vector& shift,
    const labelVector& nPoints
)
:
    nDim_(0),
    nCorners_(1)
{
    const point o(grid.localOrigin());
    const label stride[3] = {1, nPoints.x(), nPoints.x()*nPoints.y()};
    for (direction e = 0; e < 3; ++e)
    {
        if (!grid.solved(e)) continue;
        const label k = nDim_++;
        dim_[k] = e;
        origin_[k] = o[e];
        shift_[k] = shift[e];
        rh_[k] = grid.rSpacing()[e];
        // A solved direction holds at least two values (the faces of one
        // cell); the guard keeps a single value from a negative index
        nMax_[k] = max(nPoints[e] - 2, label(0));
        stride_[k] = stride[e];
    }
    for (label k = nDim_; k < 3; ++k)
    {
        dim_[k] = 0;
        origin_[k] = 0;
        rh_[k] = 0;
        shift_[k] = 0;
        nMax_[k] = 0;
        stride_[k] = 0;
    }
    nCorners_ = 1 << nDim_;
    for (label c = 0; c < 8; ++c)
    {
        offset_[c] = 0;
        if (c >= nCorners_) continue;
        for (label k = 0; k < nDim_; ++k)
        {
            offset_[c] += ((c >> k) & 1)*stride_[k];
        }
    }
}


Foam::gridStencil Foam::gridStencil::faces
(
    const uniformGrid& grid,
    const direction d
)
{
    // Faces of direction d sit at integer positions along d and at
    // half-integer positions across it
    vector shift(0.5, 0.5, 0.5);
    shift[d] = 0;
    return gridStencil(grid, shift, grid.nFaces(d));
}


Foam::gridStencil Foam::gridStencil::cells(const uniformGrid& grid)
{
    return gridStencil(grid, vector(0.5, 0.5, 0.5), grid.n());
}


// ************************************************************************* //
