#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Write 0/alpha.water of a standing wave eta = a cos(2 pi x/L) on still
water at height level, on the uniform grid of a case's blockMeshDict: the
water fraction of each cell from the exact mean surface height over its
column (cells under a solid get water too: the seeding leaves it out).

    standingWaveSurface.py CASE L HEIGHT NX NZ LEVEL A

(validation/standingWave, applications/test/solids shallowWave)
"""
import sys

import numpy as np

case = sys.argv[1]
L, H = float(sys.argv[2]), float(sys.argv[3])
nx, nz = int(sys.argv[4]), int(sys.argv[5])
level, a = float(sys.argv[6]), float(sys.argv[7])
dx, dz = L / nx, H / nz
K = 2 * np.pi / L
alpha = np.zeros((nz, nx))
for i in range(nx):
    x0, x1 = i * dx, (i + 1) * dx
    eta = level + a / K * (np.sin(K * x1) - np.sin(K * x0)) / dx
    for k in range(nz):
        alpha[k, i] = min(max((eta - k * dz) / dz, 0.0), 1.0)
path = case + "/0/alpha.water"
text = open(path).read()
vals = "\n".join("%.8g" % v for v in alpha.ravel())
text = text.replace("internalField   uniform 0;",
                    "internalField   nonuniform List<scalar>\n%d\n(\n%s\n)\n;" % (alpha.size, vals))
open(path, "w").write(text)
