/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::freeSurface

Description
    The free surface reconstructed from the particles at every step.

    Each particle carries the volume V/N of the N particles it was seeded
    with; spreading it onto cell centres with the same multilinear hat
    kernel as the velocity transfer gives the particle volume fraction
    alpha (exactly 1 inside a regularly seeded liquid, partition of unity
    with the weight of missing or out-of-box cells folded back into the
    particle's own cell, so that sum(alpha V) is the particle volume).

    The level set phi = (1/2 - alpha) h, negative in liquid, has its zero at
    the alpha = 1/2 contour; on a regular lattice of particles that is the
    surface of the seeded water to machine precision, and the ghost-fluid
    fraction theta = phi_l/(phi_l - phi_a) between a liquid and an air cell
    centre places the Dirichlet condition p = 0 there (Gibou et al. 2002).

    In a cut cell (fluid volume fraction f < 1) alpha is relative to the
    fluid part: alpha/f. Liquid cells: phi < 0. Interior cells: uncut liquid
    cells with all existing face neighbours liquid (where reseeding may add
    particles).

    Near solids a uniform filling does not give alpha = 1 (the kernel of a
    cell next to a cut cell reaches into the solid, and the fluid part of a
    cut cell is not spread evenly over it). The reference filling there is
    the same deposit of a fine regular lattice of samples (16 per direction
    per cell in 2D, 8 in 3D) of the fluid: updateReference() builds it whenever the solids
    change, for the cells within one cell of a solid's boundary (nearSolid);
    reference() is 1 elsewhere.

    The level set of a nearSolid cell is the height of the horizontal
    surface below which the seeding's lattice of the fluid (the particles
    a still tank is seeded with, thinned in cut cells as the solids thin
    them) deposits what the particles deposit into it: its profile, the
    lattice's deposit below each of 2 m + 1 heights over the kernel's reach
    (m rows of particles per cell). Still water next to any solid is then
    read at its level; the kernel's open-water response against the fine
    lattice put a cut cell's surface at a box tilted through the water line
    up to a quarter of a cell off, and the water moved at 1.6e-2 m/s. Cut
    cells too small to tell take the level set of their neighbours across
    the vertical (those above or below only when there are none).

SourceFiles
    freeSurface.C

\*---------------------------------------------------------------------------*/

#ifndef freeSurface_H
#define freeSurface_H

#include "uniformGrid.H"
#include "gridStencil.H"
#include "volFields.H"
#include "dictionaryReader.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class picinParticles;
class faceVelocity;
class solidGeometry;

/*---------------------------------------------------------------------------*\
                        Class freeSurface Declaration
\*---------------------------------------------------------------------------*/

class freeSurface
{
    // Private Data

        const uniformGrid& grid_;

        //- Smallest ghost-fluid fraction
        scalar thetaMin_;

        //- Level set by inverting the kernel's response to a plane surface
        //  (true) or linearly from alpha (false)
        bool invertKernel_;

        //- Particle volume fraction per structured cell
        scalarField alpha_;

        //- Level set per structured cell (< 0 liquid)
        scalarField phi_;

        //- Liquid flag per structured cell
        List<bool> liquid_;

        //- Interior liquid flag per structured cell
        List<bool> interior_;

        //- Number of liquid cells
        label nLiquid_;

        //- Particles per cell of the particles of the last update
        label nPerCell_;

        //- Cell fluid fractions of the last update
        const scalarField* cellFraction_;

        //- The deposit's stencil on the cell centres
        gridStencil cellStencil_;

        //- Cells whose kernel block (3^nDim) holds a solid boundary cell
        List<bool> nearSolid_;

        //- Reference filling of nearSolid cells (alpha units)
        scalarField reference_;

        //- Scratch deposit of the reference lattice
        scalarField refDeposit_;

        //- The vertical (the grid axis along g) and its sense (+1: up is
        //  +x_up)
        direction up_;
        scalar upSign_;

        //- Start of each nearSolid cell's vertical profile in profile_
        //  (-1: none)
        labelList profileStart_;

        //- Per nearSolid cell: the seeding lattice's deposit below each of
        //  the 2 m + 1 slab edges that span the kernel's reach in the
        //  vertical, [-h, h] about the centre (m rows of the lattice per
        //  cell)
        scalarField profile_;

        //- Rows of the seeding lattice per cell, m (profile slabs per cell)
        label nSamples_;

        //- Scratch of extendLevelSet: the cut cells it sets and their
        //  level set (kept: no allocation per step)
        DynamicList<label> extendCells_;
        DynamicList<scalar> extendValues_;


    // Private Member Functions

        //- What the kernel deposit needs (the cell stencil, the cells and
        //  their fluid fractions) held in one local, so that the compiler
        //  keeps it in registers over the particle loop (read through the
        //  grid, it was reloaded for each particle: the stores to the
        //  deposit may alias it)
        struct kernelStencil
        {
            gridStencil cells;
            const label* cellLabels;
            const scalar* fraction;
        };

        //- The stencil for the cells' fluid fractions cellFraction
        kernelStencil stencil(const scalarField& cellFraction) const;

        //- Hand add(cell, weight) the multilinear hat kernel's weights of
        //  a point at x in structured cell own on the cell centres; the
        //  part that would land on a missing or wholly solid cell goes to
        //  own
        template<class Add>
        static inline void spread
        (
            const kernelStencil& k,
            const point& x,
            const label own,
            const Add& add
        );

        //- Add weight w of a point at x in structured cell own to target
        //  with the multilinear hat kernel on the cell centres; the part
        //  that would land on a missing or wholly solid cell goes to own
        static inline void deposit
        (
            const kernelStencil& k,
            const point& x,
            const label own,
            const scalar w,
            scalar* target
        );

        //- Level set of each cell from its filling (cut cells the kernel
        //  barely reaches: GREAT until extendLevelSet)
        void levelSetCells();

        //- Level set of those cut cells from their uncut neighbours
        void extendLevelSet(const faceVelocity* U);

        //- Liquid and interior flags from the level set
        void markLiquid();

        //- Sum over the cells of the vertical column through p (up along
        //  -g) of value(structured cell index, height of its centre,
        //  whether an interior cell lies above it in the column; false
        //  unless findTop), multilinear between the neighbouring columns
        template<class CellValue>
        scalar columnSum
        (
            const point& p,
            const direction up,
            const CellValue& value,
            const bool findTop
        ) const;

        //- Mark the cells of the 3^nDim block around ijk (in the box)
        void markBlock(const labelVector& ijk, List<bool>& mark) const;

        //- Cells with fluid fraction below 1 that exist and touch fluid
        //  (the solids' boundary cells): nearSolid_ marks their 3^nDim
        //  blocks; returns the boundary cells' count
        label markNearSolid(const scalarField& cellFraction);

        //- Number the profiles of the nearSolid cells with fluid
        void startProfiles(const scalarField& cellFraction);

        //- The profiles of the nearSolid cells from the seeding's lattice
        //  (unit cell positions, one per particle; rows of it per cell)
        //  in the fluid of the sampled cells
        void buildProfiles
        (
            const solidGeometry& solids,
            const List<point>& lattice,
            const label rows,
            const List<bool>& sampled
        );

        //- Add a sample's deposit at x into cell own to the profiles of the
        //  cells it reaches (spread: the weight of a missing or wholly
        //  solid cell to own)
        void depositProfile
        (
            const kernelStencil& k,
            const point& x,
            const label own,
            const scalar w
        );

        //- Level set of a nearSolid cell from the liquid deposit into it,
        //  dep (cells' volume): the height of the horizontal surface below
        //  which the fluid's reference deposit is dep (exact for still
        //  water next to any solid, where the kernel's plane response of
        //  the open, levelSet(), is not)
        scalar profileLevelSet(const label c, const scalar dep) const;

        //- Level set at a cell centre from its particle volume fraction.
        //  The hat kernel turns a plane surface at signed distance s h
        //  (s > 0: the centre is in air) into alpha = (1 - s)^2/2 for
        //  0 <= s <= 1 and 1 - (1 + s)^2/2 for -1 <= s <= 0; inverting that
        //  gives a level set that is the distance to the surface within a
        //  cell of it, where the linear (0.5 - alpha) h is off by up to h/8
        inline scalar levelSet(const scalar a, const scalar h) const
        {
            if (!invertKernel_)
            {
                return (0.5 - a)*h;
            }
            if (a <= 0) return h;
            if (a >= 1) return -h;
            return
            (
                a < 0.5
              ? 1 - Foam::sqrt(2*a)
              : Foam::sqrt(2*(1 - a)) - 1
            )*h;
        }


public:

    // Constructors

        //- From constant/picinProperties
        freeSurface(const uniformGrid& grid, const dictionaryReader& dict);


    // Member Functions

        //- Rebuild alpha, phi and the liquid flags from the particles.
        //  cellFraction: fluid volume fraction of each cell (cut cells
        //  hold their share of the particles); U gives the open fractions
        //  of the faces, with which cut cells take their neighbours'
        //  level set
        void update
        (
            const picinParticles& particles,
            const scalarField& cellFraction,
            const faceVelocity* U = nullptr
        );

        //- Rebuild the reference filling and the profiles near the solids
        //  (when they have changed; g gives the vertical, particles the
        //  seeding's lattice); nothing to do without solids
        void updateReference
        (
            const solidGeometry& solids,
            const vector& g,
            const picinParticles& particles
        );

        //- Cells whose kernel reaches a solid's boundary
        const List<bool>& nearSolid() const { return nearSolid_; }

        //- Reference filling (alpha of a uniform filling of the fluid) of
        //  a nearSolid cell
        scalar reference(const label c) const { return reference_[c]; }

        const scalarField& alpha() const { return alpha_; }
        const scalarField& phi() const { return phi_; }
        const List<bool>& liquid() const { return liquid_; }
        const List<bool>& interior() const { return interior_; }
        label nLiquid() const { return nLiquid_; }

        //- Particles per cell of a uniform filling
        label particlesPerCell() const { return nPerCell_; }

        //- Ghost-fluid fraction of the distance from liquid cell l to air
        //  cell a at which the surface lies
        scalar theta(const label l, const label a) const
        {
            const scalar t = phi_[l]/(phi_[l] - phi_[a]);
            return t < thetaMin_ ? thetaMin_ : (t > 1 ? 1 : t);
        }

        scalar thetaMin() const { return thetaMin_; }

        //- Water depth in the column of cells through p: the integral of
        //  the water fraction (as written to alpha.water) along direction
        //  up, multilinear between the neighbouring columns, as a wetted
        //  length gauge measures it: the cells under the column's highest
        //  interior cell count as water. particleVolume: the particles'
        //  volume in the column instead (alpha unclipped, interior cells
        //  too)
        scalar columnDepth
        (
            const point& p,
            const direction up,
            const bool particleVolume = false
        ) const;

        //- Height of solid in the same column (the cells' solid fractions)
        //  in the cells whose centres lie below the height 'below'
        scalar columnSolid
        (
            const point& p,
            const direction up,
            const scalar below
        ) const;

        //- alpha.water of the mesh cells: 1 in interior cells, elsewhere
        //  the particle volume fraction clipped to [0, 1], times the fluid
        //  fraction in cut cells
        void writeAlpha(volScalarField& alpha) const;

        //- Liquid volume enclosed by the level set: each cell's fluid
        //  volume times its filling 1/2 - phi/h (clipped to [0, 1]),
        //  exact for a plane surface along a grid direction. Against the
        //  particle volume (conserved), it shows a compression or
        //  expansion of the particles as a change of the water level.
        scalar enclosedVolume() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
