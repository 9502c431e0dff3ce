#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Write 0/alpha.water for eta = a cos(2 pi x/L) above depth h on the uniform
grid of system/blockMeshDict: the water fraction of each cell from the exact
mean surface height over its column."""
import numpy as np
L, Hbox, nx, nz, h, a = 4.1907, 3.0, 168, 120, 2.5, 0.05
dx, dz = L/nx, Hbox/nz
K = 2*np.pi/L
alpha = np.zeros((nz, nx))
for i in range(nx):
    x0, x1 = i*dx, (i + 1)*dx
    eta = h + a/K*(np.sin(K*x1) - np.sin(K*x0))/dx
    for k in range(nz):
        alpha[k, i] = min(max((eta - k*dz)/dz, 0.0), 1.0)
text = open("0/alpha.water").read()
vals = "\n".join("%.8g" % v for v in alpha.ravel())
text = text.replace("internalField   uniform 0;",
                    "internalField   nonuniform List<scalar>\n%d\n(\n%s\n)\n;" % (alpha.size, vals))
open("0/alpha.water", "w").write(text)
