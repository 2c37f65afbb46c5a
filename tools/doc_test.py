#!/usr/bin/env python3
"""Run every command README.md and docs/*.md show, in a copy of the repository.

    python3 tools/doc_test.py SOURCE_DIR BUILD_DIR SDS920          # what CTest `docs` runs
    python3 tools/doc_test.py SOURCE_DIR BUILD_DIR SDS920 --list   # the blocks, nothing run

A command block is a code block (indented four spaces, or fenced with ```) whose first
line starts with a command (sds920, bash, cmake, cd, ...). Lines starting with a command
are run, in one bash per block (`set -e`, so a `cd` carries to the next line; a trailing
backslash continues a line); the other lines are the output the doc shows, compared
with what the commands print: exactly, or with `<!-- doc-test: abridged -->` before the
block as lines that must appear in that order; `...` in a shown line stands for any
text, and `<!-- doc-test: times -->` lets every number before ms, s or % differ (host
times); blank lines do not count. A fence tagged ```text is never run. `<!-- doc-test: skip REASON -->` before a
block leaves it out, with the reason printed (the set-up commands, which CI runs itself).
A `sds920 ...` code span in the prose, and a usage line in a block (`[--cycles N]`),
must name a subcommand sds920 has, and only options that subcommand's --help lists;
usage lines are checked, not run. A line starting `$ ` is a command too.

The copy is the repository's tracked files (a fresh clone's layout) in a temporary
folder, with the build tree linked as build/, `sds920` on PATH reading its data from the
copy (SDS920_DATA), HOME inside the temporary folder, and ../shared beside the copy when
it exists beside the source tree: a block that names ../shared fails without it unless
SDS920_DOCS_WITHOUT_SHARED=1 (a user's clone), where it is reported skipped.
Exit 0 when every block passed, 1 otherwise; each failure names FILE:LINE.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

COMMANDS = ("sds920", "bash", "cmake", "ctest", "cd", "python3", "~/sds920/", "ls", "diff", "cmp")
DIRECTIVE = re.compile(r"<!--\s*doc-test:\s*(\w+)\s*(.*?)\s*-->")
TIMEOUT = 900


def is_command(line):
    s = line.strip()
    if s.startswith("$ "):
        return True
    return any(s == c or s.startswith(c + " ") or (c.endswith("/") and s.startswith(c)) for c in COMMANDS)


def command_text(line):
    s = line.strip()
    return s[2:] if s.startswith("$ ") else line


def is_synopsis(command):
    """`sds920 model odp [--cycles N] ...`: a usage line, checked against --help, not run."""
    return " [" in command or "|" in command.split("#")[0] and "[" in command


def blocks(path):
    """Yield (first line number, lines, directives) for each code block of a Markdown file."""
    lines = open(path, encoding="utf-8").read().split("\n")
    i, directives = 0, {}
    while i < len(lines):
        m = DIRECTIVE.search(lines[i])
        if m:
            directives[m.group(1)] = m.group(2)
            i += 1
            continue
        if lines[i].startswith("```"):
            tag = lines[i][3:].strip()
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            if tag != "text":
                yield i + 2, lines[i + 1:j], directives
            directives, i = {}, j + 1
            continue
        prev_blank = i == 0 or lines[i - 1].strip() == "" or DIRECTIVE.search(lines[i - 1])
        if lines[i].startswith("    ") and lines[i].strip() and prev_blank and not in_list(lines, i):
            j = i
            while j < len(lines) and (lines[j].startswith("    ") or lines[j].strip() == ""):
                j += 1
            while j > i and lines[j - 1].strip() == "":
                j -= 1
            yield i + 1, [l[4:] for l in lines[i:j]], directives
            directives, i = {}, j
            continue
        if lines[i].strip():
            directives = {}
        i += 1


def in_list(lines, i):
    """An indented line continuing a list item is not a code block."""
    k = i - 1
    while k >= 0 and lines[k].strip() == "":
        k -= 1
    return k >= 0 and re.match(r"\s*([-*]|\d+\.)\s", lines[k]) is not None and not lines[k].startswith("    ")


def split(block):
    """The commands (backslash continuations joined) and the shown output lines."""
    commands, shown, pending = [], [], None
    for line in block:
        if pending is not None:
            pending += "\n" + line
            if not line.rstrip().endswith("\\"):
                commands.append(pending)
                pending = None
            continue
        if is_command(line):
            line = command_text(line)
            if line.rstrip().endswith("\\"):
                pending = line
            else:
                commands.append(line)
        elif line.strip():
            shown.append(line.rstrip())
    if pending is not None:
        commands.append(pending)
    return commands, shown


INLINE = re.compile(r"`(sds920 [^`]*)`")


def inline_commands(path):
    """(line number, text) of every `sds920 ...` code span in the prose."""
    fence = False
    for n, line in enumerate(open(path, encoding="utf-8").read().split("\n"), 1):
        if line.startswith("```"):
            fence = not fence
        if fence or line.startswith("    "):
            continue
        for m in INLINE.finditer(line):
            yield n, m.group(1)


def check_inline(exe, text, helps):
    """A span names a real subcommand, and every --option it shows is one that command has."""
    words = text.replace("[", " ").replace("]", " ").split()
    if len(words) < 2 or words[1].startswith("-"):
        return None

    def help_of(path):
        key = " ".join(path)
        if key not in helps:
            r = subprocess.run([exe, *path, "--help"], capture_output=True, text=True, stdin=subprocess.DEVNULL)
            subs = re.findall(r"^  (\S+)", r.stdout.split("Subcommands:")[-1], re.M) if "Subcommands:" in r.stdout else []
            helps[key] = (r.stdout, subs) if r.returncode == 0 else None
        return helps[key]

    path = []
    for w in words[1:]:
        h = help_of(path)
        if h and re.fullmatch(r"[a-z][a-z0-9-]*", w) and w in h[1]:
            path.append(w)
        else:
            break
    if not path:
        return f"`{text}`: sds920 has no subcommand {words[1]}"
    name = "sds920 " + " ".join(path)
    for w in words[1 + len(path):]:
        opt = w.split("=")[0]
        if re.fullmatch(r"--[a-z0-9-]+", opt) and not re.search(re.escape(opt) + r"\b", help_of(path)[0]):
            return f"`{text}`: {name} has no option {opt}"
    return None


def copy_repo(src, dst):
    try:
        files = subprocess.run(["git", "-C", src, "ls-files", "-z", "--cached", "--others", "--exclude-standard"], check=True,
                               capture_output=True).stdout.decode().split("\0")
    except (OSError, subprocess.CalledProcessError):
        files = None
    if not files or files == [""]:
        shutil.copytree(src, dst, symlinks=True,
                        ignore=shutil.ignore_patterns("build*", ".git"))
        return
    for f in filter(None, files):
        s, d = os.path.join(src, f), os.path.join(dst, f)
        if not os.path.lexists(s):
            continue
        os.makedirs(os.path.dirname(d), exist_ok=True)
        if os.path.islink(s):
            os.symlink(os.readlink(s), d)
        else:
            shutil.copy2(s, d)


TIME = re.compile(r"\d+(?:\.\d+)?(?= ?(?:ms|s)\b| ?%)")


def same(shown, got, times):
    """A shown line equals a printed one; `...` in it stands for any text, and with
    `doc-test: times` a number before ms, s or % for any number (host times)."""
    if "..." not in shown and not times:
        return shown == got

    def literal(text):
        if not times:
            return re.escape(text)
        out, at = "", 0
        for m in TIME.finditer(text):
            out += re.escape(text[at:m.start()]) + r"\d+(?:\.\d+)?"
            at = m.end()
        return out + re.escape(text[at:])

    pattern = ".*".join(literal(p) for p in shown.split("..."))
    return re.fullmatch(pattern, got) is not None


def matches(shown, out, abridged, times=False):
    got = [l.rstrip() for l in out.split("\n") if l.strip()]
    if not abridged:
        return len(got) == len(shown) and all(same(s, g, times) for s, g in zip(shown, got))
    k = 0
    for line in got:
        if k < len(shown) and same(shown[k], line, times):
            k += 1
    return k == len(shown)


def main():
    if len(sys.argv) < 4:
        print(__doc__.strip().split("\n\n")[0], file=sys.stderr)
        return 2
    src, build, exe = (os.path.abspath(a) for a in sys.argv[1:4])
    listing = "--list" in sys.argv[4:]
    docs = [os.path.join(src, "README.md")] + sorted(
        os.path.join(src, "docs", f) for f in os.listdir(os.path.join(src, "docs")) if f.endswith(".md"))
    shared = os.path.join(os.path.dirname(src), "shared")
    without_shared = os.environ.get("SDS920_DOCS_WITHOUT_SHARED") == "1" or not os.path.isdir(shared)
    tmp = tempfile.mkdtemp(prefix="sds920-docs-")
    repo, home, bindir = os.path.join(tmp, "repo"), os.path.join(tmp, "home"), os.path.join(tmp, "bin")
    failures, ran, skipped = [], 0, 0
    try:
        if not listing:
            copy_repo(src, repo)
            os.makedirs(home)
            os.makedirs(bindir)
            os.symlink(build, os.path.join(repo, "build"))
            os.symlink(exe, os.path.join(bindir, "sds920"))
            if not without_shared:
                os.symlink(shared, os.path.join(tmp, "shared"))
        env = dict(os.environ, HOME=home, PATH=bindir + os.pathsep + os.environ["PATH"],
                   SDS920_DATA=repo)
        env.pop("SDS920_SHARED", None)
        for doc in docs:
            rel = os.path.relpath(doc, src)
            for line_no, block, directives in blocks(doc):
                commands, shown = split(block)
                if not commands or not is_command(block[0]):
                    continue
                where = f"{rel}:{line_no}"
                needs_shared = any("../shared" in c for c in commands)
                if "skip" in directives:
                    if not directives["skip"]:
                        failures.append(f"{where}: `doc-test: skip` without a reason")
                    print(f"[skip] {where}: {directives['skip']}")
                    skipped += 1
                    continue
                if needs_shared and without_shared:
                    print(f"[skip] {where}: needs ../shared, which is not beside the checkout")
                    skipped += 1
                    continue
                if all(is_synopsis(c) for c in commands):
                    errs = [e for e in (check_inline(exe, c.replace("\\\n", " "), {}) for c in commands) if e]
                    failures.extend(f"{where}: {e}" for e in errs)
                    if not errs and not listing:
                        print(f"[ok]   {where}: {len(commands)} usage line(s) checked against --help")
                    continue
                abridged = "abridged" in directives
                if listing:
                    print(f"[run]  {where}: {len(commands)} command(s), {len(shown)} shown line(s)"
                          + (" (abridged)" if abridged else ""))
                    continue
                script = "set -eo pipefail\n" + "\n".join(commands) + "\n"
                try:
                    r = subprocess.run(["bash", "-c", script], cwd=repo, env=env, stdin=subprocess.DEVNULL,
                                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                       timeout=TIMEOUT)
                except subprocess.TimeoutExpired:
                    failures.append(f"{where}: still running after {TIMEOUT} s:\n{script}")
                    continue
                ran += 1
                if r.returncode != 0:
                    failures.append(f"{where}: exit status {r.returncode}:\n{script}{r.stdout[-4000:]}")
                elif shown and not matches(shown, r.stdout, abridged, "times" in directives):
                    failures.append(f"{where}: the doc shows\n  " + "\n  ".join(shown)
                                    + "\nbut the commands print\n  "
                                    + "\n  ".join(r.stdout.rstrip().split("\n")[:40]))
                else:
                    print(f"[ok]   {where}: {len(commands)} command(s)" + (f", {len(shown)} lines shown" if shown else ""))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    helps, spans = {}, 0
    for doc in docs:
        for n, text in inline_commands(doc):
            spans += 1
            err = check_inline(exe, text, helps)
            if err:
                failures.append(f"{os.path.relpath(doc, src)}:{n}: {err}")
    print(f"{spans} inline command(s) checked against `sds920 SUB --help`")
    for f in failures:
        print("FAILED " + f, file=sys.stderr)
    if not listing:
        print(f"{ran} block(s) run, {skipped} skipped, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
