/**
 * npm run walkthrough [-- --out docs] [--only push,overlay,no-webgpu,scene-change,inspector,pipeline]: the screenshots of docs/walkthrough.md, taken headless
 * (SwiftShader) from the app as a new user meets it: a push, the stats overlay, the compiling and
 * no-WebGPU cards, the wheel hint, a change of scene with the slow-device offer; and the particle
 * inspector and the pipeline mode's passes of docs/architecture.md (docs/pipeline/). The stills of
 * `npm run shot -- --time` are taken by that command (see docs/walkthrough.md).
 */
import path from 'node:path';
import type { Page } from 'puppeteer-core';
import { launchBrowser } from './headless/browser.ts';
import { startDevServer } from './headless/server.ts';
import { parseArgs } from '../bench/lib/headless.ts';

const args = parseArgs(process.argv.slice(2));
const outDir = String(args.get('out') ?? 'docs');
const only = typeof args.get('only') === 'string' ? new Set(String(args.get('only')).split(',')) : null;
const want = (part: string) => only === null || only.has(part);
const server = await startDevServer();
const browser = await launchBrowser();

const FIXTURE = '/tests/browser/fixtures/first-use.ts';
const DEMO = '/tests/browser/fixtures/demo.ts';
const INSPECTOR = '/tests/browser/fixtures/inspector.ts';
const PIPELINE = '/tests/browser/fixtures/pipeline.ts';
const a = 0.05715;

const call = <T>(page: Page, module: string, name: string, ...callArgs: unknown[]) =>
  page.evaluate(`import(${JSON.stringify(module)}).then((m) => m[${JSON.stringify(name)}](...${JSON.stringify(callArgs)}))`) as Promise<T>;

async function open(url: string, width: number, height: number, before?: (page: Page) => Promise<unknown>): Promise<Page> {
  const page = await browser.newPage();
  page.on('console', (m) => console.log(`  page: ${m.text()}`));
  await page.setViewport({ width, height });
  if (before) await before(page);
  await page.goto(new URL(url, server.url).href, { waitUntil: 'load' });
  return page;
}

async function shot(page: Page, name: string, selector?: string): Promise<void> {
  const file = path.join(outDir, `walkthrough-${name}.png`) as `${string}.png`;
  if (selector) await (await page.$(selector))!.screenshot({ path: file });
  else await page.screenshot({ path: file });
  console.log(`walkthrough: wrote ${file}`);
}

try {
  // 1. The push: the dam break without gravity (it stays put unless pushed), dragged across.
  if (want('push')) {
    const page = await open('/index.html?scene=dam-break&gravity=0&particles=4096&realtime=0&substeps=4&controls=0&stats=0', 720, 420);
    await call(page, DEMO, 'ready', '#fluid', 3);
    await shot(page, 'push-before');
    const from = await call<{ x: number; y: number }>(page, FIXTURE, 'screenPoint', '#fluid', [0.25 * a, a, a / 4]);
    const to = await call<{ x: number; y: number }>(page, FIXTURE, 'screenPoint', '#fluid', [2 * a, a, a / 4]);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let i = 1; i <= 16; i++) {
      await page.mouse.move(from.x + ((to.x - from.x) * i) / 16, from.y + ((to.y - from.y) * i) / 16);
      await call(page, DEMO, 'frames', '#fluid', 1);
    }
    await page.mouse.up();
    await call(page, DEMO, 'frames', '#fluid', 20);
    await shot(page, 'push-after');
    await page.close();
  }

  // 2. The overlay at the README iframe's size: collapsed by default, expanded by its toggle.
  // 3. The compiling card, shot as soon as the element is added.
  if (want('overlay')) {
    const page = await open('/tests/browser/pages/blank.html', 680, 400);
    await page.evaluate(() => localStorage.removeItem('sph-fluid:stats-collapsed'));
    await page.evaluate(`import('/src/app/element.ts').then((m) => m.defineSphFluid())`);
    await page.evaluate(() => {
      const el = document.createElement('sph-fluid');
      el.id = 'sized';
      for (const [k, v] of Object.entries({ scene: 'dam-break', particles: '4096', k: '400' })) el.setAttribute(k, v);
      el.style.cssText = 'width:640px;height:360px;margin:20px';
      document.body.style.margin = '0';
      document.body.replaceChildren(el);
    });
    await shot(page, 'compiling', '#sized');
    await call(page, FIXTURE, 'overlayUntil', '#sized', 'steps/frame', 400);
    await call(page, DEMO, 'frames', '#sized', 10);
    await shot(page, 'overlay-collapsed', '#sized');
    await call(page, FIXTURE, 'clickOverlayToggle', '#sized');
    await call(page, DEMO, 'frames', '#sized', 4);
    await shot(page, 'overlay-expanded', '#sized');
    await page.evaluate(() => localStorage.removeItem('sph-fluid:stats-collapsed'));

    // 4. The wheel over the element scrolls the page and shows how to zoom.
    await page.evaluate(() => document.body.append(Object.assign(document.createElement('div'), { style: 'height:2000px' })));
    const centre = await call<{ x: number; y: number }>(page, FIXTURE, 'canvasCentre', '#sized');
    await page.mouse.move(centre.x, centre.y);
    await page.mouse.wheel({ deltaY: 60 });
    await shot(page, 'wheel-hint');
    await page.close();
  }

  // 3b. No WebGPU.
  if (want('no-webgpu')) {
    // As a string: tsx's transform of a function would reach the page with helpers it lacks.
    const page = await open('/index.html', 720, 420, (p) =>
      p.evaluateOnNewDocument(`Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined, configurable: true })`),
    );
    await call(page, DEMO, 'ready', '#fluid', 0);
    await shot(page, 'no-webgpu');
    await page.close();
  }

  // 5. A change of scene: the count it brings is said, and on a slow device a smaller one offered
  // (once five frames at the new count have measured the step).
  if (want('scene-change')) {
    const page = await open('/index.html?particles=2048', 900, 480);
    await call(page, DEMO, 'ready', '#fluid', 2);
    await call(page, DEMO, 'setParams', '#fluid', { scene: 'hydrostatic' });
    const offered = await page
      .waitForFunction(() => (document.getElementById('fluid') as unknown as { messageTexts: string[] }).messageTexts.some((m) => m.includes('per step')), {
        timeout: 600_000,
      })
      .then(() => true, () => false);
    if (!offered) console.log('walkthrough: no smaller count offered (the step fits a frame here)');
    await shot(page, 'scene-change');
    await page.close();
  }
  // 6. The inspector: a particle inside the collapsing dam break at 0.1 s, close up.
  if (want('inspector')) {
    const page = await open('/index.html?scene=dam-break&solver=wcsph&particles=8000&realtime=0&substeps=50&controls=0&stats=0', 900, 560);
    await call(page, DEMO, 'ready', '#fluid', 2);
    while ((await call<{ com: number[]; time: number }>(page, DEMO, 'centreOfMass', '#fluid')).time < 0.1) await call(page, DEMO, 'advance', '#fluid', 100);
    await call(page, DEMO, 'pause', '#fluid');
    const depth = a / 2; // the dam break's tank (src/scenes/catalog.ts)
    const id = await call<number>(page, INSPECTOR, 'particleNearest', '#fluid', [0.9 * a, 0.35 * a, depth / 2]);
    await call(page, INSPECTOR, 'frameCamera', '#fluid', [0.95 * a, 0.35 * a, depth / 2], 0.16);
    await call(page, DEMO, 'setParams', '#fluid', { inspect: id });
    await page.waitForFunction(() => /density/.test((document.getElementById('fluid') as unknown as { inspectorText: string }).inspectorText), { timeout: 600_000 });
    await call(page, DEMO, 'frames', '#fluid', 3);
    const file = path.join(outDir, 'pipeline', 'inspector.png') as `${string}.png`;
    await page.screenshot({ path: file });
    console.log(`walkthrough: wrote ${file}`);
    await page.close();
  }
  // 7. The pipeline mode: each pass of one step of the dam break at 0.15 s, with its panel.
  if (want('pipeline')) {
    const page = await open('/index.html?scene=dam-break&solver=wcsph&particles=2048&realtime=0&substeps=50&controls=0', 900, 560);
    await call(page, DEMO, 'ready', '#fluid', 2);
    while ((await call<{ com: number[]; time: number }>(page, DEMO, 'centreOfMass', '#fluid')).time < 0.15) await call(page, DEMO, 'advance', '#fluid', 100);
    await call(page, DEMO, 'setParams', '#fluid', { pipeline: true });
    await call(page, DEMO, 'frames', '#fluid', 2);
    await page.focus('#fluid');
    type View = { text: string; passesDone: number; lastPass: string; colorMode: string; view: string };
    for (let k = 1; ; k++) {
      const before = await call<View>(page, PIPELINE, 'pipelineView', '#fluid');
      await page.keyboard.press('ArrowRight');
      // Until the pass has run, its colour is drawn and its GPU time has come back.
      let v = before;
      while (v.passesDone === before.passesDone || !/GPU [\d.]+ ms/.test(v.text) || (v.passesDone > 0 && v.view !== 'spheres')) {
        await new Promise((r) => setTimeout(r, 200));
        v = await call<View>(page, PIPELINE, 'pipelineView', '#fluid');
      }
      await call(page, DEMO, 'frames', '#fluid', 3);
      const file = path.join(outDir, 'pipeline', `pass-${k}-${v.lastPass.replace(/ /g, '-')}.png`) as `${string}.png`;
      await page.screenshot({ path: file });
      console.log(`walkthrough: wrote ${file}`);
      if (v.passesDone === 0) break;
    }
    await page.close();
  }
} finally {
  await browser.close().catch(() => undefined);
  await server.close();
}
