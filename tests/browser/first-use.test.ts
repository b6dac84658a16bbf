import { describe, expect, it } from 'vitest';
import { usePage, type TestPage } from './harness/page.ts';

/**
 * The page as a new user meets it: the push, the stats overlay, the start, the wheel, a change of
 * scene. Small counts and canvases (SwiftShader is slow), the dam break without gravity where the
 * fluid must stay put unless pushed.
 */
const FIXTURE = '/tests/browser/fixtures/first-use.ts';
const DEMO = '/tests/browser/fixtures/demo.ts';
const a = 0.05715; // the dam break's column width [m]
const VIEWPORT = { width: 640, height: 420 };
const DRAG_VIEWPORT = { width: 480, height: 320 };

/**
 * Runs `steps` steps from rest, once untouched and once with a mouse drag across the column from
 * its left to its right side (12 moves, one frame each): the difference of the centres of mass is
 * what the drag did.
 */
async function dragEffect(p: TestPage, steps: number): Promise<{ dx: number; still: number[]; dragged: number[] }> {
  await p.page.setViewport(DRAG_VIEWPORT);
  await p.run(DEMO, 'ready', '#fluid');
  let start = await p.run<number>(FIXTURE, 'restart', '#fluid');
  const still = await p.run<{ com: number[] }>(FIXTURE, 'centreAfter', '#fluid', start, steps);
  const from = await p.run<{ x: number; y: number }>(FIXTURE, 'screenPoint', '#fluid', [0.25 * a, a, a / 4]);
  const to = await p.run<{ x: number; y: number }>(FIXTURE, 'screenPoint', '#fluid', [1.5 * a, a, a / 4]);
  start = await p.run<number>(FIXTURE, 'restart', '#fluid');
  await p.page.mouse.move(from.x, from.y);
  await p.page.mouse.down();
  const moves = 12;
  for (let i = 1; i <= moves; i++) {
    await p.page.mouse.move(from.x + ((to.x - from.x) * i) / moves, from.y + ((to.y - from.y) * i) / moves);
    await p.run(DEMO, 'frames', '#fluid', 1);
  }
  await p.page.mouse.up();
  const dragged = await p.run<{ com: number[] }>(FIXTURE, 'centreAfter', '#fluid', start, steps);
  return { dx: dragged.com[0] - still.com[0], still: still.com, dragged: dragged.com };
}

// A drag 1.25a to the right across the column must shift the whole fluid's centre of mass to the
// right by at least 0.1 mm: 10× the 9 µm the push managed when its point lay outside the thin
// tank. How far the fluid goes depends on how many frames the drag spans, which the page's frame
// pacing decides (measured 0.27–6.2 mm across runs and machine loads), so the bound is set well
// under the smallest measured shift. The untouched run is the same seeded fill, so anything else moves
// both runs alike.
const MIN_SHIFT = 1e-4;

describe('first use: a fixed 2 steps per frame', () => {
  const page = usePage('/index.html?scene=dam-break&gravity=0&particles=2048&realtime=0&substeps=2&controls=0');

  it('a mouse drag moves the fluid measurably in the drag direction', async () => {
    const r = await dragEffect(page(), 50);
    console.log(`drag, 2 steps/frame: Δx = ${(r.dx * 1000).toFixed(3)} mm (still ${JSON.stringify(r.still)}, dragged ${JSON.stringify(r.dragged)})`);
    expect(r.dx).toBeGreaterThan(MIN_SHIFT);
  });

  it('the stats overlay: frame time and fps agree, a toggle collapses it and the choice survives a reload', async () => {
    const p = page();
    await p.page.evaluate(() => localStorage.removeItem('sph-fluid:stats-collapsed'));
    await p.page.reload({ waitUntil: 'load' });
    await p.run(DEMO, 'ready', '#fluid', 6);
    const first = await p.run<{ collapsed: boolean; summary: string; lines: string[] }>(FIXTURE, 'overlay', '#fluid');
    // 640 px wide is a small element: the overlay starts collapsed to its summary line.
    expect(first.collapsed).toBe(true);
    const rate = /([\d.]+) fps · frame ([\d.]+) ms/.exec(first.summary);
    expect(rate, first.summary).not.toBeNull();
    // The fps is the one the median frame time implies (each rounded to 3 digits: 1 % together).
    expect(Math.abs(Number(rate![1]) * Number(rate![2]) - 1000), first.summary).toBeLessThan(10);
    await p.run(FIXTURE, 'clickOverlayToggle', '#fluid');
    expect((await p.run<{ collapsed: boolean }>(FIXTURE, 'overlay', '#fluid')).collapsed).toBe(false);
    await p.page.reload({ waitUntil: 'load' });
    await p.run(DEMO, 'ready', '#fluid', 2);
    const reloaded = await p.run<{ collapsed: boolean; lines: string[] }>(FIXTURE, 'overlay', '#fluid');
    expect(reloaded.collapsed).toBe(false);
    expect(reloaded.lines.some((l) => l.includes('steps/frame'))).toBe(true);
    await p.page.evaluate(() => localStorage.removeItem('sph-fluid:stats-collapsed'));
  });

  it('a scene change says the particle count changed, and no line of the old scene stays in the overlay', async () => {
    const p = page();
    const before = await p.run<string[]>(FIXTURE, 'overlayUntil', '#fluid', 'front Z', 200);
    expect(before.some((l) => l.startsWith('front Z'))).toBe(true);
    const r = await p.run<{ lines: string[]; messages: string[]; particles: number }>(FIXTURE, 'linesAfterSceneChange', '#fluid', 'hydrostatic', 12);
    expect(r.particles).toBe(8192);
    expect(r.messages.join('\n')).toMatch(/Hydrostatic tank starts with its own particle count: 8,192 \(was 2,048\)/);
    expect(r.lines.filter((l) => /front Z|Martin/.test(l))).toEqual([]);
  });
});

describe('first use: real-time stepping', () => {
  const page = usePage('/index.html?scene=dam-break&gravity=0&particles=2048&controls=0&stats=0');

  it('a mouse drag moves the fluid measurably in the drag direction', async () => {
    const r = await dragEffect(page(), 24);
    console.log(`drag, real time: Δx = ${(r.dx * 1000).toFixed(3)} mm (still ${JSON.stringify(r.still)}, dragged ${JSON.stringify(r.dragged)})`);
    expect(r.dx).toBeGreaterThan(MIN_SHIFT);
  });
});

describe('first use: <sph-fluid> in a page', () => {
  const page = usePage('/tests/browser/pages/blank.html');

  it('shows "compiling shaders…" until it runs, and no control panel unless asked for', async () => {
    const p = page();
    await p.page.setViewport(VIEWPORT);
    await p.page.evaluate(`import('/src/app/element.ts').then((m) => m.defineSphFluid())`);
    const plain = await p.run<{ cardAtStart: string | null; cardWhenReady: string | null; panelShown: boolean }>(FIXTURE, 'addElement', 'plain', { scene: 'dam-break', particles: '1024', stats: '0' });
    expect(plain.cardAtStart).toMatch(/compiling shaders/);
    expect(plain.cardWhenReady).toBeNull();
    expect(plain.panelShown).toBe(false);
    await p.run(FIXTURE, 'removeElement', '#plain');
    const withControls = await p.run<{ panelShown: boolean }>(FIXTURE, 'addElement', 'controlled', { scene: 'dam-break', particles: '1024', stats: '0', controls: '' });
    expect(withControls.panelShown).toBe(true);
    await p.run(FIXTURE, 'removeElement', '#controlled');
  });

  it('the wheel scrolls the page past it (with a hint) and zooms only with Ctrl or after a click', async () => {
    const p = page();
    await p.run(FIXTURE, 'addElement', 'wheel', { scene: 'dam-break', particles: '1024', stats: '0', paused: '1' }, { scrollable: true });
    const centre = await p.run<{ x: number; y: number }>(FIXTURE, 'canvasCentre', '#wheel');
    const state = () => p.run<{ distance: number; scrollY: number; hint: string | null }>(FIXTURE, 'wheelState', '#wheel');
    const start = await state();
    await p.page.mouse.move(centre.x, centre.y);
    await p.page.mouse.wheel({ deltaY: 120 });
    await p.page.waitForFunction((y) => window.scrollY > y, {}, start.scrollY);
    const scrolled = await state();
    expect(scrolled.distance).toBe(start.distance);
    expect(scrolled.hint).toMatch(/scroll to zoom/);
    await p.page.evaluate(() => window.scrollTo(0, 0));
    await p.page.keyboard.down('Control');
    await p.page.mouse.wheel({ deltaY: 120 });
    await p.page.keyboard.up('Control');
    const zoomed = await state();
    expect(zoomed.distance).toBeGreaterThan(start.distance);
    expect(zoomed.scrollY).toBe(0);
    await p.page.mouse.click(centre.x, centre.y, { button: 'right' }); // a click that does not push
    await p.page.mouse.wheel({ deltaY: -240 });
    const clicked = await state();
    expect(clicked.distance).toBeLessThan(zoomed.distance);
    expect(clicked.scrollY).toBe(0);
    await p.run(FIXTURE, 'removeElement', '#wheel');
  });

  it('on a slow device it offers a smaller particle count, from the measured step time, in one click, never under 4,096', async () => {
    const p = page();
    await p.run(FIXTURE, 'addElement', 'slow', { scene: 'dam-break', particles: '16384' });
    // 17,576 particles at 500 ms per step: 17,576 · 33.3/500 = 1,172 would fit the budget, a scene of
    // nothing worth seeing: the offer is the fewest it makes, 4,096.
    const r = await p.run<{ message: string | null; action: string | null; particlesBefore: number; particlesAfter: number }>(FIXTURE, 'slowStepsOffer', '#slow', 500);
    expect(r.message).toMatch(/500 ms per step at 17,576 particles.*4,096, the fewest offered/);
    expect(r.action).toBe('use 4,096');
    expect(r.particlesAfter).toBeLessThan(r.particlesBefore);
    expect(r.particlesAfter).toBeGreaterThan(3500);
    expect(r.particlesAfter).toBeLessThanOrEqual(4600);
    await p.run(FIXTURE, 'removeElement', '#slow');
  });

  // embed.html is this element filling the frame; an element of the README iframe's size (640 × 360)
  // in this page shares the compiled pipelines, where an iframe would compile them all again.
  it('at the README iframe example size (640 × 360) the overlay covers little of it', async () => {
    const p = page();
    await p.page.evaluate(() => localStorage.removeItem('sph-fluid:stats-collapsed'));
    const r = await p.run<{ overlayFraction: number; collapsed: boolean; summary: string }>(FIXTURE, 'addSized', 'sized', { scene: 'dam-break', particles: '1024', k: '400' }, 640, 360);
    console.log(`overlay at 640×360: ${(100 * r.overlayFraction).toFixed(1)} % (${r.summary})`);
    expect(r.collapsed).toBe(true);
    // One line of 11 px type: under 5 % of the frame (the expanded overlay took ~40 %).
    expect(r.overlayFraction).toBeLessThan(0.05);
  });

  it('npm run shot -- --export writes the last step\'s particles', async () => {
    const r = await page().run<{ particles: number; exported: number; finite: boolean }>(FIXTURE, 'shotExport');
    expect(r.exported).toBe(r.particles);
    expect(r.finite).toBe(true);
  });

  it('npm run shot -- --time runs to the simulated time, not a step count', async () => {
    const r = await page().run<{ simTime: number; steps: number; maxDt: number }>(FIXTURE, 'shotToTime', 0.03);
    console.log(`shot --time 0.03: t = ${r.simTime} s after ${r.steps} steps`);
    // It ends at or past the time, by less than one step (no step is longer than the largest dt);
    // the clock is float32 (7 digits).
    expect(r.simTime).toBeGreaterThanOrEqual(0.03 - 1e-7);
    expect(r.simTime - 0.03).toBeLessThan(r.maxDt);
    expect(r.steps).toBeGreaterThanOrEqual(Math.floor(0.03 / r.maxDt));
  });
});
