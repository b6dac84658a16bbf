import { describe, expect, it } from 'vitest';
import { usePage, type TestPage } from './harness/page.ts';
import { decodePng } from './harness/png.ts';

const FIXTURE = '/tests/browser/fixtures/demo.ts';

/** Pixels of an element's screenshot that are water-blue (blue clearly above red and green). */
async function bluePixels(page: TestPage, selector: string): Promise<number> {
  const handle = await page.page.$(selector);
  const shot = decodePng(await handle!.screenshot());
  let blue = 0;
  for (let i = 0; i < shot.data.length; i += 4) if (shot.data[i + 2] > shot.data[i] + 40 && shot.data[i + 2] > shot.data[i + 1] + 10) blue++;
  return blue;
}

describe('demo page', () => {
  const page = usePage('/index.html?particles=2048&substeps=4');

  it('starts, and a change of gravity to 0 through the panel keeps the centre of mass in place', async () => {
    const p = page();
    const started = await p.run<{ particles: number }>(FIXTURE, 'ready', '#fluid');
    expect(started.particles).toBeGreaterThan(1500);
    // Type 0 into the gravity field of the panel (inside the element's shadow root), then Enter.
    const input = await p.page.$('#fluid >>> [data-param="gravity"] input');
    expect(input).not.toBeNull();
    await input!.click({ count: 3 });
    await input!.type('0');
    await input!.press('Enter');
    await p.page.waitForFunction(() => (document.getElementById('fluid') as unknown as { params?: { gravity: number } }).params?.gravity === 0);
    // Reset to rest, so only gravity could move the fluid.
    await p.page.keyboard.press('r');
    await p.run(FIXTURE, 'frames', '#fluid', 2);
    const before = await p.run<number[]>(FIXTURE, 'centreOfMass', '#fluid');
    await p.run(FIXTURE, 'frames', '#fluid', 20);
    const after = await p.run<number[]>(FIXTURE, 'centreOfMass', '#fluid');
    const moved = Math.hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
    // With g = 9.81 the centre of mass would fall g t²/2 ≈ 0.3 mm in these 80 steps of 0.1 ms
    // (15× the bound); with g = 0 only the initial jitter's pressure noise moves it, symmetrically.
    expect(moved).toBeLessThan(2e-5);
    expect(await p.run<number>(FIXTURE, 'steps', '#fluid')).toBeGreaterThan(40);
  });

  it('pause and step advance exactly one step', async () => {
    const p = page();
    await p.page.focus('#fluid');
    await p.page.keyboard.press('Space'); // pause
    await p.run(FIXTURE, 'frames', '#fluid', 2);
    const before = await p.run<number>(FIXTURE, 'steps', '#fluid');
    await p.run(FIXTURE, 'frames', '#fluid', 3);
    expect(await p.run<number>(FIXTURE, 'steps', '#fluid')).toBe(before);
    await p.page.keyboard.press('ArrowRight');
    await p.run(FIXTURE, 'frames', '#fluid', 3);
    expect(await p.run<number>(FIXTURE, 'steps', '#fluid')).toBe(before + 1);
  });

  it('rebuilding the particle buffers 20 times does not grow GPU memory', async () => {
    const { live, bytes } = await page().run<{ live: number[]; bytes: number[] }>(FIXTURE, 'rebuilds', '#fluid');
    expect(new Set(live).size).toBe(1);
    expect(new Set(bytes).size).toBe(1);
  });

  it('a value out of range through the API is rejected with its range, the old value kept', async () => {
    const errors = await page().run<string[]>(FIXTURE, 'setParams', '#fluid', { k: 1e9, viscosity: 0.3 });
    page().errors.splice(0); // the warning is also written to the console, by design
    expect(errors).toHaveLength(1);
    expect(errors[0]).toMatch(/k=1000000000 is out of range; stiffness k \(k\) accepts 0.01 … 1000000 m²\/s²/);
    const messages = await page().run<string[]>(FIXTURE, 'messages', '#fluid');
    expect(messages.some((m) => m.includes('k=1000000000'))).toBe(true);
  });
});

describe('demo page with a bad URL parameter', () => {
  const page = usePage('/index.html?particles=2048&k=abc&substeps=2');

  it('shows a message naming the parameter and its range, and still runs', async () => {
    const p = page();
    const started = await p.run<{ messages: string[] }>(FIXTURE, 'ready', '#fluid');
    expect(started.messages.join('\n')).toMatch(/k=abc is not a number; stiffness k \(k\) accepts 0.01 … 1000000 m²\/s²/);
    p.errors.splice(0); // console.warn of the same message is not an error, but clear any echo
    const before = await p.run<number>(FIXTURE, 'steps', '#fluid');
    await p.run(FIXTURE, 'frames', '#fluid', 3);
    expect(await p.run<number>(FIXTURE, 'steps', '#fluid')).toBeGreaterThan(before);
  });
});

describe('course page with two <sph-fluid> elements and an iframe', () => {
  const page = usePage('/course-example.html');

  it('both elements render, on one shared GPU device', async () => {
    const p = page();
    await p.page.setViewport({ width: 640, height: 1300 });
    for (const id of ['#soft', '#stiff']) {
      await p.run(FIXTURE, 'ready', id, 1);
      await p.run(FIXTURE, 'pause', id);
    }
    expect(await p.run<number>(FIXTURE, 'steps', '#soft')).toBeGreaterThan(0);
    await p.run(FIXTURE, 'frames', '#soft', 2);
    expect(await p.run<boolean>(FIXTURE, 'sharesDevice', '#soft', '#stiff')).toBe(true);
    expect(await bluePixels(p, '#soft')).toBeGreaterThan(500);
    expect(await bluePixels(p, '#stiff')).toBeGreaterThan(500);
  });

  it('the iframe (embed.html) renders', async () => {
    const p = page();
    const frame = await (await p.page.$('#frame'))!.contentFrame();
    await frame!.waitForFunction(() => (document.getElementById('fluid') as unknown as { fluid?: unknown })?.fluid !== undefined, { timeout: 60_000 });
    await new Promise((r) => setTimeout(r, 1500));
    expect(await bluePixels(p, '#frame')).toBeGreaterThan(500);
  });
});

describe('programmatic API', () => {
  const page = usePage('/tests/browser/pages/blank.html');

  it('createFluid runs and destroy() frees every buffer', async () => {
    const r = await page().run<{ running: number; afterDestroy: number; startErrors: string[] }>(FIXTURE, 'apiLifecycle');
    expect(r.startErrors).toEqual([]);
    expect(r.running).toBeGreaterThan(10);
    expect(r.afterDestroy).toBe(0);
  });
});

describe('errors the user can act on', () => {
  const noGpu = usePage('/tests/browser/pages/blank.html');

  it('device lost: a message and a working Restart button', async () => {
    const p = noGpu();
    await p.goto('/index.html?particles=1024&substeps=2');
    await p.run(FIXTURE, 'ready', '#fluid');
    await p.run(FIXTURE, 'loseDevice', '#fluid');
    await p.page.waitForFunction(() => (document.getElementById('fluid') as unknown as { messageTexts: string[] }).messageTexts.some((m) => m.includes('lost')));
    expect(p.errors.splice(0).some((e) => e.includes('GPU device was lost'))).toBe(true);
    expect(await p.run<string | null>(FIXTURE, 'clickMessageAction', '#fluid')).toBe('Restart');
    const restarted = await p.run<{ particles: number }>(FIXTURE, 'ready', '#fluid');
    expect(restarted.particles).toBeGreaterThan(500);
    const before = await p.run<number>(FIXTURE, 'steps', '#fluid');
    await p.run(FIXTURE, 'frames', '#fluid', 3);
    expect(await p.run<number>(FIXTURE, 'steps', '#fluid')).toBeGreaterThan(before);
  });

  it('no WebGPU: the page says so and how to get it', async () => {
    const p = noGpu();
    await p.page.evaluateOnNewDocument(() => {
      Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined, configurable: true });
    });
    await p.goto('/index.html');
    const r = await p.run<{ messages: string[] }>(FIXTURE, 'ready', '#fluid', 0);
    expect(r.messages.join('\n')).toMatch(/does not expose WebGPU.*Chrome or Edge 113/);
    expect(p.errors.splice(0).some((e) => e.includes('does not expose WebGPU'))).toBe(true);
  });
});
