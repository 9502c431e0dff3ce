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



def write(name, cls, dims, kind, values, walls, front):
    """One field of the start time: internal values, walls, frontAndBack"""
    with open("0/" + name, "w") as f:
        f.write(HEADER % (cls, name))
        f.write("dimensions %s;\n" % dims)
        f.write("internalField nonuniform List<%s>\n%d\n(\n"
                % (kind, len(values)))
        f.write("\n".join(values))
        f.write("\n);\nboundaryField\n{\n    walls { type %s; }\n"
                "    frontAndBack { type %s; }\n}\n"
                % (walls, "empty" if front == "empty" else walls))


write("alpha.water", "volScalarField", "[0 0 0 0 0 0 0]", "scalar",
      ["%.10g" % a for a in alpha], "zeroGradient", front)
write("U", "volVectorField", "[0 1 -1 0 0 0 0]", "vector",
      ["(%.10g 0 0)" % u for u in ux], "slip", front)
