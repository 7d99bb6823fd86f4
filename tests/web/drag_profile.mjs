// Where a frame's time goes in the browser while the grip slider is
// dragged (issue 28, item 13; docs/BENCHMARKS.md): the page of web/dist (or
// of $DIST) in headless Chromium on SwiftShader, as tests/web/e2e.mjs runs
// it. A benchmark, not a test: it prints figures and asserts nothing.
//
// It times, from inside the page, each requestAnimationFrame callback
// (eframe runs a whole frame in one: the app's ui, egui's tessellation and
// the wgpu calls on WebGL2) and every WebGL2 call; from Chromium, the CPU
// time of its GPU process, where SwiftShader draws (the drawing happens
// there after the callback has returned, so the callback's own time does
// not show it); and the app's own MCONE_TIMING lines (viewer/src/timing.rs).
// Three phases: the pointer hovering the 3D view; the grip slider dragged
// in steps, each waiting for the frame that recomputed (e2e.mjs's
// SLIDER_STEP_MS); and the slider dragged continuously, a move every 20 ms
// as a hand does, where what counts is how often the picture follows.
//
// Run: node tests/web/drag_profile.mjs [steps]   (after web/build.sh)
//      DIST=/some/other/dist SHOT=rest.png node tests/web/drag_profile.mjs

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve, launchOptions } from './serve.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const dist = path.resolve(process.env.DIST ?? path.join(here, '../../web/dist'));
const W = 1500, H = 900;
const STEPS = Number(process.argv[2] ?? 8);

const { server, origin } = await serve(dist);

const browser = await chromium.launch(launchOptions);
const page = await browser.newPage({ viewport: { width: W, height: H }, deviceScaleFactor: 1 });

// Before the page's own scripts: time every requestAnimationFrame callback
// and every WebGL2 call (by name, so that a call that waits for the GPU
// process would stand out; a callback without one painted nothing: eframe
// asks for every animation frame and skips those it needs not), and note when each recompute's console line
// came, in the page's clock.
await page.addInitScript(() => {
  const rec = { frames: [], gl: {}, recomputes: [], calls: 0 };
  window.__profile = rec;
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => raf((t) => {
    const start = performance.now();
    const calls = rec.calls;
    try { cb(t); } finally { rec.frames.push({ start, ms: performance.now() - start, painted: rec.calls > calls }); }
  });
  const log = console.log.bind(console);
  console.log = (...a) => {
    if (String(a[0]).startsWith('MCONE_TIMING part=frame')) rec.recomputes.push(performance.now());
    log(...a);
  };
  const proto = WebGL2RenderingContext.prototype;
  for (const name of Object.getOwnPropertyNames(proto)) {
    const d = Object.getOwnPropertyDescriptor(proto, name);
    if (typeof d.value !== 'function' || name === 'constructor') continue;
    const f = d.value;
    proto[name] = function (...args) {
      const s = performance.now();
      try { return f.apply(this, args); } finally {
        const e = rec.gl[name] ?? (rec.gl[name] = { n: 0, ms: 0 });
        e.n++; e.ms += performance.now() - s; rec.calls++;
      }
    };
  }
});

// CPU seconds of Chromium's processes by type: SwiftShader rasterises in
// the GPU process, so its CPU time per frame is the drawing's cost, and
// less disturbed by a loaded machine than wall time.
const cdp = await browser.newBrowserCDPSession();
async function cpu() {
  const { processInfo } = await cdp.send('SystemInfo.getProcessInfo');
  const by = {};
  for (const p of processInfo) by[p.type] = (by[p.type] ?? 0) + p.cpuTime;
  return by;
}

const timings = [];
page.on('console', (m) => {
  const t = m.text().match(/^MCONE_TIMING part=(\w+) ms=([\d.]+)$/);
  if (t) timings.push({ part: t[1], ms: Number(t[2]) });
  else if (m.type() === 'error') console.error('console error:', m.text());
});
const recomputes = () => timings.filter((t) => t.part === 'frame').length;
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s.length ? s[Math.floor(s.length / 2)] : NaN; };
const sum = (xs) => xs.reduce((a, b) => a + b, 0);

// Run `act` and report what its frames cost.
async function phase(label, act) {
  await page.evaluate(() => { const p = window.__profile; p.frames.length = 0; p.gl = {}; p.recomputes.length = 0; });
  const from = timings.length;
  const c0 = await cpu();
  const t0 = Date.now();
  const extra = await act();
  const wall = Date.now() - t0;
  const c1 = await cpu();
  const p = await page.evaluate(() => window.__profile);
  const n = p.frames.filter((f) => f.painted).length;
  const perFrame = (type) => (1000 * ((c1[type] ?? 0) - (c0[type] ?? 0)) / Math.max(n, 1)).toFixed(0);
  const gl = sum(Object.values(p.gl).map((v) => v.ms));
  const during = (part) => timings.slice(from).filter((x) => x.part === part).map((x) => x.ms);
  const gaps = p.recomputes.slice(1).map((t, i) => t - p.recomputes[i]);
  console.log(`${label}: ${n} painted frames in ${wall} ms (${(wall / Math.max(n, 1)).toFixed(0)} ms a frame); ` +
    `CPU a painted frame: GPU process ${perFrame('GPU')} ms, renderer ${perFrame('renderer')} ms; ` +
    `its rAF callback median ${median(p.frames.filter((f) => f.painted).map((f) => f.ms)).toFixed(1)} ms, of which WebGL calls ${(gl / Math.max(n, 1)).toFixed(1)} ms; ` +
    `recomputes ${p.recomputes.length} (model median ${median(during('model'))} ms, ui frame ${median(during('frame'))} ms` +
    `${gaps.length ? `, ${median(gaps).toFixed(0)} ms apart` : ''})${extra ?? ''}`);
}

try {
  await page.goto(origin + '/');
  for (let i = 0; i < 600 && recomputes() === 0; i++) await page.waitForTimeout(100);
  // Let the first frames and the not-certain part settle.
  await page.waitForTimeout(4000);
  if (process.env.SHOT) fs.writeFileSync(process.env.SHOT, await page.screenshot());

  await phase('hover over the 3D view', async () => {
    for (let k = 0; k < STEPS; k++) { await page.mouse.move(700 + 5 * k, 420); await page.waitForTimeout(300); }
  });

  // As e2e.mjs does it: each step waits for the frame that recomputed.
  await page.mouse.move(180, 74);
  await page.mouse.down();
  await page.waitForTimeout(500);
  await phase('grip drag in steps', async () => {
    const wall = [];
    for (let k = 1; k <= STEPS; k++) {
      const before = recomputes();
      const s = Date.now();
      await page.mouse.move(180 - 12 * k, 74);
      for (let i = 0; i < 4000 && recomputes() === before; i++) await page.waitForTimeout(5);
      wall.push(Date.now() - s);
    }
    return `; a step waits ${median(wall)} ms (median of [${wall.join(', ')}])`;
  });
  await page.mouse.up();
  await page.waitForTimeout(3000);

  // As a hand does it: a move every 20 ms, for 4 s, whatever the frames.
  await page.mouse.move(84, 74);
  await page.mouse.down();
  await page.waitForTimeout(500);
  await phase('grip drag, continuous', async () => {
    const t0 = Date.now();
    for (let k = 1; Date.now() - t0 < 4000; k++) {
      page.mouse.move(84 + (k % 80), 74); // not awaited: the hand does not wait
      await new Promise((r) => setTimeout(r, 20));
    }
  });
  await page.mouse.up();
  await page.waitForTimeout(2000);
} finally {
  await browser.close();
  server.close();
}
