#!/usr/bin/env python3
"""sptools.py TOOL/NAME RAYMITE OUTDIR - run one of thwill1000's
mmbasic-sptools unit-test programs (src/TOOL/tests/tst_NAME.bas, written and checked on the
PicoMite and MMB4L by their author) under raymite, from a clone of that
repository (never copied here): SPTOOLS_GIT names it; without one the test
is skipped (77). The test's own asserts are the oracle: it must end with
its `PASS (n/n)` summary, no FAIL and no error report."""
import os
import re
import shutil
import subprocess
import sys
import tarfile
import io

name, raymite, outdir = sys.argv[1], sys.argv[2], sys.argv[3]
git = os.environ.get("SPTOOLS_GIT", "")
if not git or not os.path.isdir(git):
    print("skipped: SPTOOLS_GIT does not name a clone of mmbasic-sptools")
    sys.exit(77)

root = os.path.join(outdir, "sptools")
if not os.path.isdir(os.path.join(root, "src")):
    shutil.rmtree(root, ignore_errors=True)
    os.makedirs(root)
    tar = subprocess.run(["git", "-C", git, "archive", "HEAD", "src"],
                         check=True, capture_output=True).stdout
    tarfile.open(fileobj=io.BytesIO(tar)).extractall(root)

tool, test = name.split("/")
prog = os.path.join(root, "src", tool, "tests", "tst_%s.bas" % test)
if not os.path.isfile(prog):
    print("no %s in the clone" % prog)
    sys.exit(1)
name = tool + "-" + test

# A: holds the tests' scratch folder A:/tmp (splib's sys.TMPDIR$ on a
# PicoMite), fresh for every run
drive_a = os.path.join(outdir, "sptools-A-" + name)
shutil.rmtree(drive_a, ignore_errors=True)
os.makedirs(os.path.join(drive_a, "tmp"))
env = dict(os.environ, XDG_STATE_HOME=os.path.join(drive_a, "state"))
r = subprocess.run([raymite, "--headless", "--seconds", "120", "--drive", "A=" + drive_a,
                    "--drive", "B=" + root, prog], capture_output=True, env=env,
                   stdin=subprocess.DEVNULL, timeout=280)
out = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", r.stdout.decode("latin-1"))
err = r.stderr.decode("latin-1")
lines = [l.strip() for l in out.splitlines() if l.strip()]
summary = lines[-1] if lines else ""
m = re.fullmatch(r"PASS \((\d+)/(\d+)\)", summary)
problems = []
if r.returncode != 0:
    problems.append("exit status %d" % r.returncode)
if "Error" in out or err.strip():
    problems.append("an error report")
if any("FAIL" in l for l in lines):
    problems.append("a FAIL")
if not m or m.group(1) != m.group(2) or m.group(1) == "0":
    problems.append("no full PASS summary (last line %r)" % summary)
if problems:
    print("%s: %s" % (name, ", ".join(problems)))
    print("\n".join(lines[-15:]))
    print(err[-800:])
    sys.exit(1)
print("%s: %s" % (name, summary))
