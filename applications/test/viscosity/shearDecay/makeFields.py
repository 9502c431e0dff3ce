#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Write 0/alpha.water (water below y = h) and 0/U (u_x = U0 cos(pi y/h)
in the water, zero above) on the uniform grid of system/blockMeshDict.

The shear mode is an exact solution of the viscous equations in a layer
with a free-slip floor and a stress-free surface: horizontally uniform, so
divergence-free and without pressure, decaying as exp(-nu (pi/h)^2 t).

    makeFields.py nx ny nz dy h U0 frontType"""
import sys

import numpy as np

nx, ny, nz = (int(a) for a in sys.argv[1:4])
dy, h, U0 = (float(a) for a in sys.argv[4:7])
front = sys.argv[7]

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  picinFoam test: viscous shear decay (written by makeFields.py)
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "0";
    object      %s;
}
"""
yc = (np.arange(ny) + 0.5)*dy
alpha_y = np.clip((h - np.arange(ny)*dy)/dy, 0, 1)
u_y = np.where(yc < h, U0*np.cos(np.pi*yc/h), 0.0)
# Cells in blockMesh order: x fastest, then y, then z
alpha = np.tile(np.repeat(alpha_y, nx), nz)
ux = np.tile(np.repeat(u_y, nx), nz)

with open("0/alpha.water", "w") as f:
    f.write(HEADER % ("volScalarField", "alpha.water"))
    f.write("dimensions [0 0 0 0 0 0 0];\n")
    f.write("internalField nonuniform List<scalar>\n%d\n(\n" % alpha.size)
    f.write("\n".join("%.10g" % a for a in alpha))
    f.write("\n);\nboundaryField\n{\n    walls { type zeroGradient; }\n"
            "    frontAndBack { type %s; }\n}\n"
            % ("empty" if front == "empty" else "zeroGradient"))

with open("0/U", "w") as f:
    f.write(HEADER % ("volVectorField", "U"))
    f.write("dimensions [0 1 -1 0 0 0 0];\n")
    f.write("internalField nonuniform List<vector>\n%d\n(\n" % ux.size)
    f.write("\n".join("(%.10g 0 0)" % u for u in ux))
    f.write("\n);\nboundaryField\n{\n    walls { type slip; }\n"
            "    frontAndBack { type %s; }\n}\n"
            % ("empty" if front == "empty" else "slip"))
