/*---------------------------------------------------------------------------*\
  picinFoam: full-particle PIC/FLIP for coastal engineering on OpenFOAM
  Copyright (C) 2026 picinFoam developers
-------------------------------------------------------------------------------
License
    This file is part of picinFoam, distributed under the terms of the GNU
    General Public License, version 3 or (at your option) any later version.

Application
    Test-solidFractions

Description
    Cuts the solids of constant/<A> (and of constant/<B>) into the case's
    uniform grid and prints, one "key value" per line:

        solidVolume<X>   the solid volume the cell fractions give
        nCut<X>          cells cut (0 < fluid fraction < 1)
        nSliver<X>       cells the solid crosses but leaves less than 1%
                         fluid, made solid
        cellDiff         largest |fluid fraction A - B| over the cells
        faceDiff         largest |open fraction A - B| over the faces

    so that the same shape given as a polygon, an STL or a gmsh surface
    can be checked to give the same fractions.

Usage
    Test-solidFractions [-case dir] A [B]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "uniformGrid.H"
#include "solidGeometry.H"

using namespace Foam;

static void stats(const solidGeometry& s, const uniformGrid& grid, const word& tag)
{
    scalar vol = 0;
    label nCut = 0, nSliver = 0;
    const scalarField& f = s.cellFraction();
    forAll(f, c)
    {
        if (grid.cellLabel(c) < 0) continue;
        vol += 1 - f[c];
        if (f[c] > 0 && f[c] < 1) ++nCut;
        if (f[c] == 0)
        {
            // A solid cell with a face still partly open to a neighbour's
            // side was a sliver: count the solid cells that some solid
            // leaves with fluid by its exact fraction
            scalar fs = 0;
            forAll(s.fixed(), i)
            {
                const point lo
                (
                    grid.localOrigin()
                  + cmptMultiply(vector(grid.ijk(c)), grid.spacing())
                );
                fs = max(fs, s.fixed()[i].solidFraction(boundBox(lo, lo + grid.spacing())));
            }
            if (fs < 1 - 1e-6) ++nSliver;
        }
    }
    Sout<< "solidVolume" << tag << " "
        << vol*grid.cellVolume() << nl
        << "nCut" << tag << " " << nCut << nl
        << "nSliver" << tag << " " << nSliver << endl;
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::addArgument("A", "solids dictionary in constant/");
    argList::addArgument("B", "solids dictionary to compare with");
    argList::noMandatoryArgs();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const uniformGrid grid(mesh);
    Sout.precision(15);

    const word A(args.get<word>(1));
    const solidGeometry a(grid, A);
    stats(a, grid, "A");

    if (args.size() > 2)
    {
        const word B(args.get<word>(2));
        const solidGeometry b(grid, B);
        stats(b, grid, "B");

        scalar cellDiff = 0, faceDiff = 0;
        forAll(a.cellFraction(), c)
        {
            cellDiff = max(cellDiff, mag(a.cellFraction()[c] - b.cellFraction()[c]));
        }
        for (direction d = 0; d < 3; ++d)
        {
            if (!grid.solved(d)) continue;
            forAll(a.open(d), i)
            {
                faceDiff = max(faceDiff, mag(a.open(d)[i] - b.open(d)[i]));
            }
        }
        Sout<< "cellDiff " << cellDiff << nl << "faceDiff " << faceDiff << endl;
    }

    Info<< "End" << endl;
    return 0;
}


// ************************************************************************* //
