# SPDX-License-Identifier: GPL-3.0-or-later
"""The line every test check prints, PASS: or FAIL: with its name and what
was measured against what limit, and the count of the failed ones (a
suite's checks script exits non-zero when any failed).

    from testCheck import check, failed
    check("tank.level", abs(err) < tol, "level %.4f m (limit %g)" % (err, tol))
    sys.exit(1 if failed() else 0)
"""

_nFail = 0


def check(name, ok, detail):
    global _nFail
    print("%s: %s %s" % ("PASS" if ok else "FAIL", name, detail))
    if not ok:
        _nFail += 1


def failed():
    """The number of failed checks so far."""
    return _nFail
