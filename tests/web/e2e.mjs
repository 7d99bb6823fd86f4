// End-to-end test of the browser build (web/dist, made by web/build.sh) in
// Debian's Chromium, headless, without a GPU: WebGPU has no adapter there,
// so this also proves the WebGL2 fallback. It fails on any console error,
// page error or request to a host other than the local server.
//
// Run: node tests/web/e2e.mjs   (after web/build.sh; npm ci in tests/web)

import fs from 'node:fs';
import zlib from 'node:zlib';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve, launchOptions } from './serve.mjs';
import { PNG } from 'pngjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const dist = path.resolve(here, '../../web/dist');
const W = 1500, H = 900;

const failures = [];
const fail = (msg) => { failures.push(msg); console.error('FAIL:', msg); };
const check = (ok, msg) => { if (ok) console.log('ok:', msg); else fail(msg); };

// web/dist on a free localhost port (serve.mjs).
const { server, origin } = await serve(dist);

const browser = await chromium.launch(launchOptions);
const page = await browser.newPage({ viewport: { width: W, height: H }, deviceScaleFactor: 1 });
// The app's own timings (viewer/src/timing.rs): one console line per
// recompute, `MCONE_TIMING part=<model|slice|uncertain|frame> ms=<ms>`,
// each kept with the wall time it arrived at.
const timings = [];
page.on('console', (m) => {
  if (m.type() === 'error') fail(`console error: ${m.text()}`);
  const t = m.text().match(/^MCONE_TIMING part=(\w+) ms=([\d.]+)$/);
  if (t) timings.push({ part: t[1], ms: Number(t[2]), at: Date.now() });
});
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s.length ? s[Math.floor(s.length / 2)] : NaN; };
// The timings of `part` since index `from` of `timings`.
const timed = (part, from = 0) => timings.slice(from).filter((t) => t.part === part).map((t) => t.ms);
page.on('pageerror', (e) => fail(`page error: ${e.message}`));
page.on('request', (r) => {
  if (!r.url().startsWith(origin) && !r.url().startsWith('data:')) fail(`request to another host: ${r.url()}`);
});

// Playwright turns file-chooser interception on when the first listener is
// added, asynchronously: a listener added just before the click raced it and
// lost about one run in two. So listen from the start and hand the chooser on.
let chooserArrived;
const nextChooser = new Promise((r) => { chooserArrived = r; });
page.on('filechooser', (c) => chooserArrived(c));

const shot = async () => PNG.sync.read(await page.screenshot());

// Open the top bar's File menu and wait until it is drawn (a frame or more
// on a software renderer): its items are then at Open… (628, 40) and
// Export PNG (628, 95), as viewer/tests/consistency.rs's harness lays them
// out at 1500×900.
const MENU = [575, 30, 681, 130];
async function fileMenu() {
  const before = await shot();
  await page.mouse.click(586, 12);
  // Up to 30 s: on a loaded machine a software-rendered frame takes seconds.
  for (let i = 0; i < 300; i++) {
    await page.waitForTimeout(100);
    if (differing(before, await shot(), MENU) > 300) break;
  }
  await page.waitForTimeout(100);
}
const px = (img, x, y) => { const i = 4 * (y * img.width + x); return [img.data[i], img.data[i + 1], img.data[i + 2]]; };

// Pixels tinted by a pusher colour (the viewer's palette) inside a region.
const palette = [[230, 158, 0], [0, 115, 179], [0, 158, 115]]; // core/src/palette.rs: left, right, bottom
function tinted(img, k, [x0, y0, x1, y1]) {
  const bg = [250, 250, 247];
  const e = palette[k].map((c, i) => c - bg[i]);
  const en = Math.hypot(...e);
  let n = 0;
  for (let y = y0; y < y1; y += 2) for (let x = x0; x < x1; x += 2) {
    const d = px(img, x, y).map((c, i) => c - bg[i]);
    const dn = Math.hypot(...d);
    if (dn > 0.15 * en && d.reduce((s, v, i) => s + v * e[i], 0) / (dn * en) > 0.97) n++;
  }
  return n;
}
function differing(a, b, [x0, y0, x1, y1]) {
  let n = 0;
  for (let y = y0; y < y1; y += 2) for (let x = x0; x < x1; x += 2) {
    const p = px(a, x, y), q = px(b, x, y);
    if (p.some((v, i) => Math.abs(v - q[i]) > 24)) n++;
  }
  return n;
}

// The 3D view of the Twist space tab in the default 1500×900 layout (below
// its legend and above the probe table).
const VIEW = [320, 140, 1100, 750];

// The 3D view inside the narrow layout at 390×844 and 768×1024 (its rect
// in viewer/tests/narrow.rs's harness, [8, 153, 382, 591] on the phone,
// shrunk a little), and the top bar's Controls button, first in the bar.
const PHONE_VIEW = [20, 240, 370, 580];
const TABLET_VIEW = [20, 180, 440, 860];
const CONTROLS = [37, 12];

// The narrow layout at a phone's and a tablet's size. `view` is the 3D
// twist view there (below the top bar and the legend; on the phone the
// layer toggles are below it; viewer/tests/narrow.rs checks the same
// layout), `share` the least part of
// the whole screenshot the three pushers' colours must cover.
// Each also at a device pixel ratio of 2 as Playwright emulates it
// (`deviceScaleFactor: 2`), where `devicePixelRatio` is 2 but the canvas's
// `devicePixelContentBoxSize` is not scaled: web/src/lib.rs takes egui's
// pixels per point from the canvas, so the layout, the screenshots (taken
// in CSS pixels) and the taps are the same as at 1.
const MOBILE = [
  { name: 'phone', width: 390, height: 844, view: PHONE_VIEW, share: 0.05, dpr: 1 },
  { name: 'tablet', width: 768, height: 1024, view: TABLET_VIEW, share: 0.05, dpr: 1 },
  { name: 'phone@2x', width: 390, height: 844, view: PHONE_VIEW, share: 0.05, dpr: 2 },
  { name: 'tablet@2x', width: 768, height: 1024, view: TABLET_VIEW, share: 0.05, dpr: 2 },
];

// One touch gesture through the DevTools protocol (Playwright's
// touchscreen only taps): `frames` is a list of finger positions per step,
// [[x, y], …] for one finger, [[x, y], [x, y]] for two.
async function gesture(cdp, frames) {
  const points = (f) => f.map(([x, y], id) => ({ x, y, id }));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: points(frames[0]) });
  for (const f of frames.slice(1)) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: points(f) });
    await new Promise((r) => setTimeout(r, 40));
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

async function mobile({ name, width, height, view, share, dpr }) {
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: dpr, hasTouch: true, isMobile: true });
  try {
    const p = await context.newPage();
    p.on('console', (m) => { if (m.type() === 'error') fail(`console error (${name}): ${m.text()}`); });
    p.on('pageerror', (e) => fail(`page error (${name}): ${e.message}`));
    // In CSS pixels whatever the ratio, so the regions below hold at 2.
    const snap = async () => PNG.sync.read(await p.screenshot({ scale: 'css' }));
    await p.goto(origin + '/');
    const whole = [0, 0, width, height];
    let img = null;
    for (let i = 0; i < 200 && !img; i++) {
      await p.waitForTimeout(100);
      const s = await snap();
      if ([0, 1, 2].every((k) => tinted(s, k, view) > 200)) img = s;
    }
    check(img !== null, `${name} ${width}×${height}: the first frame shows all three pushers' cones`);
    if (!img) return;
    const canvas = await p.evaluate(() => {
      const c = document.querySelector('canvas');
      return { w: c.width, css: c.getBoundingClientRect().width, dpr: devicePixelRatio };
    });
    console.log(`${name}: devicePixelRatio ${canvas.dpr}, canvas ${canvas.w} px for ${canvas.css} CSS px`);
    await p.waitForTimeout(500);
    img = await snap();
    fs.writeFileSync(path.join(here, `last-${name}.png`), PNG.sync.write(img));
    // tinted() samples every second pixel of every second row: ×4.
    const covered = [0, 1, 2].map((k) => 4 * tinted(img, k, whole) / (width * height));
    const total = covered.reduce((a, b) => a + b, 0);
    check(total > share && covered.every((c) => c > 0.005),
      `${name}: the cones' colours cover ${(100 * total).toFixed(1)} % of the screen (${covered.map((c) => (100 * c).toFixed(1)).join(' + ')} %)`);
    const cdp = await context.newCDPSession(p);
    const [x0, y0, x1, y1] = view;
    const cx = Math.round((x0 + x1) / 2), cy = Math.round((y0 + y1) / 2);
    // One finger across the view: the picture turns.
    await gesture(cdp, Array.from({ length: 9 }, (_, k) => [[cx - 40 + 10 * k, cy + 2 * k]]));
    // Polled (up to 10 s): a software-rendered frame takes seconds on a
    // loaded machine.
    let turned = await snap();
    for (let i = 0; i < 25 && differing(img, turned, view) <= 1500; i++) { await p.waitForTimeout(400); turned = await snap(); }
    await p.waitForTimeout(400);
    turned = await snap();
    const turnedPx = differing(img, turned, view);
    check(turnedPx > 1500, `${name}: a one-finger drag orbits the cones (${turnedPx} px changed)`);
    // Two fingers spreading: the cones grow (zoom in), more of the view tinted.
    const before = [0, 1, 2].reduce((n, k) => n + tinted(turned, k, view), 0);
    await gesture(cdp, Array.from({ length: 9 }, (_, k) => [[cx - 30 - 8 * k, cy], [cx + 30 + 8 * k, cy]]));
    const tintedIn = (im) => [0, 1, 2].reduce((n, k) => n + tinted(im, k, view), 0);
    let pinched = await snap();
    for (let i = 0; i < 25 && tintedIn(pinched) <= 1.2 * before; i++) { await p.waitForTimeout(400); pinched = await snap(); }
    await p.waitForTimeout(400);
    pinched = await snap();
    const after = tintedIn(pinched);
    check(after > 1.2 * before, `${name}: a two-finger pinch zooms in (${before} -> ${after} tinted samples)`);
    // A tap on the sphere sets the probe: the address's probe changes.
    const probe = async () => (decodeURIComponent(await p.evaluate(() => location.hash)).match(/probe=([^&]*)/) ?? [])[1];
    let was = await probe();
    for (let i = 0; i < 50 && !was; i++) { await p.waitForTimeout(100); was = await probe(); }
    await p.touchscreen.tap(cx - Math.round((x1 - x0) * 0.06), cy - Math.round((y1 - y0) * 0.06));
    let now = was;
    for (let i = 0; i < 50 && now === was; i++) { await p.waitForTimeout(100); now = await probe(); }
    check(was && now && now !== was, `${name}: a tap on the sphere sets the probe (${was} -> ${now})`);
    // Controls opens the drawer (a sheet along the bottom): the cones stay
    // on screen above it.
    await p.touchscreen.tap(CONTROLS[0], CONTROLS[1]);
    await p.waitForTimeout(500);
    const sheet = await snap();
    fs.writeFileSync(path.join(here, `last-${name}-controls.png`), PNG.sync.write(sheet));
    const opened = differing(pinched, sheet, [0, Math.round(height * 0.6), width, height]);
    check(opened > 3000, `${name}: Controls opens the sheet (${opened} px changed in the lower part)`);
  } finally {
    await context.close();
  }
}

try {
  const t0 = Date.now();
  await page.goto(origin + '/');
  // First frame: the canvas shows the cones (not a blank or error screen).
  let first = null;
  for (let i = 0; i < 200 && !first; i++) {
    await page.waitForTimeout(100);
    // (Not a locator: it would wait for the element once it is gone.)
    const text = await page.evaluate(() => document.getElementById('status')?.textContent ?? null);
    if (text && text.includes('could not start')) throw new Error(`the page says: ${text}`);
    const img = await shot();
    if ([0, 1, 2].every((k) => tinted(img, k, VIEW) > 200)) first = img;
  }
  const ms = Date.now() - t0;
  check(first !== null, `first frame shows all three pushers' cones (${ms} ms after navigation)`);
  // Recorded, not asserted (a budget, not a test): docs/BENCHMARKS.md.
  console.log(`FIRST_FRAME_MS=${ms}`);
  console.log(`FIRST_MODEL_MS model=${timed('model')[0]} slice=${timed('slice')[0]} uncertain=${timed('uncertain')[0]} frame=${timed('frame')[0]}`);
  if (!first) throw new Error('no picture');
  const status = await page.locator('#status').count();
  check(status === 0, 'no loading or error text left on the page');

  // Drag in the 3D view: the picture turns.
  await page.mouse.move(710, 400);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) { await page.mouse.move(710 + 12 * k, 400 + 3 * k); await page.waitForTimeout(30); }
  await page.mouse.up();
  await page.waitForTimeout(300);
  const turned = await shot();
  check(differing(first, turned, VIEW) > 3000, `dragging orbits the 3D view (${differing(first, turned, VIEW)} px changed)`);

  // Grip force: drag its slider's knob (25 N on a log scale, the full-width
  // slider under its label) far left; the cones change. Each step waits
  // (up to 20 s) for the frame that recomputed the model, so the wall time
  // per step is what a person dragging waits for the picture to follow.
  await page.mouse.move(180, 74);
  await page.mouse.down();
  const dragFrom = timings.length;
  const stepWall = [];
  for (let k = 1; k <= 8; k++) {
    const before = timed('frame').length;
    const t = Date.now();
    await page.mouse.move(180 - 12 * k, 74);
    for (let i = 0; i < 400 && timed('frame').length === before; i++) await page.waitForTimeout(5);
    stepWall.push(Date.now() - t);
  }
  const released = timings.length;
  await page.mouse.up();
  for (let i = 0; i < 400 && timed('uncertain', released).length === 0; i++) await page.waitForTimeout(5);
  await page.waitForTimeout(300);
  // Recorded, not asserted: docs/BENCHMARKS.md (medians over the drag's steps).
  const during = (part) => timings.slice(dragFrom, released).filter((t) => t.part === part).map((t) => t.ms);
  console.log(`SLIDER_STEP_MS model=${median(during('model'))} slice=${median(during('slice'))} frame=${median(during('frame'))} wall=${median(stepWall)} steps=${during('frame').length} uncertain_during_drag=${during('uncertain').length} release_uncertain=${timed('uncertain', released)[0]} release_slice=${timed('slice', released)[0]}`);
  check(during('frame').length >= 4, `the drag recomputed the model as it went (${during('frame').length} frames for 8 steps)`);
  const lowGrip = await shot();
  check(differing(turned, lowGrip, VIEW) > 3000, `lowering the grip force changes the cones (${differing(turned, lowGrip, VIEW)} px changed)`);

  // The address bar follows the state: the fragment now has the lowered grip.
  const hash = () => page.evaluate(() => decodeURIComponent(location.hash));
  const lowHash = await hash();
  check(/grip=/.test(lowHash) && !lowHash.includes('grip=25&'), `the fragment follows the grip (${lowHash})`);

  // Back to a firm grip by opening the page without a fragment (a reload
  // would restore the low grip from it), then plan and watch the playback.
  await page.goto(origin + '/');
  await page.waitForTimeout(1500);
  await page.mouse.click(327, 12); // the Plan tab (tabs come first: fixed)
  await page.waitForTimeout(300);
  await page.mouse.click(828, 44); // Plan regrasp (right of the robust and certain toggles)
  // The tree grows over 1.5 s of frame time and the path is drawn once it
  // has grown; egui caps a frame's dt, so on a slow software renderer that
  // takes longer in wall time. Poll (up to 30 s) rather than guess a delay.
  const grasp = [1130, 50, 1495, 400];
  const tree = [310, 140, 1110, 430];
  const darkIn = (img) => {
    let n = 0;
    for (let y = tree[1]; y < tree[3]; y += 2) for (let x = tree[0]; x < tree[2]; x += 2) if (px(img, x, y).every((v) => v < 60)) n++;
    return n;
  };
  let prev = await shot(), b = prev, moved = 0, dark = 0;
  for (let i = 0; i < 60 && (moved <= 200 || dark <= 100); i++) {
    await page.waitForTimeout(500);
    b = await shot();
    moved = Math.max(moved, differing(prev, b, grasp));
    dark = darkIn(b);
    prev = b;
  }
  // The T's plan is two 1 s pushes: on a slow machine the playback can end
  // before the first screenshot returns. Then scrub back to the start (the
  // edge slider's left end): the object must move back in the grasp view.
  if (moved <= 200) {
    await page.mouse.click(362, 103);
    await page.waitForTimeout(500);
    const start = await shot();
    moved = differing(b, start, grasp);
  }
  check(moved > 200, `the regrasp plays back: the object moves in the grasp view (${moved} px changed)`);
  check(dark > 100, `the plan's path is drawn in the tree view (${dark} dark px)`);
  fs.writeFileSync(path.join(here, 'last-playback.png'), PNG.sync.write(b));

  // Export PNG: the browser offers the screenshot as a download.
  const download = page.waitForEvent('download', { timeout: 60000 });
  await fileMenu();
  await page.mouse.click(628, 95); // Export PNG
  const saved = await download;
  check(saved.suggestedFilename() === 'motioncone-view.png', `Export PNG downloads ${saved.suggestedFilename()}`);

  // Open…: the browser's file picker; the chosen scenario replaces the T.
  // First let the playback end, so only the new file can change the grasp.
  let before = await shot();
  for (let i = 0; i < 60; i++) {
    await page.waitForTimeout(500);
    const now = await shot();
    const still = differing(before, now, grasp) < 20;
    before = now;
    if (still) break;
  }
  await fileMenu();
  await page.mouse.click(628, 40); // Open…
  const chooser = await Promise.race([nextChooser, page.waitForTimeout(60000).then(() => null)]);
  if (!chooser) throw new Error('Open… showed no file chooser within 60 s');
  await chooser.setFiles(path.resolve(here, '../../assets/scenarios/rect-regrasp.toml'));
  let opened = 0;
  for (let i = 0; i < 20 && opened <= 1000; i++) {
    await page.waitForTimeout(250);
    opened = differing(before, await shot(), grasp);
  }
  check(opened > 1000, `Open… loads the picked scenario: the grasp view changes (${opened} px)`);

  // Open… a run (issue 27 item 5): the core reads it, its scenario is found
  // by name among the shipped ones, and the Plan tab plays it; the
  // fragment says which scenario and tab are shown.
  const runChooser = new Promise((r) => { chooserArrived = r; });
  await fileMenu();
  await page.mouse.click(628, 40); // Open…
  const picked = await Promise.race([runChooser, page.waitForTimeout(15000).then(() => null)]);
  if (!picked) throw new Error('Open… showed no file chooser for the run within 15 s');
  await picked.setFiles(path.resolve(here, '../../tests/fixtures/runs/ideal-square-low-weak-corner.json'));
  let runHash = await hash();
  for (let i = 0; i < 100 && !(runHash.includes('tab=plan') && runHash.includes('square-offset-low-friction')); i++) {
    await page.waitForTimeout(100);
    runHash = await hash();
  }
  check(runHash.includes('scenario=square-offset-low-friction') && runHash.includes('tab=plan'),
    `Open… plays a run on the Plan tab, on the scenario it names (${runHash.slice(0, 80)}…)`);

  // A shared link opens what it says: the app writes its whole state back
  // into the fragment, so the keys it read come back, and the picture is
  // the wrench lesson, not the twist view.
  const waitHash = async (ok) => {
    let h = await hash();
    for (let i = 0; i < 200 && !ok(h); i++) { await page.waitForTimeout(100); h = await hash(); }
    return h;
  };
  const link = 'scenario=square-offset-low-friction&tab=wrench&step=3&grip=12';
  await page.goto(`${origin}/?link#${link}`);
  const linked = await waitHash((h) => h.length > link.length + 1);
  check(linked.startsWith(`#${link}&probe=`), `a link opens its scenario, tab, step and grip (${linked})`);
  await page.waitForTimeout(500);
  const lesson = await shot();
  check(differing(first, lesson, VIEW) > 3000, `the link shows the wrench lesson, not the twist view (${differing(first, lesson, VIEW)} px differ)`);
  // A click on the grip slider's track changes the grip, and the fragment.
  await page.mouse.click(60, 74);
  const moved2 = await waitHash((h) => !h.includes('&grip=12&'));
  check(!moved2.includes('&grip=12&') && moved2.includes('tab=wrench'), `changing the grip rewrites the fragment (${moved2})`);
  // A malformed link: its bad keys are ignored (named on the page, and no
  // console error, which the handler above would report), the good one applies.
  await page.goto(`${origin}/?bad#grip=lots&tab=sideways&step=2`);
  const fixed = await waitHash((h) => h.includes('&probe='));
  check(fixed.includes('&tab=twist&step=2&grip=25&'), `a malformed link keeps the good key and the defaults (${fixed})`);

  // A scenario carried whole by the link (toml=: raw DEFLATE, base64url)
  // opens in a fresh page as the same scenario named by its file: the same
  // grasp and cones, unlike the T's; the app's own fragment carries it on.
  const rectText = fs.readFileSync(path.resolve(here, '../../assets/scenarios/rect-regrasp.toml'));
  const carried = zlib.deflateRawSync(rectText, { level: 9 }).toString('base64url');
  check(carried.length < 2000, `a scenario's toml= is ${carried.length} characters`);
  await page.goto(`${origin}/?named#scenario=rect-regrasp`);
  await waitHash((h) => h.includes('&probe='));
  await page.waitForTimeout(500);
  const byName = await shot();
  await page.goto(`${origin}/?carried#toml=${carried}`);
  const carriedHash = await waitHash((h) => h.includes('&probe='));
  await page.waitForTimeout(500);
  const byLink = await shot();
  check(carriedHash.startsWith('#toml=') && !carriedHash.includes('scenario='), `the page keeps the scenario in its fragment (${carriedHash.slice(0, 40)}…)`);
  const same = differing(byName, byLink, grasp) + differing(byName, byLink, VIEW);
  check(same < 200, `the carried scenario draws as the named one (${same} px differ)`);
  check(differing(first, byLink, grasp) > 1000, `and not as the T (${differing(first, byLink, grasp)} px differ)`);

  // Edit on screen, share, reopen: drag the T's left pusher's upper end
  // (x 1199, y 194 in the grasp view at 1500×900, as the viewer's harness
  // lays it out) down its face; the address becomes a toml= link, and that
  // address opened in a fresh page draws the same grasp and cones.
  await page.goto(`${origin}/?drag`);
  await waitHash((h) => h.includes('&probe='));
  await page.waitForTimeout(500);
  const undragged = await shot();
  await page.mouse.move(1199, 194);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) { await page.mouse.move(1199, 194 + 3 * k); await page.waitForTimeout(40); }
  await page.mouse.up();
  // Away from the picture, whose handles show while the pointer is over it
  // (the fresh page has no pointer).
  await page.mouse.move(5, H - 5);
  const draggedHash = await waitHash((h) => h.startsWith('#toml='));
  check(draggedHash.startsWith('#toml='), `dragging a pusher puts the edited scenario in the address (${draggedHash.slice(0, 40)}…)`);
  await page.waitForTimeout(500);
  const dragged = await shot();
  check(differing(undragged, dragged, VIEW) > 500, `the dragged pusher's cone changes (${differing(undragged, dragged, VIEW)} px)`);
  const address = await page.evaluate(() => location.href);
  const fresh = await browser.newPage({ viewport: { width: W, height: H }, deviceScaleFactor: 1 });
  fresh.on('pageerror', (e) => fail(`page error (fresh page): ${e.message}`));
  await fresh.goto(address.replace('?drag', '?fresh'));
  let reopened = null;
  for (let i = 0; i < 100; i++) {
    await fresh.waitForTimeout(200);
    const h = await fresh.evaluate(() => location.hash);
    if (h.startsWith('#toml=') && h.includes('&probe=')) { await fresh.waitForTimeout(500); reopened = PNG.sync.read(await fresh.screenshot()); break; }
  }
  check(reopened !== null, 'the copied address opens in a fresh page');
  if (reopened) {
    const same = differing(dragged, reopened, grasp) + differing(dragged, reopened, VIEW);
    // Kept to look at when the two differ.
    fs.writeFileSync(path.join(here, 'last-dragged.png'), PNG.sync.write(dragged));
    fs.writeFileSync(path.join(here, 'last-reopened.png'), PNG.sync.write(reopened));
    check(same < 300, `the fresh page shows the same edited scenario (${same} px differ)`);
  }
  await fresh.close();

  // The guided tour. Its card (and the invitation) sit at the foot of the
  // grasp panel with a magenta border (tour::HIGHLIGHT); the invitation,
  // once dismissed, stays dismissed on the next visit (local storage).
  const CARD = [1120, 600, 1500, 900];
  const magenta = (img) => {
    let n = 0;
    for (let y = CARD[1]; y < CARD[3]; y += 2) for (let x = CARD[0]; x < CARD[2]; x += 2) {
      const [r, g, b] = px(img, x, y);
      if (Math.abs(r - 214) < 40 && Math.abs(g - 40) < 40 && Math.abs(b - 160) < 40) n++;
    }
    return n;
  };
  const settled = async () => { await waitHash((h) => h.includes('&probe=')); await page.waitForTimeout(500); return shot(); };
  await page.goto(`${origin}/?invite`);
  const invited = magenta(await settled());
  check(invited > 100, `the first visit offers the tour (${invited} px of the invitation's border)`);
  await page.mouse.click(1279, 871); // No thanks
  await page.waitForTimeout(500);
  const declined = magenta(await shot());
  check(declined < 20, `No thanks hides the invitation (${declined} px left)`);
  await page.goto(`${origin}/?again`);
  const later = magenta(await settled());
  check(later < 20, `the invitation stays dismissed on the next visit (${later} px)`);
  await page.goto(`${origin}/?tour#tour=3`);
  const toured = await waitHash((h) => h.includes('&probe='));
  await page.waitForTimeout(500);
  const card = magenta(await shot());
  check(toured.endsWith('&tour=3') && card > 100, `a link's tour key opens that step (${toured}, ${card} px of the card)`);

  // Phones and tablets, with touch (hasTouch and isMobile, as Chromium's
  // device emulation sets them): the narrow layout, where the cones are
  // the main thing on screen and the controls wait in a closed drawer.
  for (const device of MOBILE) await mobile(device);

  // A HiDPI screen (device pixel ratio 2, as a Retina laptop): the same
  // layout in CSS pixels, drawn at twice the resolution. Chromium must be
  // started at that scale: Playwright's deviceScaleFactor alone changes
  // devicePixelRatio but not the canvas's devicePixelContentBoxSize, so
  // eframe would lay out half the page in twice-sized points.
  const hidpi = await chromium.launch({ ...launchOptions, args: [...launchOptions.args, '--force-device-scale-factor=2'] });
  try {
    const page2 = await hidpi.newPage({ viewport: { width: W, height: H }, deviceScaleFactor: 2 });
    page2.on('pageerror', (e) => fail(`page error (HiDPI): ${e.message}`));
    await page2.goto(origin + '/');
    const VIEW2 = VIEW.map((v) => 2 * v);
    let sharp = null;
    for (let i = 0; i < 200 && !sharp; i++) {
      await page2.waitForTimeout(100);
      const img = PNG.sync.read(await page2.screenshot());
      if ([0, 1, 2].every((k) => tinted(img, k, VIEW2) > 800)) sharp = img;
    }
    const canvas = await page2.evaluate(() => {
      const c = document.querySelector('canvas');
      return { w: c.width, css: c.getBoundingClientRect().width, dpr: devicePixelRatio };
    });
    check(canvas.dpr === 2 && canvas.w === 2 * canvas.css, `HiDPI: the canvas has two pixels per CSS pixel (${canvas.w} for ${canvas.css})`);
    // Where the 3D view is at ratio 1, at twice the pixels: each pusher
    // tints about four times the samples it tints at ratio 1.
    const ratios = [0, 1, 2].map((k) => (sharp ? tinted(sharp, k, VIEW2) : 0) / tinted(first, k, VIEW));
    check(ratios.every((r) => r > 2.5 && r < 6), `HiDPI: the cones sit where they do at ratio 1, at twice the resolution (tinted ×${ratios.map((r) => r.toFixed(2)).join(', ×')})`);
  } finally {
    await hidpi.close();
  }

  // The same ratio as Playwright emulates it (deviceScaleFactor 2 in the
  // browser above, no --force-device-scale-factor): devicePixelRatio is 2,
  // the canvas's devicePixelContentBoxSize is not scaled with it. egui's
  // pixels per point come from the canvas (web/src/lib.rs), so the layout
  // in CSS pixels is the one at ratio 1 (the 3D view where it is there)
  // and a tap lands on what it was aimed at (the Plan tab).
  const emulated = await browser.newContext({ viewport: { width: W, height: H }, deviceScaleFactor: 2, hasTouch: true });
  try {
    const p4 = await emulated.newPage();
    p4.on('pageerror', (e) => fail(`page error (emulated ratio 2): ${e.message}`));
    await p4.goto(origin + '/');
    let img4 = null;
    for (let i = 0; i < 200 && !img4; i++) {
      await p4.waitForTimeout(100);
      const s4 = PNG.sync.read(await p4.screenshot({ scale: 'css' }));
      if ([0, 1, 2].every((k) => tinted(s4, k, VIEW) > 200)) img4 = s4;
    }
    const c4 = await p4.evaluate(() => {
      const c = document.querySelector('canvas');
      return { w: c.width, css: c.getBoundingClientRect().width, dpr: devicePixelRatio };
    });
    console.log(`emulated ratio 2: devicePixelRatio ${c4.dpr}, canvas ${c4.w} px for ${c4.css} CSS px`);
    const same = [0, 1, 2].map((k) => (img4 ? tinted(img4, k, VIEW) : 0) / tinted(first, k, VIEW));
    check(img4 !== null && same.every((r) => r > 0.6 && r < 1.6), `emulated ratio 2: the 3D view is where it is at ratio 1, its size in CSS pixels (tinted ×${same.map((r) => r.toFixed(2)).join(', ×')})`);
    if (img4) fs.writeFileSync(path.join(here, 'last-emulated-2x.png'), PNG.sync.write(img4));
    await p4.touchscreen.tap(327, 12); // the Plan tab, as at ratio 1
    let tab = '';
    for (let i = 0; i < 50 && !tab.includes('tab=plan'); i++) {
      await p4.waitForTimeout(100);
      tab = decodeURIComponent(await p4.evaluate(() => location.hash));
    }
    check(tab.includes('tab=plan'), `emulated ratio 2: a tap on the Plan tab opens it (${tab.slice(0, 60)}…)`);
  } finally {
    await emulated.close();
  }

  // A browser that offers the page no GPU at all (a blocklisted GPU: no
  // WebGL, no WebGPU): the page says so in words, with what to do, and
  // does not stay blank.
  const bare = await chromium.launch({
    ...launchOptions,
    args: [...launchOptions.args.filter((a) => !a.includes('swiftshader')), '--disable-webgl', '--disable-3d-apis', '--disable-webgpu'],
  });
  try {
    const page3 = await bare.newPage({ viewport: { width: 800, height: 600 } });
    await page3.goto(origin + '/');
    let said = '';
    for (let i = 0; i < 100 && !said.includes('neither'); i++) {
      await page3.waitForTimeout(100);
      said = await page3.evaluate(() => document.getElementById('status')?.textContent ?? '');
    }
    check(said.includes('offers neither') && said.includes('hardware acceleration'), `no GPU: the page says why it cannot draw and what to do ("${said.slice(0, 80)}…")`);
    await page3.screenshot({ path: path.join(here, 'last-no-gpu.png') });
  } finally {
    await bare.close();
  }
} catch (e) {
  fail(`exception: ${e.stack ?? e}`);
} finally {
  await browser.close();
  server.close();
}
if (failures.length) { console.error(`${failures.length} failure(s)`); process.exit(1); }
console.log('web end-to-end: all checks passed');
