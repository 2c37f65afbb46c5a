#!/usr/bin/env python3
"""`--fast` in interactive mode (issue 18 item 4): the interactive operator keeps 920 time
in step with the wall clock unless --fast is given.

    python3 interactive_fast_test.py SDS920 WORKDIR

A FORTRAN loop of about 2 s of 920 time, then PAUSE 1, linked with `sds920 link` and run
by `sds920 operate SETUP.sim --interactive [--fast]` on a pseudo-terminal: without --fast
the PAUSE comes after at least the 920 time has passed on the wall clock; with --fast in
a small part of it. Exit 0 when both hold."""
import os
import pty
import select
import subprocess
import sys
import time

sds920, work = os.path.abspath(sys.argv[1]), sys.argv[2]
os.makedirs(work, exist_ok=True)
with open(os.path.join(work, "loop.f"), "w") as f:
    f.write("      X = 1.5\n      Y = 2.3\n      DO 10 I = 1, 2000\n   10 Z = X * Y\n"
            "      PAUSE 1\n      STOP\n      END\n")
with open(os.path.join(work, "loop.sim"), "w") as f:
    f.write("set cpu 8k\nload loop.img\n")
subprocess.run([sds920, "link", "loop.f", "-o", "loop.img"], cwd=work, check=True)
# The 920 time to the PAUSE, from the same program under `go` (which reports it).
r = subprocess.run([sds920, "go", "loop.f", "--max-seconds", "60"], cwd=work, capture_output=True, text=True)
pause_line = [l for l in r.stderr.splitlines() if l.startswith("PAUSE 1,")]
assert pause_line, r.stderr
emulated = float(pause_line[0].split("920 time ")[1].split()[0])
assert emulated > 1.0, pause_line


def host_seconds_to_pause(fast):
    args = [sds920, "operate", "loop.sim", "--interactive"] + (["--fast"] if fast else [])
    pid, fd = pty.fork()
    if pid == 0:
        os.chdir(work)
        os.execv(sds920, args)
    t0, out = time.time(), b""
    while time.time() - t0 < 120 and b"NOP 1)" not in out:
        ready, _, _ = select.select([fd], [], [], 0.2)
        if ready:
            try:
                out += os.read(fd, 4096)
            except OSError:
                break
    took = time.time() - t0
    os.write(fd, b"\x11")  # ^Q: quit
    os.waitpid(pid, 0)
    assert b"NOP 1)" in out, out.decode(errors="replace")
    return took


slow, fast = host_seconds_to_pause(False), host_seconds_to_pause(True)
print(f"920 time to PAUSE 1: {emulated:.3f} s; host: {slow:.3f} s paced, {fast:.3f} s with --fast")
ok = slow >= emulated * 0.95 and fast < slow / 4
sys.exit(0 if ok else 1)
