#!/usr/bin/env python3
"""browser_test.py -- the web page (web/, docs/WEB.md) in headless Chromium, driven
through its own controls over the DevTools protocol (cdp.py), against the native
`sds920` on the same machine:

  * the page loads, builds the memo's program and is ready (load time);
  * the Appendix E start played at full speed types, byte for byte, the transcript of
    `sds920 reproduce idp`, in the same 920 time and the same number of instructions;
  * by hand: at PAUSE 7 breakpoint switch 3 (clicked on the panel) makes the program type
    the "1/" parameter block before PAUSE 15, and without it there is none; the program
    then waits for keys typed on the paper and reads them;
  * the outer-dead-point start of §5.1 types what `sds920 reproduce odp --cycles 2`
    types, and a screenshot of the panel shows the oscilloscope's traces (a pixel count);
  * at 1965 speed the 920's clock keeps to the wall clock; the free console runs `go`
    until HALT is pressed;
and prints the figures: .wasm size, load time, instructions per second in the browser
and natively (bench/bench_web.cpp: the same front panel, run after the page).

    browser_test.py --site build/web-site/web/site --sds920 build/app/sds920 \
        [--bench build/bench/bench_web] [--screenshot out.png]

Exit status 77 (CTest: skipped) when Chromium or the built site is not there because
emscripten or chromium is not installed; any failed check is status 1.
"""

import argparse
import functools
import http.server
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cdp import Browser, CdpError, decode_png  # noqa: E402

SKIP = 77


def skip(why):
    print("SKIPPED: " + why)
    sys.exit(SKIP)


class Failed(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failed(what)
    print("ok   " + what)


def serve(site):
    handler = functools.partial(QuietHandler, directory=site)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    extensions_map = dict(http.server.SimpleHTTPRequestHandler.extensions_map, **{".wasm": "application/wasm"})

    def log_message(self, *args):
        pass


def native(sds920, work):
    """The native runs the page is compared with, and the native speed."""
    ref = {}
    for mode, extra in (("idp", []), ("odp", ["--cycles", "2"])):
        out = os.path.join(work, mode)
        subprocess.run([sds920, "reproduce", mode, "--quiet", "--out", out] + extra, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(os.path.join(out, "typewriter.txt"), newline="") as f:
            ref[mode] = f.read()
        with open(os.path.join(out, "timing.json")) as f:
            ref[mode + "_timing"] = json.load(f)
    return ref


def native_speed(bench):
    """bench_web's median instructions per second (wall and CPU) for the IDP and ODP starts:
    the same FrontPanel, natively."""
    out = subprocess.run([bench, "--benchmark_format=json", "--benchmark_repetitions=3",
                          "--benchmark_report_aggregates_only=true"], check=True, capture_output=True, text=True)
    speed = {}
    for b in json.loads(out.stdout)["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        mode = "idp" if "/idp" in b["name"] else "odp"
        speed[mode] = b["instructions_per_s"]
        # The CPU's share: the same instructions over the benchmark's CPU time.
        speed[mode + "_cpu"] = b["instructions"] / (b["cpu_time"] / 1e3)
    return speed


def thread_time(page):
    """CPU seconds of the page's main thread (the wasm runs there, and the drawing)."""
    return next(m["value"] for m in page.send("Performance.getMetrics")["metrics"] if m["name"] == "ThreadTime")


def wait_idle(page, timeout=600):
    page.wait_for("sds920.ready && !sds920.busy", timeout)


def eventually(page, expression, timeout=10):
    """Whether the expression becomes true within the timeout (the page draws at its next frame)."""
    try:
        page.wait_for(expression, timeout)
        return True
    except CdpError:
        return False


def click(page, element_id):
    page.evaluate("document.getElementById(%s).click()" % json.dumps(element_id))


def start(page, mode, speed="0"):
    page.evaluate("document.getElementById('speed').value = %s; document.getElementById('speed')"
                  ".dispatchEvent(new Event('change')); document.getElementById('procedure').value = %s; "
                  "document.getElementById('start').click()" % (json.dumps(speed), json.dumps(mode)))


def console_line(page, line):
    page.evaluate("(() => { const i = document.getElementById('console-in'); i.value = %s; "
                  "i.dispatchEvent(new KeyboardEvent('keydown', {key: 'Enter', bubbles: true})); })()"
                  % json.dumps(line))


def state(page):
    return page.evaluate("sds920.state()")


def run(args):
    page_url = None
    work = tempfile.mkdtemp(prefix="sds920-web-test-")
    server = serve(args.site)
    page_url = "http://127.0.0.1:%d/" % server.server_address[1]
    figures = {"wasm_bytes": os.path.getsize(os.path.join(args.site, "sds920.wasm")),
               "data_bytes": os.path.getsize(os.path.join(args.site, "sds920.data"))}
    try:
        ref = native(args.sds920, work)
        with Browser(args.chromium) as b:
            page = b.new_page()
            page.send("Performance.enable")
            t0 = time.monotonic()
            page.navigate(page_url)
            page.wait_for("window.sds920 && (sds920.ready || sds920.error)", 180)
            check(page.evaluate("sds920.error") is None, "the page loads and builds the memo's program")
            figures["load_ms"] = page.evaluate("sds920.loadMs")
            figures["build_ms"] = page.evaluate("sds920.buildMs")

            # ---- the Appendix E start, played, as fast as possible
            start(page, "idp")
            wait_idle(page)
            last = page.evaluate("sds920.last")
            s = state(page)
            paper = page.evaluate("sds920.paper()")
            check(last["ending"] == "stopped by the procedure", "idp-start.op plays to its end (the RPM line)")
            check(paper == ref["idp"], "the page's transcript is reproduce idp's, byte for byte (%d characters)"
                  % len(paper))
            for line in ("  725.16990", "2/  150.0000  150.0000   60.0000    0.3000    1.3337  337.7682   21.5102",
                         "COMP OUTL    2.1188   97.9233   24.3533  150.0000", " 1666 RPM"):
                check(line in paper, "the paper holds %r" % line)
            t = ref["idp_timing"]
            check(s["instructions"] == t["instructions"], "the same %d instructions" % t["instructions"])
            check(abs(s["seconds"] - t["emulated_seconds_total"]) < 1e-6,
                  "the same 920 time, %.6f s" % t["emulated_seconds_total"])
            check(page.evaluate("document.getElementById('paper').textContent.includes('1666 RPM')"),
                  "the paper on the page shows it")
            figures["idp_first_busy_ms"] = last["busyMs"]
            # Again, the browser's compiler having optimized the code the first run used
            # (it starts with a quick baseline compilation).
            cpu0 = thread_time(page)
            start(page, "idp")
            wait_idle(page)
            figures["idp_thread_cpu_ms"] = (thread_time(page) - cpu0) * 1e3
            last = page.evaluate("sds920.last")
            check(page.evaluate("sds920.paper()") == ref["idp"], "played again: the same transcript")
            figures["idp_page_ms"] = last["ms"]
            figures["idp_busy_ms"] = last["busyMs"]
            figures["idp_instructions"] = last["instructions"]

            # ---- by hand: breakpoint switch 3 at PAUSE 7, then the keyboard
            for sw3 in (True, False):
                start(page, "idp-hand")
                wait_idle(page)
                check(state(page)["pause"] == 7 and page.evaluate("document.getElementById('pause').textContent") == "7",
                      "by hand: the panel shows PAUSE 7")
                before = state(page)["paperLength"]
                if sw3:
                    click(page, "bpt3")
                    check(state(page)["sw3"] == 1 and
                          page.evaluate("document.getElementById('bpt3').getAttribute('aria-pressed')") == "true",
                          "the toggle sets breakpoint switch 3")
                click(page, "run")
                wait_idle(page, 120)
                s = state(page)
                typed = page.evaluate("sds920.paper()")[int(before):]
                check(s["pause"] == 15, "RUN: the program goes on to PAUSE 15")
                check(("1/" in typed) == sw3, "S SW 3 %s: the \"1/\" parameter block %s typed"
                      % (("set", "is") if sw3 else ("reset", "is not")))
            click(page, "bpt4")
            click(page, "bpt1")
            click(page, "run")
            wait_idle(page, 120)
            check(state(page)["pause"] == 3, "S SW 4 reset, S SW 1 set, RUN: PAUSE 3 (the inner dead point)")
            click(page, "run")
            page.wait_for("sds920.state().waitingKey === 1", 120)
            check(eventually(page, "document.getElementById('key-lamp').classList.contains('on')"),
                  "after L,C[L] the program waits for a key, and the KEYBOARD lamp says so")
            page.evaluate("(() => { const p = document.getElementById('paper'); for (const k of "
                          "['3', ',', '1', '5', '0', '.', ',', 'Enter']) p.dispatchEvent(new KeyboardEvent("
                          "'keydown', {key: k, bubbles: true})); })()")
            wait_idle(page, 120)
            check(state(page)["pause"] == 3 and "L,C[L]\r\n\r\n3,150.,\r\n" in page.evaluate("sds920.paper()"),
                  "the keys typed on the paper are read: 3,150., and PAUSE 3 again")

            # ---- the outer-dead-point start, played, halted by hand, and a screenshot of it
            # (taken after HALT: the page runs some 6,000 s of 920 time a second, so the
            # second or two a screenshot takes would carry the run to its 6,000-s limit)
            start(page, "odp")
            page.wait_for("sds920.paper().split('RPM').length > 2", 600)
            click(page, "halt")
            wait_idle(page, 120)
            if args.screenshot:
                with open(args.screenshot, "wb") as f:
                    f.write(page.screenshot())
            s = state(page)
            figures["odp_instructions_per_s"] = page.evaluate("sds920.last.instructions / sds920.last.busyMs * 1000")
            check(page.evaluate("sds920.last.ending") == "HALT pressed", "HALT ends the procedure")
            check(page.evaluate("sds920.paper()").startswith(ref["odp"]),
                  "the ODP start types what reproduce odp --cycles 2 types (%d characters)" % len(ref["odp"]))
            rect = page.evaluate("(() => { const r = document.getElementById('scope-canvas').getBoundingClientRect();"
                                 " return {x: r.left, y: r.top, width: r.width, height: r.height}; })()")
            w, h, ch, rows = decode_png(page.screenshot(rect))
            bright = sum(1 for row in rows for i in range(0, w * ch, ch) if row[i + 1] > 200 and row[i] < 200)
            check(s["samples"] > 1000, "the D-A converter has %d samples" % s["samples"])
            check(bright > 1000, "the screenshot's oscilloscope shows traces: %d bright green pixels of %d"
                  % (bright, w * h))

            # ---- 1965 speed: the 920's clock keeps to the wall clock
            start(page, "odp", speed="1")
            time.sleep(2)
            e0, t0 = state(page)["seconds"], time.monotonic()
            time.sleep(3)
            e1, t1 = state(page)["seconds"], time.monotonic()
            click(page, "halt")
            wait_idle(page, 60)
            ratio = (e1 - e0) / (t1 - t0)
            figures["ratio_at_1965_speed"] = ratio
            check(0.6 < ratio < 1.4, "at 1965 speed 3 s of wall time are %.2f s of 920 time" % (e1 - e0))

            # ---- the free console: go runs until HALT
            start(page, "console")
            wait_idle(page, 60)
            console_line(page, "d 100 BRU 100")
            wait_idle(page, 60)
            console_line(page, "go 100")
            page.wait_for("sds920.busy && sds920.state().running === 1", 30)
            time.sleep(0.5)
            click(page, "halt")
            wait_idle(page, 60)
            console_line(page, "ex p")
            wait_idle(page, 60)
            out = page.evaluate("document.getElementById('console-out').textContent")
            check("Simulation stopped, P: 00100 (BRU 100)" in out, "the console's go runs until HALT is pressed")
            check("P:\t00100" in out, "ex p answers as SIMH does")
            check(not [m for m in page.console if m.startswith("exception")], "no exception in the page")
    finally:
        server.shutdown()
        shutil.rmtree(work, ignore_errors=True)
    speed = native_speed(args.bench) if args.bench else None
    page_ips = figures["idp_instructions"] / (figures["idp_busy_ms"] / 1000)
    first_ips = figures["idp_instructions"] / (figures["idp_first_busy_ms"] / 1000)
    print("figures: %s" % json.dumps(figures))
    print("sds920.wasm %.2f MB (sds920.data %.0f kB); page ready %.0f ms after navigation (of which the memo's "
          "program built in %.0f ms)" % (figures["wasm_bytes"] / 1e6, figures["data_bytes"] / 1e3,
                                           figures["load_ms"], figures["build_ms"]))
    print("IDP start: %.1f M instructions/s in the browser (%.0f ms running, %.0f ms with the page's turns; "
          "the first run %.1f M/s); over the page thread's CPU time (with the drawing) %.1f M/s"
          % (page_ips / 1e6, figures["idp_busy_ms"], figures["idp_page_ms"], first_ips / 1e6,
             figures["idp_instructions"] / (figures["idp_thread_cpu_ms"] / 1e3) / 1e6))
    print("ODP start: %.1f M instructions/s in the browser" % (figures["odp_instructions_per_s"] / 1e6))
    if speed:
        print("native (bench_web, medians of 3): IDP %.1f M/s (CPU time: %.1f M/s), ODP %.1f M/s (CPU time: %.1f M/s)"
              % (speed["idp"] / 1e6, speed["idp_cpu"] / 1e6, speed["odp"] / 1e6, speed["odp_cpu"] / 1e6))
    print("load: %s" % open("/proc/loadavg").read().strip() if os.path.exists("/proc/loadavg") else "")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--site", required=True)
    ap.add_argument("--sds920", required=True)
    ap.add_argument("--chromium")
    ap.add_argument("--screenshot")
    ap.add_argument("--bench", help="bench_web, for the native figures beside the browser's")
    args = ap.parse_args()
    args.site, args.sds920 = os.path.abspath(args.site), os.path.abspath(args.sds920)
    if args.bench and not os.path.exists(args.bench):
        args.bench = None
    args.chromium = args.chromium or shutil.which("chromium") or shutil.which("chromium-browser")
    if not args.chromium:
        skip("chromium is not installed (Debian: apt-get install chromium); the web page is not tested")
    if not os.path.exists(os.path.join(args.site, "sds920.wasm")):
        if not shutil.which("emcc"):
            skip("emscripten is not installed (Debian: apt-get install emscripten): no web page to test")
        print("FAILED: no web page at %s (web_site should have built it)" % args.site)
        return 1
    try:
        run(args)
    except (Failed, CdpError, subprocess.CalledProcessError) as e:
        print("FAILED: %s" % e)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
