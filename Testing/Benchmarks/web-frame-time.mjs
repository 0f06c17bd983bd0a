// The scene page's responsiveness: builds the phantom's scene at the default detail and at a
// finer edge length (over 300,000 triangles), opens each page in headless Chromium, and prints
// the time to open, the mean frame time of a turning view and the time to pick an organ under
// the pointer, beside `rapid-anatomy view` (VTK, OpenGL) drawing the same organs in the same run.
//   node web-frame-time.mjs BUILD_DIR [CHROMIUM]
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import puppeteer from 'puppeteer-core';

const [buildDir, chromium = '/usr/bin/chromium'] = process.argv.slice(2);
if (!buildDir) {
  console.error('usage: node web-frame-time.mjs BUILD_DIR [CHROMIUM]');
  process.exit(2);
}
const tool = resolve(buildDir, 'bin/rapid-anatomy');
/** The picture both draw: 1280 x 720, the panel beside the page's view. */
const VIEW = { width: 1280, height: 720, panel: 290 };
const FRAMES = 30;
const PICKS = 20;
/** The scenes: the default, and a finer edge length that passes 300,000 triangles. */
const SCENES = [
  { name: 'phantom, default detail', options: [] },
  { name: 'phantom, 1.4 mm edges', options: ['--edge-length', '1.4'] },
];

function run(command, args) {
  const result = spawnSync(command, args, { encoding: 'utf8', maxBuffer: 1 << 26 });
  if (result.status !== 0) {
    throw new Error(`${command} ${args.join(' ')} failed: ${(result.stderr || '').trim().split('\n').pop()}`);
  }
  return result.stdout;
}

const work = mkdtempSync(join(tmpdir(), 'ra-web-bench-'));
try {
  run(tool, ['phantom', '--output', join(work, 'phantom')]);
  const browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  const version = await browser.version();
  const rows = [];
  for (const scene of SCENES) {
    const dir = join(work, `scene-${rows.length}`);
    run(tool, ['scene', '--labels', join(work, 'phantom/labels.nii.gz'), '--output', dir, ...scene.options]);
    const page = await browser.newPage();
    await page.setViewport({ width: VIEW.width + VIEW.panel, height: VIEW.height });
    const t0 = performance.now();
    await page.goto(pathToFileURL(join(dir, 'index.html')).href);
    await page.waitForFunction(() => document.body.dataset.ready === 'true', { timeout: 300000 });
    const openSeconds = (performance.now() - t0) / 1000;
    const figures = await page.evaluate(
      (frames, picks) => {
        const v = window.raViewer;
        const rect = v.renderer.domElement.getBoundingClientRect();
        const msPerFrame = v.timeFrames(frames);
        const msMoving = v.quality.halfWhileMoving
          ? v.timeFrames(frames, v.renderer.getPixelRatio() * 0.5)
          : msPerFrame;
        const quality = v.quality.clearcoat ? 'full' : v.quality.halfWhileMoving ? 'no coat, half-res moving' : 'no coat';
        v.resetView();
        const t = performance.now();
        for (let i = 0; i < picks; ++i) {
          v.organAt(rect.left + (rect.width * (i + 1)) / (picks + 1), rect.top + rect.height / 2);
        }
        return { triangles: v.triangles, organs: v.organs.length, msPerFrame, msMoving, quality, msPerPick: (performance.now() - t) / picks };
      },
      FRAMES,
      PICKS,
    );
    await page.close();
    // The peer: the same organs in `rapid-anatomy view` (VTK's OpenGL, Phong, no shadows), under
    // Xvfb where there is no display.
    const models = readdirSync(dir, { withFileTypes: true })
      .filter((e) => e.isDirectory() && existsSync(join(dir, e.name, 'model.vtp')))
      .map((e) => join(dir, e.name, 'model.vtp'));
    const view = [tool, 'view', ...models, '--size', String(VIEW.width), String(VIEW.height), '--frames', String(FRAMES)];
    const out = process.env.DISPLAY ? run(view[0], view.slice(1)) : run('xvfb-run', ['-a', '-s', '-screen 0 1920x1080x24', ...view]);
    const vtk = JSON.parse(out.slice(out.indexOf('{')));
    rows.push({ ...scene, ...figures, openSeconds, vtkFps: vtk.fps });
  }
  await browser.close();

  console.log(`Scene page in ${version} (headless, SwiftShader: WebGL on the CPU), view ${VIEW.width} x ${VIEW.height};`);
  console.log(`the peer is rapid-anatomy view (VTK OpenGL2 on Mesa under Xvfb, the same organs and size).`);
  console.log(`${FRAMES} frames of a turning view, each waited for; picks: the organ under the pointer. The page`);
  console.log('picks its quality on opening: over 50 ms a frame, no clear coat, then half resolution while moving.\n');
  const header = ['scene', 'organs', 'triangles', 'open s', 'quality chosen', 'ms/frame still', 'moving', 'fps moving', 'pick ms', 'VTK view fps'];
  const table = rows.map((r) => [
    r.name,
    String(r.organs),
    r.triangles.toLocaleString('en-US'),
    r.openSeconds.toFixed(2),
    r.quality,
    r.msPerFrame.toFixed(1),
    r.msMoving.toFixed(1),
    (1000 / r.msMoving).toFixed(1),
    r.msPerPick.toFixed(1),
    Number(r.vtkFps).toFixed(1),
  ]);
  const widths = header.map((h, i) => Math.max(h.length, ...table.map((row) => row[i].length)));
  const line = (cells) => cells.map((c, i) => (i === 0 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join('  ');
  console.log(line(header));
  table.forEach((row) => console.log(line(row)));
  console.log('\nThe paper: 20 fps for its scene, on its 2010 GPU. A GPU draws these pages at the display rate;');
  console.log('SwiftShader here is a lower bound.');
} finally {
  rmSync(work, { recursive: true, force: true });
}
