// End-to-end test of the HTML replay (include/viabot/io/html_replay.hpp) in
// Debian's headless Chromium, driven by playwright-core (npm, installed by
// scripts/bootstrap.sh into tests/replay/node_modules; no browser download).
//
//   node replay_browser_test.mjs --viabot BIN --scenario YAML --work DIR
//
// 1. `viabot run SCENARIO --out DIR/run --html` and `viabot replay DIR/run
//    --out DIR/replay_again.html` must write the same bytes; summary.json is
//    written after replay.html.
// 2. The page opens from file:// with no console error, no page error and no
//    request other than the file itself.
// 3. At the start and after scrubbing the timeline slider to logged sample
//    times, for every robot: the hook's robotPixel equals the world→pixel
//    mapping of the position in trajectory.csv; the canvas pixel there has the
//    robot's mode colour (viable blue / not_viable orange, from the CSV), so
//    does a pixel ahead along the logged heading, and a pixel behind it is
//    untouched by the robots. Comparing the canvas with and without the
//    robots layer, every changed pixel lies within the glyph's reach of a
//    logged position: robots are drawn there and nowhere else. A far corner
//    is the background colour.
// 4. Play advances time, pause stops it; the wheel zooms about the cursor
//    and a drag pans by exactly the drag.
// 5. A screenshot is saved as DIR/replay.png (a test artifact). With
//    VIABOT_README_IMAGE=FILE it is also copied to FILE (docs/images/...).
//
// Exit status: 0 passed, 1 failed, 77 skipped (no Chromium at
// /usr/bin/chromium or $VIABOT_CHROMIUM), which ctest reports as skipped.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const SKIP = 77;
const chromiumPath = process.env.VIABOT_CHROMIUM || '/usr/bin/chromium';

function parseArgs(argv) {
  const args = {};
  for (let i = 0; i < argv.length; i += 2) {
    if (!argv[i].startsWith('--') || i + 1 >= argv.length) throw new Error(`bad argument '${argv[i]}'`);
    args[argv[i].slice(2)] = argv[i + 1];
  }
  for (const k of ['viabot', 'scenario', 'work']) if (!args[k]) throw new Error(`missing --${k}`);
  return args;
}

let failures = 0;
function check(ok, what) {
  if (!ok) {
    ++failures;
    console.error(`FAIL: ${what}`);
  }
  return ok;
}

// RFC 4180, as output_writer.hpp writes it.
function parseCsv(text) {
  const rows = [];
  let row = [], field = '', quoted = false;
  for (let i = 0; i < text.length; ++i) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { field += '"'; ++i; }
      else if (c === '"') quoted = false;
      else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { row.push(field); field = ''; }
    else if (c === '\n') { row.push(field); rows.push(row); row = []; field = ''; }
    else field += c;
  }
  if (field !== '' || row.length) { row.push(field); rows.push(row); }
  return rows;
}

const started = Date.now();
const stamp = (what) => console.log(`[${((Date.now() - started) / 1000).toFixed(1)} s] ${what}`);

async function main() {
  const args = parseArgs(process.argv.slice(2));
  if (!fs.existsSync(chromiumPath)) {
    console.log(`SKIP: no Chromium at ${chromiumPath} (scripts/bootstrap.sh installs Debian's chromium)`);
    return SKIP;
  }
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch (e) {
    console.error(`FAIL: playwright-core is not installed in tests/replay/node_modules (run scripts/bootstrap.sh): ${e.message}`);
    return 1;
  }

  // 1. The files.
  fs.rmSync(args.work, { recursive: true, force: true });
  fs.mkdirSync(args.work, { recursive: true });
  const run = path.join(args.work, 'run');
  execFileSync(args.viabot, ['run', args.scenario, '--out', run, '--html', '--quiet'], { stdio: 'inherit' });
  const replayFile = path.join(run, 'replay.html');
  const again = path.join(args.work, 'replay_again.html');
  execFileSync(args.viabot, ['replay', run, '--out', again, '--quiet'], { stdio: 'inherit' });
  const html = fs.readFileSync(replayFile);
  check(html.equals(fs.readFileSync(again)), 'viabot run --html and viabot replay write the same file');
  check(fs.statSync(path.join(run, 'summary.json')).mtimeMs >= fs.statSync(replayFile).mtimeMs,
    'summary.json is written after replay.html');
  console.log(`replay.html: ${html.length} bytes`);

  const csv = parseCsv(fs.readFileSync(path.join(run, 'trajectory.csv'), 'utf8'));
  const header = csv.shift();
  check(header.join(',') === 't,robot,x,y,theta,v,w,mode,behavior', 'trajectory.csv header');
  // rows[name] = [{tText, t, x, y, theta, mode}], in file order (time order).
  const rows = new Map();
  for (const r of csv) {
    if (!rows.has(r[1])) rows.set(r[1], []);
    rows.get(r[1]).push({ tText: r[0], t: Number(r[0]), x: Number(r[2]), y: Number(r[3]), theta: Number(r[4]), mode: r[7] });
  }
  const names = [...rows.keys()];

  // 2. The page.
  stamp('files checked');
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'viabot-replay-chromium-'));
  // playwright-core passes --headless and --user-data-dir itself (from
  // `headless` and the profile folder); the rest are the flags a closed
  // network needs (no background, update, sync or QUIC connections).
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
    viewport: { width: 1400, height: 860 },
    deviceScaleFactor: 1,
  });
  try {
    stamp('browser started');
    const page = context.pages()[0] || (await context.newPage());
    const problems = [];
    // Errors and warnings of the page; not Chromium's hint about this test's
    // own getImageData readbacks.
    page.on('console', (m) => {
      if (m.type() !== 'error' && m.type() !== 'warning') return;
      if (m.text().startsWith('Canvas2D: Multiple readback operations')) return;
      problems.push(`console ${m.type()}: ${m.text()}`);
    });
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    const url = pathToFileURL(path.resolve(replayFile)).href;
    const requests = [];
    page.on('request', (r) => { if (r.url() !== url) requests.push(r.url()); });
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction(() => window.viabotReplay && window.viabotReplay.ready, null, { timeout: 10000 });

    stamp('page loaded');
    const hook = await page.evaluate(() => ({
      robots: window.viabotReplay.robots, t0: window.viabotReplay.t0, t1: window.viabotReplay.t1,
      colors: window.viabotReplay.colors, glyph: window.viabotReplay.glyph, dpr: window.devicePixelRatio,
    }));
    check(JSON.stringify(hook.robots) === JSON.stringify(names), `the page's robots ${hook.robots} are the CSV's ${names}`);

    const colourOf = (mode) => (mode === 'viable' ? hook.colors.viable : hook.colors.notViable);
    const near = (a, b, tol) => Math.abs(a[0] - b[0]) <= tol && Math.abs(a[1] - b[1]) <= tol && Math.abs(a[2] - b[2]) <= tol;
    const reach = hook.glyph.tip + 3;

    // Pixels of the canvas at CSS positions, with the robots layer on and off.
    async function pixelsAt(points, expected) {
      return page.evaluate(({ points, expected, reach }) => {
        const canvas = document.getElementById('view');
        const ctx = canvas.getContext('2d');
        const dpr = canvas.width / canvas.getBoundingClientRect().width;
        const grab = () => ctx.getImageData(0, 0, canvas.width, canvas.height).data;
        const at = (d, p) => {
          const x = Math.floor(p[0] * dpr), y = Math.floor(p[1] * dpr);
          if (x < 0 || y < 0 || x >= canvas.width || y >= canvas.height) return null;
          const k = 4 * (y * canvas.width + x);
          return [d[k], d[k + 1], d[k + 2]];
        };
        window.viabotReplay.setLayer('robots', true);
        const on = grab();
        window.viabotReplay.setLayer('robots', false);
        const off = grab();
        window.viabotReplay.setLayer('robots', true);
        // Every pixel the robots changed, and how far it is from the nearest
        // logged position.
        let changed = 0, stray = 0, farthest = 0;
        const perRobot = expected.map(() => 0);
        for (let y = 0; y < canvas.height; ++y) {
          for (let x = 0; x < canvas.width; ++x) {
            const k = 4 * (y * canvas.width + x);
            if (on[k] === off[k] && on[k + 1] === off[k + 1] && on[k + 2] === off[k + 2]) continue;
            ++changed;
            let best = Infinity, who = -1;
            expected.forEach((e, i) => {
              const d = Math.hypot((x + 0.5) / dpr - e[0], (y + 0.5) / dpr - e[1]);
              if (d < best) { best = d; who = i; }
            });
            farthest = Math.max(farthest, best);
            if (best > reach) ++stray; else ++perRobot[who];
          }
        }
        return { on: points.map((p) => at(on, p)), off: points.map((p) => at(off, p)), changed, stray, farthest, perRobot,
          size: [canvas.width, canvas.height] };
      }, { points, expected, reach });
    }

    // Checks every robot at the page's current time against the CSV row `row[name]`.
    async function checkRobotsAt(label, rowOf) {
      const expected = [], points = [], info = [];
      for (const name of names) {
        const row = rowOf(name);
        const [px, mapped, state] = await page.evaluate(([n, x, y]) => [window.viabotReplay.robotPixel(n),
          window.viabotReplay.worldToPixel(x, y), window.viabotReplay.robotState(n)], [name, row.x, row.y]);
        check(px && Math.abs(px[0] - mapped[0]) < 1e-6 && Math.abs(px[1] - mapped[1]) < 1e-6,
          `${label}: ${name} is drawn at the logged position (${row.x}, ${row.y}) -> ${mapped}, hook says ${px}`);
        check(state && state.x === row.x && state.y === row.y && state.theta === row.theta,
          `${label}: ${name}'s pose is the logged one exactly`);
        expected.push(mapped);
        const ux = Math.cos(row.theta), uy = -Math.sin(row.theta);
        info.push({ name, row, mapped });
        points.push(mapped, [mapped[0] + 5 * ux, mapped[1] + 5 * uy], [mapped[0] - (hook.glyph.back + 4) * ux, mapped[1] - (hook.glyph.back + 4) * uy]);
      }
      const corner = [6, (await page.evaluate(() => document.getElementById('view').getBoundingClientRect().height)) - 30];
      points.push(corner);
      const px = await pixelsAt(points, expected);
      info.forEach((r, i) => {
        const want = colourOf(r.row.mode);
        // A robot may stand on another: then either one's colour will do.
        const allowed = info.filter((o) => Math.hypot(o.mapped[0] - r.mapped[0], o.mapped[1] - r.mapped[1]) < 2 * reach)
          .map((o) => colourOf(o.row.mode));
        const [centre, ahead, behind] = [px.on[3 * i], px.on[3 * i + 1], px.on[3 * i + 2]];
        check(centre && allowed.some((c) => near(centre, c, 3)),
          `${label}: ${r.name} (${r.row.mode}) at pixel ${r.mapped.map((v) => v.toFixed(1))} has colour ${centre}, want ${want}`);
        check(ahead && allowed.some((c) => near(ahead, c, 3)), `${label}: ${r.name}'s heading: the pixel ahead has colour ${ahead}`);
        const alone = info.every((o) => o === r || Math.hypot(o.mapped[0] - r.mapped[0], o.mapped[1] - r.mapped[1]) > 3 * reach);
        if (alone) {
          check(behind && near(behind, px.off[3 * i + 2], 0), `${label}: ${r.name}: the pixel behind it is not robot (${behind})`);
        }
        check(px.perRobot[i] >= 60, `${label}: ${r.name}'s glyph covers ${px.perRobot[i]} pixels (want ≥ 60)`);
      });
      check(px.stray === 0, `${label}: ${px.stray} pixels drawn by the robots away from every logged position (farthest ${px.farthest.toFixed(1)} px)`);
      const c = px.on[px.on.length - 1];
      check(c && near(c, hook.colors.background, 0), `${label}: the corner ${corner} is background (${c})`);
      console.log(`${label}: ${names.length} robot(s) at their logged positions, ${px.changed} robot pixels, none stray`);
    }

    // 3. At the start, then scrubbed with the slider to logged times.
    check(await page.evaluate(() => window.viabotReplay.time()) === rows.get(names[0])[0].t, 'the page starts at the first sample');
    await checkRobotsAt('start', (n) => rows.get(n)[0]);
    const first = rows.get(names[0]);
    for (const f of [0.37, 0.71, 1]) {
      const target = first[Math.min(first.length - 1, Math.floor(f * (first.length - 1)))];
      // What a user's drag does: set the slider's value, fire 'input'.
      // (locator.fill refuses a 17-digit value that the slider would print
      // shorter; it is the same double.)
      await page.locator('#scrub').evaluate((el, v) => {
        el.value = v;
        el.dispatchEvent(new Event('input', { bubbles: true }));
      }, target.tText);
      const now = await page.evaluate(() => window.viabotReplay.time());
      check(now === target.t, `scrubbed to ${target.tText}, the page is at ${now}`);
      const text = await page.locator('#time').textContent();
      check(text === target.t.toFixed(2), `the clock shows ${text} at t = ${target.tText}`);
      await checkRobotsAt(`t=${target.tText}`, (n) => rows.get(n).find((r) => r.t === target.t));
    }

    // 4. Play and pause; zoom and pan.
    await page.evaluate((t) => window.viabotReplay.seek(t), hook.t0);
    await page.locator('#play').click();
    await page.waitForFunction((t0) => window.viabotReplay.time() > t0 + 0.2, hook.t0, { timeout: 10000 });
    await page.locator('#play').click();
    const paused = await page.evaluate(() => [window.viabotReplay.playing(), window.viabotReplay.time()]);
    check(!paused[0] && paused[1] > hook.t0, `play advanced the time to ${paused[1]} and pause stopped it`);
    const box = await page.locator('#view').boundingBox();
    const probe = [box.width * 0.4, box.height * 0.45];
    const before = await page.evaluate(() => [window.viabotReplay.worldToPixel(0, 0), window.viabotReplay.worldToPixel(0.1, 0)]);
    await page.mouse.move(box.x + probe[0], box.y + probe[1]);
    await page.mouse.wheel(0, -300);
    await page.waitForFunction((w) => window.viabotReplay.worldToPixel(0.1, 0)[0] - window.viabotReplay.worldToPixel(0, 0)[0] > w * 1.05,
      before[1][0] - before[0][0], { timeout: 5000 });
    const zoomed = await page.evaluate(() => [window.viabotReplay.worldToPixel(0, 0), window.viabotReplay.worldToPixel(0.1, 0)]);
    const ratio = (zoomed[1][0] - zoomed[0][0]) / (before[1][0] - before[0][0]);
    const expectFixed = [probe[0] + (before[0][0] - probe[0]) * ratio, probe[1] + (before[0][1] - probe[1]) * ratio];
    check(Math.abs(zoomed[0][0] - expectFixed[0]) < 0.5 && Math.abs(zoomed[0][1] - expectFixed[1]) < 0.5,
      `the wheel zooms (×${ratio.toFixed(3)}) about the cursor`);
    await page.mouse.move(box.x + 300, box.y + 300);
    await page.mouse.down();
    await page.mouse.move(box.x + 340, box.y + 270, { steps: 4 });
    await page.mouse.up();
    const panned = await page.evaluate(() => window.viabotReplay.worldToPixel(0, 0));
    check(Math.abs(panned[0] - zoomed[0][0] - 40) < 1e-6 && Math.abs(panned[1] - zoomed[0][1] + 30) < 1e-6,
      `a drag of (40, -30) pans by it: ${panned[0] - zoomed[0][0]}, ${panned[1] - zoomed[0][1]}`);
    const at = first[Math.floor(0.71 * (first.length - 1))];
    await page.evaluate((t) => window.viabotReplay.seek(t), at.t);
    await checkRobotsAt(`zoomed, t=${at.tText}`, (n) => rows.get(n).find((r) => r.t === at.t));
    await page.locator('#view').dblclick({ position: { x: 20, y: 20 } });

    // 5. The screenshot, at a moment where the formation has formed.
    await page.evaluate((t) => window.viabotReplay.seek(t), first[Math.floor(0.62 * (first.length - 1))].t);
    const shot = path.join(args.work, 'replay.png');
    await page.screenshot({ path: shot });
    console.log(`screenshot: ${shot}`);
    if (process.env.VIABOT_README_IMAGE) {
      fs.copyFileSync(shot, process.env.VIABOT_README_IMAGE);
      console.log(`copied to ${process.env.VIABOT_README_IMAGE}`);
    }

    check(problems.length === 0, `no console errors or warnings: ${problems.join(' | ')}`);
    check(requests.length === 0, `no request but the file itself: ${requests.join(' ')}`);
  } finally {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
  if (failures === 0) console.log('replay browser test: passed');
  return failures === 0 ? 0 : 1;
}

main().then((code) => process.exit(code), (e) => {
  console.error(`FAIL: ${e && e.stack ? e.stack : e}`);
  process.exit(1);
});
