#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The picture a tutorial ends with: PASS/FAIL for a PNG that exists, reads
as a PNG and holds a drawing (at least 16 distinct colours: a blank or
single-colour image has 1-2; a plot with axes, text and two series has
hundreds through anti-aliasing).

    pngCheck.py NAME FILE"""
import sys

import numpy as np

MIN_COLOURS = 16


def main():
    name, path = sys.argv[1], sys.argv[2]
    try:
        import matplotlib.image as mpimg
        img = mpimg.imread(path)
    except Exception as exc:  # missing, not a PNG, unreadable
        print("FAIL: %s %s: %s" % (name, path, exc))
        return 1
    flat = np.round(img.reshape(-1, img.shape[-1])*255).astype(int)
    colours = len(np.unique(flat, axis=0))
    ok = colours >= MIN_COLOURS
    print("%s: %s %s %dx%d, %d colours (at least %d)"
          % ("PASS" if ok else "FAIL", name, path.split("/")[-1],
             img.shape[1], img.shape[0], colours, MIN_COLOURS))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
