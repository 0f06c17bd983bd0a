// Opens a scene page (`scene` or `build` writes DIR/index.html) in headless Chromium, network
// off, and checks what a user would: every organ listed and in the scene graph under its name
// (as the .glb's node extras give it, read here independently), no console errors, a picture
// that is not empty and changes where an organ is hidden or clipped; with --organ NAME, a click
// on that organ's centre names it and the distance tool measures two of its vertices within
// 1%; with --xr, an emulated headset (iwer) enters VR, renders both eyes, and a controller ray
// selects the organ, toggles it from the organ list and grabs the model.
//   node web-viewer-test.mjs --chromium PATH --page DIR/index.html --glb DIR/scene.glb
//     [--organ liver] [--xr] [--title-file FILE]
import { readFile } from 'node:fs/promises';
import { dirname, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';
import puppeteer from 'puppeteer-core';
import { build } from 'esbuild';

const { values: args } = parseArgs({
  options: {
    chromium: { type: 'string', default: '/usr/bin/chromium' },
    page: { type: 'string' },
    glb: { type: 'string' },
    organ: { type: 'string' },
    xr: { type: 'boolean', default: false },
    'title-file': { type: 'string' },
  },
});
if (!args.page || !args.glb) {
  console.error('usage: node web-viewer-test.mjs --page DIR/index.html --glb DIR/scene.glb [--organ NAME] [--xr]');
  process.exit(2);
}

/** Tolerances of the checks, each with its reason. */
const CHECKS = {
  // A picture "not empty": organs cover more than this share of the view.
  minFilledShare: 0.02,
  // A cut that takes the front half away shows the inside over much of the organs' area.
  minOpenedShare: 0.2,
  // Hiding an organ changes at least this share of the pixels it covers when drawn alone (the
  // rest lies behind other organs), and almost nothing outside them (antialiased edges).
  minVanishedShare: 0.3,
  maxChangedOutsideShare: 0.02,
  // The distance tool against the true distance of two vertices.
  distanceTolerance: 0.01,
  // Front-facing vertices for the distance tool: normal within ~25 degrees of the view.
  frontFacing: 0.9,
};

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) {
    failures += 1;
  }
}

/** The .glb's JSON and binary chunks (glTF 2.0 binary layout). */
async function readGLB(path) {
  const bytes = await readFile(path);
  const jsonLength = bytes.readUInt32LE(12);
  const json = JSON.parse(bytes.subarray(20, 20 + jsonLength).toString('utf8'));
  const binStart = 20 + jsonLength + 8;
  return { json, bin: bytes.subarray(binStart) };
}

function accessorFloats(glb, index) {
  const accessor = glb.json.accessors[index];
  const view = glb.json.bufferViews[accessor.bufferView];
  const start = (view.byteOffset ?? 0) + (accessor.byteOffset ?? 0);
  const width = { VEC3: 3, VEC2: 2, VEC4: 4, SCALAR: 1 }[accessor.type];
  const floats = new Float32Array(accessor.count * width);
  for (let i = 0; i < floats.length; ++i) {
    floats[i] = glb.bin.readFloatLE(start + 4 * i);
  }
  return floats;
}

const glb = await readGLB(args.glb);
const nodeName = (node) => String(node.extras?.name ?? node.name);
const expected = glb.json.nodes.filter((n) => n.mesh !== undefined).map(nodeName);

// The emulated headset: iwer bundled here and installed before the page's own script runs,
// over Chromium's own navigator.xr (present, but with no headset behind it).
let xrRuntime = '';
if (args.xr) {
  const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
  const bundled = await build({
    stdin: {
      contents:
        "import { XRDevice, metaQuest3 } from 'iwer';" +
        'const device = new XRDevice(metaQuest3); device.stereoEnabled = true;' +
        'device.installRuntime({ forceInstall: true }); window.raHeadset = device;',
      resolveDir: root,
    },
    bundle: true,
    write: false,
    format: 'iife',
    logLevel: 'warning',
  });
  xrRuntime = bundled.outputFiles[0].text;
}

const browser = await puppeteer.launch({
  executablePath: args.chromium,
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--window-size=1100,700'],
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1100, height: 700 });
  const errors = [];
  const fetched = [];
  page.on('console', (m) => {
    if (m.type() === 'error') {
      errors.push(m.text());
    }
  });
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('dialog', async (d) => {
    errors.push(`a dialog opened: ${d.message()}`);
    await d.dismiss();
  });
  // Network off: the page itself from disk, and the blob: and data: URLs it makes, nothing else.
  const pageURL = pathToFileURL(resolve(args.page)).href;
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    const url = r.url();
    if (url === pageURL || url.startsWith('blob:') || url.startsWith('data:')) {
      r.continue();
    } else {
      fetched.push(url);
      r.abort();
    }
  });
  await page.setOfflineMode(true);
  if (xrRuntime) {
    await page.evaluateOnNewDocument(xrRuntime);
  }
  const t0 = Date.now();
  await page.goto(pageURL, { waitUntil: 'load' });
  await page.waitForFunction(
    () => document.body.dataset.ready === 'true' || !document.getElementById('ra-error').hidden,
    { timeout: 120000 },
  );
  console.log(`${args.page}: opened in ${Date.now() - t0} ms`);
  const shown = await page.evaluate(() => document.getElementById('ra-error').hidden);
  check(shown, `the page shows the scene (${await page.$eval('#ra-error', (e) => e.textContent)})`);
  if (!shown) {
    throw new Error('the page did not open');
  }

  // The listing, the scene graph and the title.
  const listed = await page.$$eval('#ra-organs .ra-name', (names) => names.map((n) => n.textContent));
  check(JSON.stringify(listed) === JSON.stringify(expected), `the panel lists the ${expected.length} organs by name`);
  const inGraph = await page.evaluate((names) => {
    const found = new Set();
    window.raViewer.scene.traverse((o) => o.isMesh && found.add(o.name));
    return names.filter((n) => found.has(n)).length;
  }, expected);
  check(inGraph === expected.length, `every organ is in the scene graph under its name (${inGraph}/${expected.length})`);
  // Each organ's surface as its look wrote it: the glTF material's opacity and clear coat.
  const written = Object.fromEntries(
    glb.json.nodes
      .filter((n) => n.mesh !== undefined)
      .map((n) => {
        const material = glb.json.materials[glb.json.meshes[n.mesh].primitives[0].material];
        const opacity = material.alphaMode === 'BLEND' ? material.pbrMetallicRoughness.baseColorFactor[3] : 1;
        return [nodeName(n), { opacity, clearcoat: material.extensions?.KHR_materials_clearcoat?.clearcoatFactor ?? null }];
      }),
  );
  // A slow renderer drops the coats to keep the frame rate (quality.clearcoat false).
  const coats = await page.evaluate(() => window.raViewer.quality.clearcoat);
  const drawn = await page.evaluate(() => {
    const out = {};
    window.raViewer.scene.traverse((o) => {
      if (o.isMesh && o.material.isMeshPhysicalMaterial) {
        out[o.name] = { opacity: o.material.opacity, transparent: o.material.transparent, clearcoat: o.material.clearcoat };
      }
    });
    return out;
  });
  const surfaceKept = expected.every((name) => {
    const w = written[name];
    const d = drawn[name];
    return d && Math.abs(d.opacity - w.opacity) < 1e-6 && d.transparent === w.opacity < 1 &&
      (!coats || w.clearcoat === null || Math.abs(d.clearcoat - w.clearcoat) < 1e-6);
  });
  const translucent = expected.filter((name) => written[name].opacity < 1);
  check(surfaceKept, `every organ is drawn with its look's opacity and clear coat (translucent: ${translucent.join(', ') || 'none'}${coats ? '' : '; coats dropped for speed'})`);
  const injected = await page.evaluate(
    () => document.querySelectorAll('#ra-panel img, #ra-panel script, #ra-panel b, #ra-panel iframe').length,
  );
  check(injected === 0, 'no markup from organ names or the title reaches the page');
  if (args['title-file']) {
    const given = await readFile(args['title-file'], 'utf8');
    const title = await page.evaluate(() => [document.title, document.querySelector('#ra-panel h1').textContent]);
    check(title[0] === given && title[1] === given, `the title reads as given (${JSON.stringify(title[0])})`);
  }

  const picture = async () => {
    const { width, height, rgba } = await page.evaluate(() => window.raViewer.readPixels());
    return { width, height, data: Buffer.from(rgba, 'base64') };
  };
  const background = (p, i) => {
    const bg = [0x1e, 0x22, 0x26];
    return Math.abs(p.data[i] - bg[0]) + Math.abs(p.data[i + 1] - bg[1]) + Math.abs(p.data[i + 2] - bg[2]) < 6;
  };
  const differs = (a, b, i) =>
    Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]) > 6;
  const pixels = (p) => p.width * p.height;

  const full = await picture();
  let filled = 0;
  for (let i = 0; i < full.data.length; i += 4) {
    filled += background(full, i) ? 0 : 1;
  }
  check(filled > CHECKS.minFilledShare * pixels(full), `the picture is not empty (${((100 * filled) / pixels(full)).toFixed(1)}% covered)`);

  const organ = args.organ ?? expected[0];
  const index = expected.indexOf(organ);
  check(index >= 0, `the scene has ${organ}`);
  const row = `#ra-organs li[data-organ="${index}"]`;

  // Hidden: its pixels vanish (those drawn when it is alone), and only those change.
  await page.click(`${row} .ra-isolate`);
  const alone = await picture();
  await page.click('#ra-show-all');
  await page.click(`${row} input[type=checkbox]`);
  const hidden = await picture();
  let mask = 0;
  let vanished = 0;
  let outside = 0;
  for (let i = 0; i < full.data.length; i += 4) {
    const inOrgan = !background(alone, i);
    mask += inOrgan ? 1 : 0;
    if (differs(full, hidden, i)) {
      if (inOrgan) {
        vanished += 1;
      } else {
        outside += 1;
      }
    }
  }
  check(
    mask > 0 && vanished >= CHECKS.minVanishedShare * mask && outside <= CHECKS.maxChangedOutsideShare * mask,
    `hiding ${organ} changes ${vanished} of its ${mask} pixels and ${outside} elsewhere`,
  );
  await page.click('#ra-show-all');

  // Clipped: a coronal cut through the middle, the front half taken away, opens the organs up.
  await page.select('#ra-clip-axis', 'z');
  await page.click('#ra-clip-flip');
  const clipped = await picture();
  let changed = 0;
  for (let i = 0; i < full.data.length; i += 4) {
    changed += differs(full, clipped, i) ? 1 : 0;
  }
  check(changed > CHECKS.minOpenedShare * filled, `a coronal cut changes the picture (${changed} pixels)`);
  await page.click('#ra-clip-flip');
  await page.select('#ra-clip-axis', '');

  if (args.organ) {
    // A click on the organ's centre names it, with its volume and size.
    const point = await page.evaluate((i) => {
      const o = window.raViewer.organs[i];
      return window.raViewer.screenPoint(o.center.toArray());
    }, index);
    await page.mouse.click(point.x, point.y);
    const info = await page.$$eval('#ra-info p', (ps) => ps.map((p) => p.textContent));
    check(info[0] === organ && info.some((l) => / ml$/.test(l)) && info.some((l) => / mm /.test(l)),
      `a click on the centre of ${organ} names it: ${JSON.stringify(info)}`);

    // The distance tool, between two of the organ's front-facing vertices (from the .glb), with
    // the organ alone in view so that nothing else is in the way.
    const node = glb.json.nodes.find((n) => nodeName(n) === organ);
    const primitive = glb.json.meshes[node.mesh].primitives[0];
    const positions = accessorFloats(glb, primitive.attributes.POSITION);
    const normals = accessorFloats(glb, primitive.attributes.NORMAL);
    let left = -1;
    let right = -1;
    for (let v = 0; v < positions.length / 3; ++v) {
      if (normals[3 * v + 2] < CHECKS.frontFacing) {
        continue;
      }
      if (left < 0 || positions[3 * v] < positions[3 * left]) {
        left = v;
      }
      if (right < 0 || positions[3 * v] > positions[3 * right]) {
        right = v;
      }
    }
    const vertex = (v) => [positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]];
    const truth = 1000 * Math.hypot(...vertex(left).map((x, k) => x - vertex(right)[k]));
    await page.click(`${row} .ra-isolate`);
    await page.click('#ra-measure');
    for (const v of [left, right]) {
      const p = await page.evaluate((local) => window.raViewer.screenPoint(local), vertex(v));
      await page.mouse.click(p.x, p.y);
    }
    const reading = await page.$eval('#ra-info p', (p) => p.textContent);
    const measured = Number((reading.match(/([\d.]+) mm/) ?? [])[1]);
    check(Math.abs(measured - truth) <= CHECKS.distanceTolerance * truth,
      `the distance tool reads ${measured} mm for a ${truth.toFixed(1)} mm segment`);
    await page.click('#ra-measure');
    await page.click('#ra-show-all');
  }

  if (args.xr) {
    const button = await page.$eval('#ra-vr button', (b) => b.textContent);
    check(button === 'ENTER VR', `the page offers VR (${button})`);
    await page.click('#ra-vr button');
    await page.waitForFunction(() => window.raViewer.xr.presenting && window.raViewer.xr.views === 2, { timeout: 60000 });
    const eyes = await picture();
    const half = eyes.width / 2;
    const covered = [0, 0];
    for (let i = 0; i < eyes.data.length; i += 4) {
      const x = (i / 4) % eyes.width;
      covered[x < half ? 0 : 1] += background(eyes, i) ? 0 : 1;
    }
    check(covered[0] > 0 && covered[1] > 0, `in VR both eyes are drawn (${covered[0]} and ${covered[1]} pixels)`);

    // A controller above the organ, pointing down at its centre, pulls the trigger.
    const aimAt = async (target, from) => {
      await page.evaluate(
        (t, f) => {
          const d = [t[0] - f[0], t[1] - f[1], t[2] - f[2]];
          const n = Math.hypot(...d);
          const [x, y, z] = d.map((c) => c / n);
          // The rotation taking the ray's -Z onto d: axis (-Z x d), angle acos(-Z . d).
          const w = 1 - z;
          const q = w < 1e-9 ? [1, 0, 0, 0] : [y, -x, 0, w];
          const m = Math.hypot(...q);
          const right = window.raHeadset.controllers.right;
          right.position.set(...f);
          right.quaternion.set(...q.map((c) => c / m));
        },
        target,
        from,
      );
    };
    const pull = async (button) => {
      await page.evaluate((b) => window.raHeadset.controllers.right.updateButtonValue(b, 1), button);
      await new Promise((r) => setTimeout(r, 1500));
      await page.evaluate((b) => window.raHeadset.controllers.right.updateButtonValue(b, 0), button);
      await new Promise((r) => setTimeout(r, 1500));
    };
    const centre = await page.evaluate((i) => {
      const o = window.raViewer.organs[i];
      return window.raViewer.root.localToWorld(o.center.clone()).toArray();
    }, index);
    await aimAt(centre, [centre[0], centre[1] + 0.4, centre[2] + 0.05]);
    await pull('trigger');
    const selected = await page.evaluate(() => window.raViewer.xr.selected);
    check(selected === organ, `a controller ray selects ${organ} (${selected})`);

    // The organ list in VR: pointing at the organ's row hides it.
    const rowPoint = await page.evaluate((i) => window.raViewer.xr.rowPoint(i).toArray(), index);
    await aimAt(rowPoint, [rowPoint[0] + 0.3, rowPoint[1], rowPoint[2] + 0.4]);
    await pull('trigger');
    const visible = await page.evaluate((i) => window.raViewer.organs[i].mesh.visible, index);
    check(!visible, `the VR organ list hides ${organ}`);

    // Grab: squeeze, move the hand 20 cm, the model follows.
    const before = await page.evaluate(() => window.raViewer.root.getWorldPosition(window.raViewer.root.position.clone()).toArray());
    await page.evaluate(() => window.raHeadset.controllers.right.updateButtonValue('squeeze', 1));
    await new Promise((r) => setTimeout(r, 1500));
    await page.evaluate(() => {
      const p = window.raHeadset.controllers.right.position;
      p.set(p.x + 0.2, p.y, p.z);
    });
    await new Promise((r) => setTimeout(r, 1500));
    await page.evaluate(() => window.raHeadset.controllers.right.updateButtonValue('squeeze', 0));
    await new Promise((r) => setTimeout(r, 1500));
    const after = await page.evaluate(() => window.raViewer.root.getWorldPosition(window.raViewer.root.position.clone()).toArray());
    const moved = Math.hypot(...after.map((x, k) => x - before[k]));
    check(Math.abs(moved - 0.2) < 0.02, `grabbing moves the model with the hand (${(100 * moved).toFixed(1)} cm)`);
  }

  check(fetched.length === 0, `nothing was fetched from the network (${fetched.slice(0, 3).join(', ')})`);
  check(errors.length === 0, `no console errors (${errors.slice(0, 3).join(' | ')})`);
} finally {
  await browser.close();
}
console.log(failures ? `${failures} check(s) failed` : 'all checks passed');
process.exit(failures ? 1 : 0);
