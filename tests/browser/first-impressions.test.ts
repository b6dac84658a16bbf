import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';

const FIXTURE = '/tests/browser/fixtures/first-impressions.ts';

/** How long after loading the page is sampled, and the longest a script call may wait for an answer. */
const WATCH_MS = 20_000;
const ANSWER_WITHIN_MS = 1000;

describe('the default scene, as a first visit on SwiftShader', () => {
  const page = usePage();

  it(`answers a script call within ${ANSWER_WITHIN_MS} ms throughout the first ${WATCH_MS / 1000} s, and shows no CFL warning for the adaptive step`, async () => {
    const p = page();
    const started = Date.now();
    await p.goto('/index.html');
    const waits: number[] = [];
    const overlays = new Set<string>();
    while (Date.now() - started < WATCH_MS) {
      const asked = Date.now();
      const { overlay } = await p.run<{ overlay: string }>(FIXTURE, 'progress');
      waits.push(Date.now() - asked);
      const cfl = /CFL [^\n]*/.exec(overlay.replace(/(particles|fps|step |t = |dt = |max speed|density error)/g, '\n$1'));
      if (cfl) overlays.add(cfl[0]);
      await new Promise((r) => setTimeout(r, 100));
    }
    const end = await p.run<{ overlay: string; steps: number; particles: number }>(FIXTURE, 'progress');
    console.log(`first ${WATCH_MS / 1000} s: ${waits.length} script calls, longest wait ${Math.max(...waits)} ms, median ${waits.sort((a, b) => a - b)[waits.length >> 1]} ms; ${end.steps} steps of ${end.particles} particles; CFL rows seen: ${[...overlays].join(' | ')}`);
    // Not vacuous: the default scene ran and reported stats meanwhile, at its default count
    // (17,576 particles) or at the count fitted to this device once measured (below).
    expect([17_576, FITTED_FILL]).toContain(end.particles);
    expect(end.steps).toBeGreaterThan(0);
    expect(overlays.size).toBeGreaterThan(0);
    expect(Math.max(...waits)).toBeLessThan(ANSWER_WITHIN_MS);
    // The adaptive step sits at its own CFL bound: that is no reason to warn.
    for (const row of overlays) expect(row).not.toContain('⚠');
    // A wide window (800 px): the panel starts open.
    expect((await p.run<Layout>(FIXTURE, 'layout')).panelClosed).toBe(false);
  });
});

/** What the dam break's lattice fills for `particles=4096`, the ladder's floor. */
const FITTED_FILL = 4096;

describe('the default count fitted to the device', () => {
  const page = usePage();

  it('moves the default scene on SwiftShader to the ladder\'s floor (4,096) and says so; a count the user set stays', async () => {
    const p = page();
    // A small window: the fit measures the steps; the rendering at 800 × 600 would only slow the frames down.
    await p.page.setViewport({ width: 320, height: 240 });
    await p.goto('/index.html');
    const r = await p.run<{ message: string | null; particles: number; filled: number; steppedFrames: number; overlay: string }>(FIXTURE, 'fitted', 150_000);
    console.log(`fit: ${r.message} (after ${r.steppedFrames} frames with steps; ${r.filled} particles)`);
    // SwiftShader is too slow for 30 fps even at the floor: the message says so, not that 4,096 keep it.
    expect(r.message).toMatch(/^Particles: 4,096, the fewest offered: on this GPU they run at about [\d.]+ % of real time \(measured: the dam break's default of 16,384 would run at about [\d.]+ % of real time\)\. Set "particles" to choose\.$/);
    expect(r.particles).toBe(4096);
    expect(r.filled).toBe(FITTED_FILL);
    // The overlay says it too, beside the count.
    expect(r.overlay).toContain('4,096 particles (fitted to this GPU)');
    // Given in the URL, the count is the user's: nothing is fitted, however slow.
    await p.goto('/index.html?particles=8192');
    // More frames than the fit decides after (two skipped, three measured).
    const given = await p.run<{ message: string | null; particles: number; steppedFrames: number; overlay: string }>(FIXTURE, 'fitted', 120_000, 7);
    expect(given.steppedFrames).toBeGreaterThanOrEqual(7);
    expect(given.message).toBeNull();
    expect(given.particles).toBe(8192);
    expect(given.overlay).not.toContain('fitted');
  });
});

type Box = { left: number; top: number; right: number; bottom: number };
type Layout = { viewport: { width: number; height: number }; panelClosed: boolean; panelTitle: Box; overlay: Box; dtField: string };

describe('a phone-size viewport (390 × 844 CSS px, DPR 3)', () => {
  const page = usePage();

  it('starts with the panel collapsed and the stats overlay inside the viewport, clear of the panel; the panel prints dt = 1/30 s as 0.0333', async () => {
    const p = page();
    await p.page.setViewport({ width: 390, height: 844, deviceScaleFactor: 3, isMobile: true, hasTouch: true });
    // Few particles and half resolution: the layout is what is tested, and SwiftShader draws 1170 × 2532 pixels.
    await p.goto('/index.html?particles=1024&scale=0.5&dt=0.03333333333333333');
    const l = await p.run<Layout>(FIXTURE, 'layout');
    console.log(`390 × 844: overlay ${JSON.stringify(l.overlay)}, panel title ${JSON.stringify(l.panelTitle)}`);
    expect(l.viewport).toEqual({ width: 390, height: 844 });
    expect(l.panelClosed).toBe(true);
    // The overlay keeps the 8 px inset it has on the left on every side (its padding once pushed it to the edge).
    const inset = 8 - 0.5; // half a CSS pixel for sub-pixel layout
    expect(l.overlay.left).toBeGreaterThanOrEqual(inset);
    expect(l.overlay.right).toBeLessThanOrEqual(l.viewport.width - inset);
    expect(l.overlay.top).toBeGreaterThanOrEqual(0);
    expect(l.overlay.bottom).toBeLessThanOrEqual(l.viewport.height - inset);
    const overlapsTitle = l.overlay.left < l.panelTitle.right && l.panelTitle.left < l.overlay.right && l.overlay.top < l.panelTitle.bottom && l.panelTitle.top < l.overlay.bottom;
    expect(overlapsTitle).toBe(false);
    expect(l.dtField).toBe('0.0333');
  });
});
