import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';
import type { PassByPass } from './fixtures/pipeline.ts';
import { decodePng, type Image } from './harness/png.ts';

const FIXTURE = '/tests/browser/fixtures/pipeline.ts';
type View = { text: string; colorMode: string; view: string; passesDone: number; steps: number; running: boolean };

describe('stepping through the pipeline pass by pass', () => {
  const page = usePage();

  // The same kernels on the same inputs in the same order, only submitted one pass at a time: the
  // states must be identical bit for bit (no tolerance: the counting sort's atomic scatter is
  // stabilised, and no pass reads what a later one writes).
  for (const [name, options, passes] of [
    ['counting sort, WCSPH', {}, ['grid-insert', 'prefix-sum', 'counting-scatter', 'reorder', 'density', 'forces', 'timestep']],
    ['bitonic sort, WCSPH (the slides\' pipeline)', { sort: 'bitonic' }, ['bitonic-sort', 'grid-index', 'reorder', 'density', 'forces', 'timestep']],
    ['counting sort, DFSPH', { solver: 'dfsph' }, ['grid-insert', 'prefix-sum', 'counting-scatter', 'reorder', 'density', 'dfsph factor', 'divergence solve', 'non-pressure forces', 'density solve', 'dfsph integrate', 'timestep']],
  ] as const)
    it(`${name}: two steps pass by pass end in the state of two whole steps`, async () => {
      const r = await page().run<PassByPass>(FIXTURE, 'passByPassAgainstWhole', { ...options, steps: 2 });
      console.log(`${name}:`, JSON.stringify(r));
      expect(r.labels).toEqual(passes);
      expect(r.stepsByPass).toBe(2);
      expect(r.stepsWhole).toBe(2);
      expect(r.compared).toBe(4096 * 10); // xyzw position and velocity, id, density
      expect(r.differing).toBe(0);
      expect(r.clock.byPass).toEqual(r.clock.whole);
    });
});

describe('the pipeline mode on the demo page', () => {
  // The slides' solver, whose stages the expected list names (the dam break's default is DFSPH).
  const page = usePage('/index.html?solver=wcsph&particles=2048&pipeline=1&stats=0&controls=0');
  const DEMO = '/tests/browser/fixtures/demo.ts';
  const view = () => page().run<View>(FIXTURE, 'pipelineView', '#fluid');
  // The canvas alone: the panel and legend over it (hidden for the shot) change with each pass too.
  const shot = async () => {
    await page().page.evaluate(() => {
      const root = document.getElementById('fluid')!.shadowRoot!;
      if (!root.getElementById('no-overlays')) root.append(Object.assign(document.createElement('style'), { id: 'no-overlays', textContent: '.sph-pipeline, .sph-legend { visibility: hidden; }' }));
    });
    return decodePng(await (await page().page.$('#fluid'))!.screenshot());
  };
  /** Pixels whose colour differs by more than 30 (summed over r, g, b) between two shots. */
  const changed = (a: Image, b: Image) => {
    let n = 0;
    for (let i = 0; i < a.data.length; i += 4) if (Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]) > 30) n++;
    return n;
  };

  it('→ runs one pass at a time: the panel names it, the particles show what it wrote, and after the time step the step is complete', async () => {
    const p = page();
    await p.run(DEMO, 'ready', '#fluid');
    const start = await view();
    expect(start.running).toBe(false);
    expect(start.text).toContain('press → to run');
    const final = await shot();
    await p.page.focus('#fluid');
    const expected: [string, string][] = [
      ['1.0 Grid insert', 'voxel'],
      ['1.1 Grid sort (counting)', 'voxel'],
      ['1.1 Grid sort (counting)', 'voxel'],
      ['Reorder', 'sorted'],
      ['2.0 Density', 'density'],
      ['3.0 Force update', 'acceleration'],
      ['Time step', 'uniform'],
    ];
    const images: Image[] = [];
    for (const [k, [stage, color]] of expected.entries()) {
      await p.page.keyboard.press('ArrowRight');
      // Until the pass has run and its colour's pipeline is built (the first time: seconds).
      let v = await view();
      const sphereView = color === 'uniform' ? 'final' : 'spheres';
      for (let tries = 0; !(v.text.includes(stage) && v.colorMode === color && v.view === sphereView && v.passesDone === (k + 1) % expected.length); tries++) {
        if (tries > 200) throw new Error(`pass ${k + 1} did not show: ${JSON.stringify(v)}`);
        await new Promise((r) => setTimeout(r, 200));
        v = await view();
      }
      await p.run(DEMO, 'frames', '#fluid', 2);
      const image = await shot();
      images.push(image);
      const differs = changed(final, image);
      console.log(`pass ${k + 1}: ${stage}, colour ${color}, ${differs} pixels differ from the final view`);
      // Mid-step the particles as spheres in the pass's colour (no environment: every pixel
      // changes); back in the final view and uniform colour, one step has moved the particles by
      // a fraction of a pixel.
      if (color !== 'uniform') expect(differs).toBeGreaterThan(3000);
      else expect(differs).toBeLessThan(500);
    }
    // The views differ from one another on the fluid: voxel (pass 1), sorted (4), density (5).
    console.log(`voxel vs sorted: ${changed(images[0], images[3])} pixels, sorted vs density: ${changed(images[3], images[4])}`);
    expect(changed(images[0], images[3])).toBeGreaterThan(3000);
    expect(changed(images[3], images[4])).toBeGreaterThan(3000);
    const end = await view();
    expect(end.steps).toBe(start.steps + 1);
    expect(end.passesDone).toBe(0);
    expect(p.errors).toEqual([]);
  });
});

describe('the course page built from the pipeline mode and the inspector', () => {
  const page = usePage('/course-pipeline.html');
  const DEMO = '/tests/browser/fixtures/demo.ts';

  it('runs the slides\' pipeline pass by pass in one element and inspects a particle in the other, on one device', async () => {
    const p = page();
    await p.page.setViewport({ width: 860, height: 1400 });
    for (const id of ['#passes', '#particle']) await p.run(DEMO, 'ready', id, 1);
    await p.run(DEMO, 'pause', '#particle');
    const passes = await p.run<View>(FIXTURE, 'pipelineView', '#passes');
    expect(passes.running).toBe(false);
    expect(passes.text).toContain('press → to run');
    expect(passes.text).toContain('bitonic-sort');
    expect(passes.text).toContain('grid-index');
    const particle = await p.page.evaluate(async () => {
      const el = document.getElementById('particle') as unknown as { inspectorText: string };
      for (let k = 0; k < 600 && !/density/.test(el.inspectorText); k++) await new Promise((r) => setTimeout(r, 100));
      return el.inspectorText;
    });
    expect(particle).toContain('particle 1100');
    expect(particle).toMatch(/density [\d.]+ kg\/m³/);
    expect(await p.run<boolean>(DEMO, 'sharesDevice', '#passes', '#particle')).toBe(true);
    expect(p.errors).toEqual([]);
  });
});
