#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The known-entries test (Alltest): the debug listing of the entries read
(dictionaryReader), written back into the case; the misspelt entries. Prints
PASS:/FAIL: lines.

    knownEntries.py listed LOG           the dictionaries expected are listed
    knownEntries.py write LOG CASE       set every entry read with a value
    knownEntries.py allSet LOG WRITELOG  no unknown-entry warning after that
    knownEntries.py misspell CASE        add the misspelt entries
    knownEntries.py misspelt LOG         each is named, with the entry meant
"""
import os
import re
import subprocess
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from testCheck import check, failed  # noqa: E402


# The dictionaries of cases/tank whose entries the code reads (file, scope)
expected = [
    ("constant/picinProperties", ""),
    ("constant/picinProperties", "FLIPCoeffs"),
    ("constant/solids", "step"),
    ("constant/solids", "rock"),
    ("constant/solids", "bump"),
    ("constant/solids", "wall"),
    ("constant/bodies", "float"),
    ("constant/bodies", "float/shape"),
    ("system/controlDict", "functions/paddle"),
    ("system/controlDict", "functions/friction"),
    ("system/controlDict", "functions/absorption"),
    ("system/controlDict", "functions/gauges"),
    ("system/controlDict", "functions/overtop"),
    ("system/controlDict", "functions/overtop/sections/behindBump"),
]

# A misspelt entry in each: (file, entry, value, the entry meant)
misspellings = [
    ("constant/picinProperties", "advectionCoo", "1", "advectionCo"),
    ("constant/picinProperties", "FLIPCoeffs/ratoi", "0.97", "ratio"),
    ("constant/solids", "wall/sied", "high", "side"),
    ("constant/solids", "bump/mxa", "(0.7 0.05 1)", "max"),
    ("constant/bodies", "float/velocty", "(0 0 0)", "velocity"),
    ("constant/bodies", "float/shape/mni", "(0.45 0.45 -1)", "min"),
    ("system/controlDict", "functions/paddle/startTme", "0", "startTime"),
    ("system/controlDict", "functions/friction/weigth", "1", "weight"),
    ("system/controlDict", "functions/absorption/exponnet", "3", "exponent"),
    ("system/controlDict", "functions/gauges/stilWaterLevel", "0.5",
     "stillWaterLevel"),
    ("system/controlDict", "functions/overtop/sections/behindBump/abvoe",
     "0.01", "above"),
    ("system/controlDict", "functions/balance/writePrecison", "8",
     "writePrecision"),
]


def listing(log):
    """{(file, scope): [(key, value or None)]} of the debug listing"""
    out = {}
    cur = None
    for line in open(log):
        m = re.match(r"^dictionaryReader: entries read from (.*)$", line)
        if m:
            name = m.group(1).strip().strip("\"")
            cur = None
            m2 = re.match(r"^.*?/((?:constant|system)/[^./]+)\.?(.*)$", name)
            if m2:
                cur = (m2.group(1), m2.group(2).replace(".", "/"))
                out.setdefault(cur, [])
            continue
        if cur is None:
            continue
        m = re.match(r"^    (\S+?)(?: (.*))?;$", line.rstrip("\n"))
        if m:
            out[cur].append((m.group(1), m.group(2)))
        else:
            cur = None
    return out


def foamDictionary(case, *args):
    return subprocess.run(["foamDictionary"] + list(args), cwd=case,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True)


def listed(log):
    got = listing(log)
    missing = ["%s %s" % d for d in expected if not got.get(d)]
    n = sum(len(v) for v in got.values())
    check("listed", not missing,
          "%d entries read from %d dictionaries (%s)%s"
          % (n, len(got), ", ".join(sorted("%s/%s" % d if d[1] else d[0]
                                           for d in got)),
             ("; not listed: %s" % missing) if missing else ""))
    keys = [k for k, _ in got.get(("constant/picinProperties", ""), [])]
    check("listed.advectionCo", "advectionCo" in keys,
          "advectionCo among the entries read from constant/picinProperties: %s"
          % keys)


def write(log, case):
    """Set each entry read with a value to that value"""
    nAdded = nSet = 0
    for (f, scope), entries in sorted(listing(log).items()):
        for key, value in entries:
            if value is None:
                continue
            path = "/".join(p for p in (scope, key) if p)
            present = foamDictionary(case, "-entry", path, f).returncode == 0
            r = foamDictionary(case, "-entry", path, "-set", value, f)
            if r.returncode != 0:
                print("could not set %s in %s to %s:\n%s" % (path, f, value, r.stdout))
                return 1
            nSet += 1
            if not present:
                nAdded += 1
                print("added %s %s %s" % (f, path, value))
    print("set %d entries, %d of them added" % (nSet, nAdded))
    return 0


def allSet(log, writeLog):
    text = open(log).read()
    unknown = re.findall(r"unknown entry \S+", text)
    m = re.search(r"set (\d+) entries, (\d+) of them added", open(writeLog).read())
    nSet, nAdded = (int(m.group(1)), int(m.group(2))) if m else (0, 0)
    check("allSet", nSet > 0 and nAdded > 0 and not unknown,
          "%d entries read with a value set in their dictionaries (%d added to "
          "the case), unknown-entry warnings: %s" % (nSet, nAdded, unknown or "none"))


def misspell(case):
    for f, entry, value, _ in misspellings:
        r = foamDictionary(case, "-entry", entry, "-add", value, f)
        if r.returncode != 0:
            print("could not add %s to %s:\n%s" % (entry, f, r.stdout))
            return 1
    return 0


def misspelt(log):
    text = open(log).read()
    for f, entry, _, meant in misspellings:
        bad = entry.split("/")[-1]
        m = re.search(r"unknown entry %s \(line \d+\) is ignored; did you mean %s\?"
                      % (bad, meant), text)
        check("misspelt.%s" % bad, m is not None,
              "%s in %s: %s" % (entry, f, m.group(0) if m else "not named"))
    n = len(re.findall(r"unknown entry", text))
    check("misspelt.only", n == len(misspellings),
          "%d unknown-entry warnings for the %d misspelt entries"
          % (n, len(misspellings)))


if __name__ == "__main__":
    cmd, args = sys.argv[1], sys.argv[2:]
    if cmd in ("write", "misspell"):
        sys.exit({"write": write, "misspell": misspell}[cmd](*args))
    {"listed": listed, "allSet": allSet, "misspelt": misspelt}[cmd](*args)
    sys.exit(1 if failed() else 0)
