/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Class
    Foam::picinParticles

Description
    The fluid particles of the full-particle PIC method, stored as
    structure-of-arrays (position, velocity, optional affine matrix, the
    structured index of the containing cell, a persistent id) and kept
    sorted by cell for cache-friendly transfers. O(1) relocation through
    the uniformGrid.

    Each particle keeps its id for life (seeded, advected, sorted, written
    and read back on restart): it is written as OpenFOAM's origId, so
    ParaView's Temporal Particles To Pathlines follows it. A new particle
    (reseeding) takes the next id never used; ids of removed particles are
    not reused. The next id is OpenFOAM's particleCount of the cloud
    (uniform/lagrangian/<cloudName>/cloudProperties).

    I/O goes through an OpenFOAM passiveParticleCloud built at write time,
    so lagrangian/<cloudName>/ holds the files ParaView, decomposePar and
    reconstructPar read (positions, U, origId, ...).

    Dictionary (constant/picinProperties):
    \verbatim
        cloudName           particles;  // lagrangian/<cloudName>
        particlesPerCell    4;          // default 4 in 2D, 8 in 3D (and
                                        // at least 8 in 3D)
        jitter              0.5;        // random offset, fraction of the
                                        // sub-cell size (0: regular),
                                        // by groups that keep the
                                        // lattice's deposit
        seed                1234;       // random seed of the jitter
        reseed              false;      // add/remove particles at all?
                                        // (either changes the volume)
        minParticlesPerCell 1;          // refill interior cells below this
                                        // to max(min, N/2); defaults N/4, 2N
        maxParticlesPerCell 8;          // thin out interior cells above this
    \endverbatim

SourceFiles
    picinParticles.C
    picinParticlesIO.C

\*---------------------------------------------------------------------------*/

#ifndef picinParticles_H
#define picinParticles_H

#include "uniformGrid.H"
#include "DynamicList.H"
#include "tensor.H"
#include "Random.H"
#include "volFields.H"
#include "dictionaryReader.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class faceVelocity;

/*---------------------------------------------------------------------------*\
                       Class picinParticles Declaration
\*---------------------------------------------------------------------------*/

class picinParticles
{
    // Private Data

        const uniformGrid& grid_;

        //- Name of the cloud directory under lagrangian/
        word cloudName_;

        //- Particles per cell at seeding
        label nPerCell_;

        //- Jitter fraction of the sub-cell size
        scalar jitter_;

        //- Reseeding bounds
        label minPerCell_;
        label maxPerCell_;

        //- Reseed at all?
        bool reseed_;

        //- Random numbers for jitter and reseeding
        Random rnd_;

        //- Positions
        DynamicList<point> x_;

        //- Velocities
        DynamicList<vector> u_;

        //- Affine velocity matrices (APIC), row d = grad of component d
        DynamicList<tensor> C_;

        //- Whether C_ is carried
        bool affine_;

        //- Structured cell index of each particle
        DynamicList<label> cell_;

        //- Persistent id of each particle (written as origId)
        DynamicList<label> id_;

        //- The id the next new particle takes (larger than any id given)
        label nextId_;

        //- Number of particles per structured cell (after sort)
        labelList count_;

        //- First particle of each structured cell (after sort), size+1
        labelList start_;

        //- Scratch for sorting
        DynamicList<point> xTmp_;
        DynamicList<vector> uTmp_;
        DynamicList<tensor> CTmp_;
        DynamicList<label> cellTmp_;
        DynamicList<label> idTmp_;

        //- Particles put back into the domain in the last advection
        label nClamped_;

        //- Particles added and removed in the last reseeding
        label nAdded_;
        label nRemoved_;


public:

    // Static Data

        //- Fewest particles per cell at seeding in 3D
        static const label minPerCell3D;

        //- Departure of the seeding field from [0, 1] taken as round-off
        static const scalar alphaRoundOff;

        //- Largest departure of the seeding field from [0, 1] accepted
        //  (clipped, with a warning); more is refused
        static const scalar alphaTolerance;

        //- Gap, as a fraction of the cell size, between a refilled
        //  particle and its cell's faces
        static const scalar refillFaceGap;

        //- Name of the cloud field of the exact positions (written beside
        //  the cloud's barycentric coordinates, read back on restart)
        static const word exactPositionsName;


    // Constructors

        //- Construct from constant/picinProperties (no particles yet)
        picinParticles(const uniformGrid& grid, const dictionaryReader& dict);


    // Member Functions

        // Access

            label size() const { return x_.size(); }
            const word& cloudName() const { return cloudName_; }
            label particlesPerCell() const { return nPerCell_; }

            //- The liquid volume a particle carries: a cell's over
            //  particlesPerCell (a full cell holds particlesPerCell)
            scalar particleVolume() const
            {
                return grid_.cellVolume()/nPerCell_;
            }

            //- The seeding's positions in a cell (unit cell coordinates,
            //  one per particle), sorted along the gravity direction
            //  (lowest first)
            List<point> subCellPositions(const vector& g) const;

            //- Sub-cells of the seeding per solved direction: the smallest
            //  m with m^nDim >= particlesPerCell (rows of particles per
            //  cell)
            label subCellsPerDirection() const;

            DynamicList<point>& x() { return x_; }
            const DynamicList<point>& x() const { return x_; }
            DynamicList<vector>& u() { return u_; }
            const DynamicList<vector>& u() const { return u_; }
            DynamicList<tensor>& C() { return C_; }
            const DynamicList<tensor>& C() const { return C_; }
            const DynamicList<label>& cell() const { return cell_; }
            const DynamicList<label>& id() const { return id_; }
            label nextId() const { return nextId_; }

            //- Carry affine matrices (APIC)
            void setAffine(const bool on);
            bool affine() const { return affine_; }

            //- Particles per structured cell, valid after sortByCell()
            const labelList& count() const { return count_; }

            //- Start of each structured cell's particles after sortByCell()
            const labelList& start() const { return start_; }

            label nClamped() const { return nClamped_; }
            label nAdded() const { return nAdded_; }
            label nRemoved() const { return nRemoved_; }


        // Seeding

            //- Seed particlesPerCell per cell from a volume fraction:
            //  round(alpha N) particles per cell, the lowest sub-cells
            //  first along g; velocity from U. alpha outside [0, 1] by
            //  more than alphaRoundOff is clipped with a warning, by more
            //  than alphaTolerance refused (FatalError). The jitter keeps
            //  the lattice's deposit (latticeJitter) where the whole
            //  lattice is seeded in whole cells (cellFraction 1, per
            //  structured cell: the solids' fluid fractions)
            void seed
            (
                const volScalarField& alpha,
                const volVectorField& U,
                const vector& g,
                const scalarField& cellFraction
            );


        // Motion

            //- Put a moved particle back into the fluid region: clamp to
            //  the grid box and out of cells that do not exist, using its
            //  position before the move. Returns the structured cell index.
            inline label locate(point& x, const point& xOld);

            //- Advect through the face velocity field: RK2 (midpoint) or
            //  RK3 (Ralston's third order), each particle in as many equal
            //  sub-steps as keep it within maxSubCo cells per sub-step
            //  (at its velocity at the start; 0: one step)
            void advect
            (
                const faceVelocity& U,
                const scalar dt,
                const label order,
                const scalar maxSubCo = 0
            );

            //- Move every particle by the displacement field D. Given the
            //  grid velocity u (same layout as D), each particle also takes
            //  the change of u along its displacement, so that it carries
            //  its velocity relative to the flow rather than the flow's
            //  velocity at the old position; the change takes no velocity
            //  component beyond uMax_d (nor beyond what it was)
            void displace
            (
                const faceVelocity& D,
                const FixedList<scalarField, 3>* u = nullptr,
                const vector& uMax = vector::uniform(VGREAT)
            );

            //- Recompute the cell of every particle (after moving them)
            void updateCells();

            //- Counting sort by structured cell index; fills count and start
            void sortByCell();

            //- Reseed interior cells with fewer than minParticlesPerCell and
            //  thin out cells with more than maxParticlesPerCell. interior
            //  flags the structured cells that may be reseeded. Needs the
            //  particles sorted by cell; leaves them sorted.
            void reseed(const List<bool>& interior, const faceVelocity& U);

            //- Remove particles where mask is true
            void remove(const List<bool>& mask);

            //- Append a particle; it takes the next new id
            inline void append(const point& x, const vector& u);

            //- Move particle i to x (e.g. pushed by a solid) and relocate it
            inline void moveTo(const label i, const point& x);

            //- Largest |u_d|/h_d and the mean over particles (the mean is
            //  not finite when a velocity is not)
            void courantRates(scalar& maxRate, scalar& meanRate) const;

            //- FatalError if any velocity or position is not finite
            void checkFinite(const word& where) const;


        // I/O

            //- Read the cloud of a time directory if there is one;
            //  return false if there is none
            bool read();

            //- Write the cloud into the current time directory
            void write() const;
};


// * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * * * //

inline label picinParticles::locate(point& x, const point& xOld)
{
    const labelVector n(grid_.n());
    const point o(grid_.localOrigin());
    const vector& h = grid_.spacing();
    bool moved = false;

    // 1. Inside the box: keep a small distance from its walls
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d)) continue;
        const scalar eps = 1e-4*h[d];
        const scalar lo = o[d] + eps;
        const scalar hi = o[d] + n[d]*h[d] - eps;
        if (x[d] < lo) { x[d] = lo; moved = true; }
        else if (x[d] > hi) { x[d] = hi; moved = true; }
    }

    labelVector c(grid_.whichIJK(x));
    for (direction d = 0; d < 3; ++d)
    {
        c[d] = min(max(c[d], label(0)), n[d] - 1);
    }
    label idx = grid_.index(c);
    if (grid_.cellLabel(idx) >= 0)
    {
        if (moved) ++nClamped_;
        return idx;
    }

    // 2. In a cell that does not exist (a region left out of the mesh):
    //    clamp, axis by axis, to the cell it came from
    const labelVector cOld(grid_.whichIJK(xOld));
    const point lo
    (
        o.x() + cOld.x()*h.x(), o.y() + cOld.y()*h.y(), o.z() + cOld.z()*h.z()
    );
    for (direction d = 0; d < 3; ++d)
    {
        if (!grid_.solved(d) || c[d] == cOld[d]) continue;
        labelVector cd(cOld);
        cd[d] = c[d];
        if (grid_.cellLabel(cd) < 0)
        {
            const scalar eps = 1e-4*h[d];
            x[d] = min(max(x[d], lo[d] + eps), lo[d] + h[d] - eps);
            c[d] = cOld[d];
        }
    }
    idx = grid_.index(c);
    if (grid_.cellLabel(idx) < 0)
    {
        // Diagonal corner: back into the old cell entirely
        for (direction d = 0; d < 3; ++d)
        {
            if (!grid_.solved(d)) continue;
            const scalar eps = 1e-4*h[d];
            x[d] = min(max(x[d], lo[d] + eps), lo[d] + h[d] - eps);
        }
        idx = grid_.index(cOld);
    }
    ++nClamped_;
    return idx;
}


inline void picinParticles::append(const point& x, const vector& u)
{
    x_.append(x);
    u_.append(u);
    if (affine_) C_.append(tensor::zero);
    point xx(x);
    cell_.append(locate(xx, x));
    x_.last() = xx;
    id_.append(nextId_++);
}


inline void picinParticles::moveTo(const label i, const point& x)
{
    point xx(x);
    cell_[i] = locate(xx, x_[i]);
    x_[i] = xx;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
