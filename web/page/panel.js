// panel.js — the page side of the SDS 920 console (docs/WEB.md). It draws what the
// emulator in sds920.wasm holds and sends it the user's actions through the C functions
// of web/main.cpp; it emulates nothing and answers no halt: the operator's procedures
// run in the wasm (emulator/operator.h), and between them the user is the operator.
//
//   sds920.start("idp")    the Appendix E start, played (idp-hand: you are the operator,
//                          odp: §5.1's outer-dead-point start, console: a free console)
//   sds920.state()         registers, 920 clock, what the machine does (web/main.cpp)
//   sds920.paper()         the typewriter's paper, as `sds920 reproduce` writes it
'use strict';

// sds_state()'s doubles, in web/main.cpp's order.
const STATE = ['a', 'b', 'x', 'p', 'ov', 'sw1', 'sw2', 'sw3', 'sw4', 'cycles', 'instructions', 'seconds',
  'running', 'standing', 'pause', 'stopReason', 'waitingKey', 'keysPending', 'paperLength', 'samples',
  'scopeErased', 'strokes', 'penX', 'penY', 'penDown', 'busyMs', 'buildMs', 'ending', 'scopeXY', 'scopeOrigin'];
// Operator::Ending, in emulator/operator.h's order.
const ENDING = ['not run', 'stopped by the procedure', 'at its limit', 'HALT pressed', 'a stop it has no answer for',
  'interrupted', 'a bad start', 'an action failed'];
const PROCEDURES = {
  'idp': { play: 'idp-start.op', halts: 0, show: 'idp-start.op' },
  'idp-hand': { play: 'idp-start.op', halts: 1, show: 'idp-start.txt' },
  'odp': { play: 'odp-start.op', halts: 0, show: 'odp-start.op' },
  'console': { play: null, show: null },
};
const $ = (id) => document.getElementById(id);

const sds920 = {
  ready: false,      // the program is built and a machine loaded
  loadMs: 0,         // from the navigation's start to ready
  buildMs: 0,        // of that: compiling, assembling and linking the memo's program
  playing: null,     // the procedure the operator plays now
  busy: false,       // a call that runs the machine is in progress
  last: null,        // the last run: {what, ms, busyMs, instructions, seconds, ending}
  error: null,
  state,
  paper: () => Module.UTF8ToString(Module._sds_paper(0), state().paperLength),
  start,
  command: (line) => runCommand(line),
};
window.sds920 = sds920;

var Module = {
  print: (t) => log(t + '\n'),
  printErr: (t) => log(t + '\n'),
  onRuntimeInitialized: boot,
  onAbort: (what) => fail('the emulator stopped: ' + what),
};

function state() {
  const p = Module._sds_state() >> 3, h = Module.HEAPF64, s = {};
  STATE.forEach((name, i) => { s[name] = h[p + i]; });
  return s;
}

function fail(text) {
  sds920.error = text;
  $('status').textContent = text;
}

// ---- starting ------------------------------------------------------------------------

function boot() {
  if (Module._sds_build()) {
    fail('the memo\'s program did not build: ' + Module.UTF8ToString(Module._sds_text()));
    return;
  }
  sds920.buildMs = state().buildMs;
  sds920.loadMs = performance.now();
  sds920.ready = true;
  buildPanel();
  resetViews();
  setSpeed();
  controls();
  $('status').textContent = 'ready: choose what to run and press Start';
  requestAnimationFrame(frame);
}

// Runs a wasm function that may run the machine; the page stays live meanwhile. Only
// these go through ccall: a ccall made while a run is suspended would take over the
// run's promise (Emscripten's Asyncify.whenDone), so everything else calls Module._sds_*
// with numbers.
async function call(fn, args, what) {
  sds920.busy = true;
  $('stop-message').textContent = '';
  controls();
  const s0 = state(), t0 = performance.now();
  try {
    return await Module.ccall(fn, 'number', args.map((a) => typeof a === 'string' ? 'string' : 'number'), args,
      { async: true });
  } finally {
    const s1 = state();
    sds920.last = { what, ms: performance.now() - t0, busyMs: s1.busyMs - s0.busyMs,
      instructions: s1.instructions - s0.instructions, seconds: s1.seconds - s0.seconds,
      ending: ENDING[s1.ending] };
    sds920.busy = false;
    controls();
    draw();
  }
}

async function start(mode) {
  if (!sds920.ready || sds920.busy) return;
  const p = PROCEDURES[mode];
  Module._sds_new_machine();
  setSpeed();
  resetViews();
  showProcedure(p.show);
  if (!p.play) {
    log('[a new 920 with the memo\'s program loaded (P at its start); try: ex p, step, c, att cr ..., go 200]\n');
    $('console-in').focus();
    return;
  }
  sds920.playing = p.play;
  try {
    await call('sds_play', [p.play, p.halts], p.play);
  } finally {
    sds920.playing = null;
  }
  log('[operator: ' + p.play + ' ended: ' + ENDING[state().ending] + ']\n');
  if (mode === 'idp-hand') {
    log('[you are the operator from here: idp-start.txt step 4 (SET S SW 3, RUN) ...]\n');
    $('paper').focus();
  }
  controls();
}

async function runCommand(line) {
  if (!sds920.ready || sds920.busy) return 1;
  log('sim> ' + line + '\n');
  return call('sds_command', [line], line);
}

function setSpeed() { Module._sds_speed(Number($('speed').value)); }

function showProcedure(name) {
  $('procedure-name').textContent = name ? 'listings/procedures/' + name : 'The free console';
  $('procedure-body').textContent = name
    ? Module.FS.readFile('/sds920/listings/procedures/' + name, { encoding: 'utf8' })
    : 'The SIMH command language as sds920 sim speaks it: d, ex, go, c, step, br, nobr,\n' +
      'set cpu ..., show cpu history, att cr FILE, boot cr, reset, type "TEXT" ...\n' +
      'The memo\'s decks are in /sds920/listings/data, its procedures in /sds920/listings/procedures.';
}

// ---- the console: lamps, switches, buttons -------------------------------------------

const lamps = {};

function buildPanel() {
  for (const el of document.querySelectorAll('.register')) {
    const reg = el.dataset.reg, bits = reg === 'p' ? 14 : 24, box = el.querySelector('.lamps');
    lamps[reg] = [];
    // Bit 0 (the sign) at the left; grouped in threes from the right, as octal digits.
    let group = null;
    for (let bit = 0; bit < bits; ++bit) {
      if ((bits - bit) % 3 === 0 || bit === 0) {
        group = document.createElement('span');
        group.className = 'group';
        box.appendChild(group);
      }
      const l = document.createElement('span');
      l.className = 'lamp';
      group.appendChild(l);
      lamps[reg].push(l);
    }
    lamps[reg].value = -1;
  }
  for (const b of document.querySelectorAll('button.toggle'))
    b.addEventListener('click', () => {
      const on = b.getAttribute('aria-pressed') !== 'true';
      Module._sds_switch(Number(b.dataset.n), on ? 1 : 0);
      log('[breakpoint switch ' + b.dataset.n + (on ? ' on]\n' : ' off]\n'));
      draw();
    });
  $('run').addEventListener('click', () => runCommand('c'));
  $('step').addEventListener('click', () => runCommand('step'));
  $('fill').addEventListener('click', () => runCommand('boot cr'));
  $('halt').addEventListener('click', () => Module._sds_halt());
  $('start').addEventListener('click', () => start($('procedure').value));
  $('speed').addEventListener('change', setSpeed);
  $('erase').addEventListener('click', () => Module._sds_erase_scope());
  $('scope-mode').addEventListener('change', () => {
    Module._sds_scope_xy($('scope-mode').value === 'xy' ? 1 : 0);
    scope.redraw = true;
  });
  $('origin').addEventListener('input', () => {
    Module._sds_scope_origin(Number($('origin').value));
    scope.redraw = true;
  });
  $('console-in').addEventListener('keydown', (e) => {
    if (e.key !== 'Enter' || sds920.busy) return;
    const line = e.target.value;
    e.target.value = '';
    runCommand(line);
  });
  $('paper').addEventListener('keydown', keyAtTypewriter);
}

function controls() {
  const ready = sds920.ready, busy = sds920.busy;
  for (const id of ['run', 'step', 'fill', 'start']) $(id).disabled = !ready || busy;
  $('halt').disabled = !ready || !busy;
  $('console-in').disabled = !ready || busy;
}

function setLamps(reg, value) {
  const row = lamps[reg];
  if (row.value === value) return;
  row.value = value;
  const n = row.length;
  for (let i = 0; i < n; ++i) row[i].classList.toggle('on', Math.floor(value / 2 ** (n - 1 - i)) % 2 === 1);
  const el = document.querySelector('.register[data-reg="' + reg + '"]');
  el.querySelector('.octal').textContent = value.toString(8).padStart(n === 14 ? 5 : 8, '0');
  el.querySelector('.decimal').textContent = n === 14 ? String(value) : String(value >= 2 ** 23 ? value - 2 ** 24 : value);
}

function drawPanel(s) {
  for (const r of ['a', 'b', 'x', 'p']) setLamps(r, s[r]);
  $('ov').classList.toggle('on', s.ov === 1);
  $('run-lamp').classList.toggle('on', s.running === 1 && s.waitingKey !== 1);
  $('key-lamp').classList.toggle('on', s.waitingKey === 1);
  $('pause').textContent = s.pause >= 0 ? String(s.pause) : '–';
  for (let n = 1; n <= 4; ++n) $('bpt' + n).setAttribute('aria-pressed', s['sw' + n] === 1 ? 'true' : 'false');
  $('paper').classList.toggle('waiting', s.waitingKey === 1);
  $('keyboard-status').textContent = s.waitingKey === 1 ? 'the program waits for a key: click the paper and type'
    : s.keysPending > 0 ? s.keysPending + ' keys not yet read' : '';
  let status;
  if (sds920.error) status = sds920.error;
  else if (sds920.playing) status = 'the operator plays ' + sds920.playing + ' (the switches are yours too; HALT ends it)';
  else if (s.waitingKey === 1) status = 'running: the program waits for a key';
  else if (s.running === 1) status = 'running';
  else if (s.standing === 1) status = 'standing where the procedure ended, the program running: RUN goes on, HALT stops it';
  else if (s.pause >= 0) status = 'halted at PAUSE ' + s.pause + ': set the switches, press RUN';
  else status = 'halted';
  $('status').textContent = status;
}

// ---- the typewriter --------------------------------------------------------------------

const paper = { length: 0 };

function drawPaper(s) {
  const el = $('paper');
  if (s.paperLength < paper.length) el.textContent = '', paper.length = 0;
  if (s.paperLength === paper.length) return;
  const text = Module.UTF8ToString(Module._sds_paper(paper.length), s.paperLength - paper.length);
  paper.length = s.paperLength;
  const atEnd = el.scrollTop + el.clientHeight >= el.scrollHeight - 4;
  el.appendChild(document.createTextNode(text.replace(/\r/g, '').replace(/\x08/g, '')));
  if (atEnd) el.scrollTop = el.scrollHeight;
}

function keyAtTypewriter(e) {
  if (!sds920.ready || sds920.playing || e.ctrlKey || e.metaKey || e.altKey) return;
  const key = e.key === 'Enter' ? '\r' : e.key === 'Tab' ? '\t' : e.key.length === 1 ? e.key : null;
  if (key === null) return;
  e.preventDefault();
  if (Module._sds_key(key.codePointAt(0)))
    log('[' + Module.UTF8ToString(Module._sds_text()) + ']\n');
}

// ---- the oscilloscope: a storage tube, a sweep or XY -----------------------------------
//
// It shows the D-A converter's samples from the last ERASE as the Machine's pictures do
// (docs/DA-CONVERTER.md): the sweep channels 4-6 (and 1-2 dimmer) against 920 time, ±10 V
// up, the sweep's span doubling as the run outgrows it; XY a dot at every update of
// channel 6 (across) for channel 4 and one for channel 5 (up), 1 V an inch, 0 V of the
// vertical at the position control (io::scope_xy_dots).

const scope = { done: 0, base: -1, xy: -1, t0: 0, span: 0, v: [0, 0, 0, 0, 0, 0, 0], redraw: true };
const PX = 40;  // pixels an inch on the 10 x 10 in faces (400 px)
const SWEEP_S = 60;  // the sweep's first span, 920 seconds

function clearScope(ctx, xy) {
  ctx.fillStyle = '#020a04';
  ctx.fillRect(0, 0, 400, 400);
  ctx.strokeStyle = 'rgba(90, 160, 110, 0.3)';
  ctx.lineWidth = 1;
  for (let i = 1; i < 10; ++i) {
    ctx.beginPath(); ctx.moveTo(i * PX + 0.5, 0); ctx.lineTo(i * PX + 0.5, 400); ctx.stroke();
    if (xy || i % 2 === 0) { ctx.beginPath(); ctx.moveTo(0, i * PX + 0.5); ctx.lineTo(400, i * PX + 0.5); ctx.stroke(); }
  }
}

// Samples [from, to) as records of (seconds, channel, volts), in chunks.
function forSamples(from, to, f) {
  while (from < to) {
    const p = Module._sds_samples(from, Math.min(to - from, 50000)) >> 3, n = Module._sds_count(), h = Module.HEAPF64;
    if (n === 0) break;
    for (let i = 0; i < n; ++i) f(h[p + 3 * i], h[p + 3 * i + 1], h[p + 3 * i + 2]);
    from += n;
  }
}

function drawScope(s) {
  const ctx = $('scope-canvas').getContext('2d');
  if (scope.redraw || s.scopeErased !== scope.base || s.samples < scope.done || s.scopeXY !== scope.xy) {
    scope.base = s.scopeErased, scope.done = s.scopeErased, scope.xy = s.scopeXY;
    scope.v.fill(0), scope.span = SWEEP_S, scope.t0 = -1, scope.redraw = false;
    $('scope-mode').value = s.scopeXY === 1 ? 'xy' : 'time';
    clearScope(ctx, s.scopeXY === 1);
  }
  if (scope.done >= s.samples) return;
  const v = scope.v, origin = s.scopeOrigin;
  if (s.scopeXY === 1) {
    ctx.fillStyle = '#7dff9a';
    forSamples(scope.done, s.samples, (t, ch, volts) => {
      v[ch] = volts;
      if (ch !== 6) return;
      for (const c of [4, 5]) {
        const x = v[6], y = origin + v[c];
        if (x >= 0 && x <= 10 && y >= 0 && y <= 10) ctx.fillRect(Math.round(x * PX) - 1, Math.round(400 - y * PX) - 1, 2, 2);
      }
    });
  } else {
    if (scope.t0 < 0) forSamples(scope.done, scope.done + 1, (t) => { scope.t0 = t; });
    // The last sample's time: a longer run than the span redraws everything at twice the span.
    let last = scope.t0;
    forSamples(s.samples - 1, s.samples, (t) => { last = t; });
    if (last - scope.t0 > scope.span) {
      while (last - scope.t0 > scope.span) scope.span *= 2;
      clearScope(ctx, false);
      scope.done = scope.base;
    }
    const bright = '#33ff4d', dim = 'rgba(40, 150, 60, 0.8)', t0 = scope.t0, k = 400 / scope.span;
    forSamples(scope.done, s.samples, (t, ch, volts) => {
      ctx.fillStyle = ch >= 4 ? bright : dim;
      ctx.fillRect(Math.round((t - t0) * k) - 1, Math.round(200 - volts * 20) - 1, 2, 2);
    });
  }
  scope.done = s.samples;
}

// ---- the plotter ---------------------------------------------------------------------

const plot = { stroke: 0, point: 0 };

function drawPlot(s) {
  const ctx = $('plot-canvas').getContext('2d');
  if (s.strokes < plot.stroke) ctx.clearRect(0, 0, 400, 400), plot.stroke = 0, plot.point = 0;
  ctx.strokeStyle = '#1b2a5a';
  ctx.lineWidth = 1.2;
  while (plot.stroke < s.strokes) {
    const from = Math.max(plot.point - 1, 0);
    const p = Module._sds_stroke(plot.stroke, from) >> 3, n = Module._sds_count(), h = Module.HEAPF64;
    if (n > 1) {
      ctx.beginPath();
      ctx.moveTo(h[p] * 400, 400 - h[p + 1] * 400);
      for (let i = 1; i < n; ++i) ctx.lineTo(h[p + 2 * i] * 400, 400 - h[p + 2 * i + 1] * 400);
      ctx.stroke();
    }
    plot.point = from + n;
    if (plot.stroke === s.strokes - 1) break;
    ++plot.stroke, plot.point = 0;
  }
  const pen = $('pen-canvas').getContext('2d');
  pen.clearRect(0, 0, 400, 400);
  pen.strokeStyle = '#c03020';
  pen.fillStyle = '#c03020';
  pen.beginPath();
  pen.arc(s.penX * 400, 400 - s.penY * 400, 4, 0, 2 * Math.PI);
  if (s.penDown === 1) pen.fill(); else pen.stroke();
}

// ---- the clock, the log, the frame ----------------------------------------------------

const history = [];

function drawClock(s) {
  const now = performance.now();
  history.push({ t: now, s: s.seconds, i: s.instructions });
  while (history.length > 2 && now - history[0].t > 1500) history.shift();
  $('clock-s').textContent = s.seconds.toFixed(3);
  const h0 = history[0], dt = (now - h0.t) / 1000;
  const moving = dt > 0.2 && s.seconds > h0.s;
  $('ratio').textContent = moving ? ((s.seconds - h0.s) / dt).toFixed(1) : '–';
  $('ips').textContent = moving ? (((s.instructions - h0.i) / dt) / 1e6).toFixed(2) + ' M' : '–';
}

const STOP = /^(HALT instruction|Simulation stopped|Step expired|Breakpoint|I\/O stall|Invalid|Nested|Time limit)/m;

function log(text) {
  const el = $('console-out');
  if (!el || !text) return;
  const stop = text.match(new RegExp(STOP.source + '.*', 'gm'));
  if (stop) $('stop-message').textContent = stop[stop.length - 1];
  el.appendChild(document.createTextNode(text));
  if (el.childNodes.length > 4000) el.removeChild(el.firstChild);
  el.scrollTop = el.scrollHeight;
}

function resetViews() {
  $('paper').textContent = '';
  paper.length = 0;
  scope.redraw = true;
  plot.stroke = plot.point = 0;
  $('plot-canvas').getContext('2d').clearRect(0, 0, 400, 400);
  $('origin').value = state().scopeOrigin;
}

function draw() {
  const s = state();
  drawPanel(s);
  drawPaper(s);
  drawScope(s);
  drawPlot(s);
  drawClock(s);
  log(Module.UTF8ToString(Module._sds_output()));
}

function frame() {
  draw();
  requestAnimationFrame(frame);
}
