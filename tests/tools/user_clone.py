#!/usr/bin/env python3
"""The test suite as a user's clone runs it: without ../shared.

    python3 tests/tools/user_clone.py BUILD_DIR

Runs every other test of BUILD_DIR (not the `slow` ones, nor the web page's) with
SDS920_SHARED pointing at a folder that does not exist, which is where every test and
every sds920 they run look for ../shared first (tests/common/shared.h, app/data_paths.h).
Passes when no test fails, at least one test skipped (so the folder really was hidden),
and every skipped test says why: a GTEST_SKIP naming what is missing.
"""
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

build = os.path.abspath(sys.argv[1])
junit = os.path.join(build, "user_clone.xml")
nowhere = os.path.join(build, "no-shared-here")
# Its own temporary folder: the outer run's tests, running at the same time, use the same
# file names under /tmp (testing::TempDir(), temp_directory_path()).
tmp = os.path.join(build, "user-clone-tmp")
shutil.rmtree(tmp, ignore_errors=True)
os.makedirs(tmp)
env = dict(os.environ, SDS920_SHARED=nowhere, SDS920_DOCS_WITHOUT_SHARED="1", TEST_TMPDIR=tmp, TMPDIR=tmp)
# Not the web page's tests either: they need no ../shared, and their build folder is the
# one the outer run's web_site may be building at the same time.
r = subprocess.run(["ctest", "--test-dir", build, "-j", str(os.cpu_count() or 2), "-LE", "slow|web",
                    "-E", "^user_clone$", "--output-junit", junit, "--output-on-failure"],
                   env=env, capture_output=True, text=True)
cases = ET.parse(junit).getroot().iter("testcase")
passed, skipped, failed, unexplained = 0, [], [], []
for c in cases:
    name, status = c.get("name"), c.get("status")
    out = "".join(e.text or "" for e in c.iter("system-out"))
    if status == "run":
        passed += 1
    elif status in ("notrun", "disabled") or c.find("skipped") is not None:
        reason = next((l.strip() for l in out.split("\n") if "absent" in l or "not installed" in l
                       or "not beside" in l), "")
        skipped.append((name, reason))
        if not reason:
            unexplained.append(name)
    else:
        failed.append(name)
print(f"without ../shared ({nowhere}): {passed} passed, {len(skipped)} skipped, {len(failed)} failed")
for name, reason in skipped:
    print(f"  skipped {name}: {reason or '(no reason given)'}")
ok = r.returncode == 0 and not failed and skipped and not unexplained
if not ok:
    print(r.stdout[-6000:], r.stderr[-2000:])
    if not skipped:
        print("no test skipped: ../shared was not hidden, or no test needs it")
    for n in unexplained:
        print(f"skipped without saying what is missing: {n}")
sys.exit(0 if ok else 1)
