"""cdp.py -- headless Chromium driven over the DevTools protocol, with the Python
standard library only (CI has Debian's chromium and python3, nothing from npm or pip).

    with Browser("/usr/bin/chromium") as b:
        page = b.new_page()
        page.navigate("http://127.0.0.1:8000/")
        page.wait_for("window.sds920 && window.sds920.ready", timeout=60)
        page.evaluate("sds920.state().seconds")          # -> a Python value
        png = page.screenshot()                           # PNG bytes
        width, height, channels, rows = decode_png(png)  # 8-bit RGB(A) rows

The websocket is the minimum RFC 6455 needs for this: the opening handshake, masked
client frames, the server's frames (fragmented or not), ping answered with pong.
"""

import base64
import json
import os
import re
import shutil
import socket
import struct
import subprocess
import tempfile
import time
import zlib


class CdpError(RuntimeError):
    pass


class WebSocket:
    def __init__(self, url, timeout=30):
        m = re.match(r"ws://([^:/]+):(\d+)(/.*)", url)
        if not m:
            raise CdpError("not a ws:// URL: " + url)
        host, port, path = m.group(1), int(m.group(2)), m.group(3)
        self.sock = socket.create_connection((host, port), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall(("GET %s HTTP/1.1\r\nHost: %s:%d\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                           "Sec-WebSocket-Key: %s\r\nSec-WebSocket-Version: 13\r\n\r\n" % (path, host, port, key))
                          .encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise CdpError("the DevTools websocket closed during the handshake")
            head += chunk
        head, self.rest = head.split(b"\r\n\r\n", 1)
        if b" 101 " not in head.split(b"\r\n")[0]:
            raise CdpError("websocket handshake refused: " + head.decode(errors="replace"))

    def _read(self, n):
        while len(self.rest) < n:
            chunk = self.sock.recv(1 << 20)
            if not chunk:
                raise CdpError("the DevTools websocket closed")
            self.rest += chunk
        out, self.rest = self.rest[:n], self.rest[n:]
        return out

    def send(self, text, opcode=0x1):
        data = text.encode() if isinstance(text, str) else text
        n = len(data)
        head = bytes([0x80 | opcode])
        if n < 126:
            head += bytes([0x80 | n])
        elif n < 1 << 16:
            head += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            head += bytes([0x80 | 127]) + struct.pack(">Q", n)
        mask = os.urandom(4)
        self.sock.sendall(head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def recv(self):
        message = b""
        while True:
            b0, b1 = self._read(2)
            opcode, n = b0 & 0x0F, b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            mask = self._read(4) if b1 & 0x80 else None
            data = self._read(n)
            if mask:
                data = bytes(b ^ mask[i % 4] for i, b in enumerate(data))
            if opcode == 0x9:  # ping
                self.send(data, opcode=0xA)
                continue
            if opcode == 0x8:
                raise CdpError("the DevTools websocket was closed by the browser")
            message += data
            if b0 & 0x80:
                return message.decode()

    def close(self):
        try:
            self.sock.close()
        except OSError:
            pass


class Page:
    def __init__(self, browser, session):
        self.browser, self.session = browser, session
        self.console = []  # the page's console messages and exceptions

    def send(self, method, **params):
        return self.browser.send(method, params, self.session)

    def navigate(self, url):
        self.send("Page.navigate", url=url)

    def evaluate(self, expression, timeout=None):
        """The value of a JavaScript expression (awaited if it is a promise)."""
        r = self.browser.send("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                    "awaitPromise": True}, self.session, timeout=timeout)
        if "exceptionDetails" in r:
            d = r["exceptionDetails"]
            raise CdpError("in the page: %s: %s" % (expression, d.get("exception", {}).get("description", d.get("text"))))
        return r["result"].get("value")

    def wait_for(self, expression, timeout=60, poll=0.1):
        t0 = time.monotonic()
        while True:
            v = self.evaluate("(function(){try{return %s}catch(e){return false}})()" % expression)
            if v:
                return v
            if time.monotonic() - t0 > timeout:
                raise CdpError("timed out after %g s waiting for %s; the page said:\n%s"
                               % (timeout, expression, "\n".join(self.console[-20:])))
            time.sleep(poll)

    def screenshot(self, clip=None):
        params = {"format": "png"}
        if clip:
            params["clip"] = dict(clip, scale=1)
        return base64.b64decode(self.send("Page.captureScreenshot", **params)["data"])


class Browser:
    def __init__(self, chromium, width=1420, height=1000):
        self.chromium, self.width, self.height = chromium, width, height
        self.next_id = 0
        self.pages = {}

    def __enter__(self):
        self.profile = tempfile.mkdtemp(prefix="sds920-chromium-")
        self.proc = subprocess.Popen(
            [self.chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--disable-dev-shm-usage", "--user-data-dir=" + self.profile, "--remote-debugging-port=0",
             "--window-size=%d,%d" % (self.width, self.height), "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        url, seen, t0 = None, [], time.monotonic()
        while url is None:
            line = self.proc.stderr.readline().decode(errors="replace")
            if not line and self.proc.poll() is not None:
                raise CdpError("chromium exited (%s):\n%s" % (self.proc.returncode, "".join(seen[-20:])))
            seen.append(line)
            m = re.search(r"DevTools listening on (ws://\S+)", line)
            if m:
                url = m.group(1)
            if time.monotonic() - t0 > 60:
                raise CdpError("chromium did not open its DevTools port:\n" + "".join(seen[-20:]))
        self.ws = WebSocket(url)
        return self

    def __exit__(self, *exc):
        try:
            self.ws.close()
        finally:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
            shutil.rmtree(self.profile, ignore_errors=True)

    def send(self, method, params=None, session=None, timeout=None):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        self.ws.send(json.dumps(msg))
        self.ws.sock.settimeout(timeout or 600)
        while True:
            r = json.loads(self.ws.recv())
            if r.get("id") == self.next_id:
                if "error" in r:
                    raise CdpError("%s: %s" % (method, r["error"].get("message")))
                return r.get("result", {})
            self.event(r)

    def event(self, r):
        page = self.pages.get(r.get("sessionId"))
        if not page:
            return
        m, p = r.get("method"), r.get("params", {})
        if m == "Runtime.consoleAPICalled":
            page.console.append(" ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", [])))
        elif m == "Runtime.exceptionThrown":
            page.console.append("exception: " + p["exceptionDetails"].get("exception", {}).get("description", ""))

    def new_page(self):
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        page = Page(self, session)
        self.pages[session] = page
        page.send("Page.enable")
        page.send("Runtime.enable")
        page.send("Emulation.setDeviceMetricsOverride", width=self.width, height=self.height, deviceScaleFactor=1,
                  mobile=False)
        return page


def decode_png(data):
    """(width, height, channels, rows): rows[y] holds width * channels values
    (8-bit RGB or RGBA, non-interlaced: what Chromium writes)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise CdpError("not a PNG")
    pos, idat, width = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or color not in (2, 6) or interlace:
                raise CdpError("PNG kind not handled: depth %d, color %d, interlace %d" % (depth, color, interlace))
            channels = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 0xFF
            elif f == 2:
                line[i] = (line[i] + b) & 0xFF
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 0xFF
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xFF
        rows.append(bytes(line))
        prev = line
    return width, height, channels, rows
