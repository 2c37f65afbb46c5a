#!/usr/bin/env python3
"""tools/doc_test.py on planted documents: it fails where it must, and passes where it must.

    python3 tests/tools/doc_test_check.py SOURCE_DIR SDS920
"""
import os
import subprocess
import sys
import tempfile

src, exe = sys.argv[1], sys.argv[2]
tool = os.path.join(src, "tools", "doc_test.py")


def run(readme, doc=""):
    with tempfile.TemporaryDirectory() as d:
        tree = os.path.join(d, "repo")
        os.makedirs(os.path.join(tree, "docs"))
        open(os.path.join(tree, "README.md"), "w").write(readme)
        open(os.path.join(tree, "docs", "X.md"), "w").write(doc)
        r = subprocess.run([sys.executable, tool, tree, d, exe], capture_output=True, text=True,
                           env=dict(os.environ, SDS920_DOCS_WITHOUT_SHARED="1"))
        return r.returncode, r.stdout + r.stderr


cases = [
    # (what, readme, doc, expected status, text the report must hold)
    ("a passing block", "Text.\n\n    sds920 --help\n", "", 0, "1 block(s) run, 0 skipped, 0 failed"),
    ("skipped with a reason", "<!-- doc-test: skip it installs things -->\n    bash -c 'exit 3'\n", "", 0,
     "[skip] README.md:2: it installs things"),
    ("a failing command", "Text.\n\n    sds920 no-such-command\n", "", 1, "README.md:3: exit status"),
    ("wrong shown output", "Text.\n\n    bash -c 'echo 1'\n    2\n", "", 1, "the doc shows"),
    ("abridged output", "<!-- doc-test: abridged -->\n    bash -c 'echo 1; echo 2; echo 3'\n    1\n    3\n",
     "", 0, "0 failed"),
    ("a wildcard", "Text.\n\n```\nbash -c 'echo host 2.5 s'\nhost ... s\n```\n", "", 0, "0 failed"),
    ("host times vary", "<!-- doc-test: times -->\n    bash -c 'echo took 3.25 s, 12 ms: 40 %'\n    took 1 s, 9.5 ms: 7 %\n",
     "", 0, "0 failed"),
    ("only times vary", "<!-- doc-test: times -->\n    bash -c 'echo 41 cycles'\n    40 cycles\n", "", 1, "the doc shows"),
    ("a usage line is checked", "Use:\n\n    sds920 reproduce [--no-such-flag N]\n", "", 1, "has no option --no-such-flag"),
    ("skip needs a reason", "<!-- doc-test: skip -->\n    sds920 --help\n", "", 1, "without a reason"),
    ("a stale option in prose", "Run `sds920 reproduce --no-such-option`.\n", "", 1,
     "has no option --no-such-option"),
    ("a missing subcommand in prose", "", "Run `sds920 frobnicate`.\n", 1, "docs/X.md:1"),
    ("../shared without it", "Text.\n\n    cd ../shared && ls\n", "", 0, "needs ../shared"),
    ("a text fence is not run", "Text.\n\n```text\nsds920 (app/)\n```\n", "", 0, "0 block(s) run"),
]
bad = 0
for what, readme, doc, status, text in cases:
    got, out = run(readme, doc)
    if got != status or text not in out:
        bad += 1
        print(f"FAIL {what}: status {got} (want {status}), want {text!r} in:\n{out}")
    else:
        print(f"ok   {what}")
sys.exit(1 if bad else 0)
