#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Write 0/alpha.water for a surface eta = a cos(pi x/L) above depth h on the
uniform nx x nz grid of system/blockMeshDict (cell fraction of water by the
exact area under the surface in each cell).

    setSurface.py [h [a [nx nz]]]    (defaults 1.0 0.02 100 60)"""
import sys
import numpy as np

L, Hbox = 2.0, 1.2
h = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
a = float(sys.argv[2]) if len(sys.argv) > 2 else 0.02
nx, nz = (int(sys.argv[3]), int(sys.argv[4])) if len(sys.argv) > 4 else (100, 60)
dx, dz = L/nx, Hbox/nz
alpha = np.zeros((nz, nx))
for i in range(nx):
    # mean surface height over the cell column (exact for the cosine)
    x0, x1 = i*dx, (i + 1)*dx
    eta = h + a*L/np.pi*(np.sin(np.pi*x1/L) - np.sin(np.pi*x0/L))/dx
    for k in range(nz):
        z0 = k*dz
        alpha[k, i] = min(max((eta - z0)/dz, 0.0), 1.0)
text = open("0/alpha.water").read()
vals = "\n".join("%.8g" % v for v in alpha.ravel())
text = text.replace("internalField   uniform 0;",
                    "internalField   nonuniform List<scalar>\n%d\n(\n%s\n)\n;" % (alpha.size, vals))
open("0/alpha.water", "w").write(text)
