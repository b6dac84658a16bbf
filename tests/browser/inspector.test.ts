import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';
import type { InspectedParticle } from './fixtures/inspector.ts';
import { PAIR_TERMS } from '../../src/physics/pair-terms/index.ts';

/** Pressure and every pair term: what the reference computes term by term. */
const COMPARED_TERMS = ['pressure', ...PAIR_TERMS.map((t) => t.id)] as const;
import type { Inspection } from '../../src/sim/simulation.ts';
import { decodePng, type Image } from './harness/png.ts';

const FIXTURE = '/tests/browser/fixtures/inspector.ts';

describe('particle inspector', () => {
  const page = usePage();

  // Tolerances are those of the GPU step against the reference (tests/browser/gpu-step.test.ts),
  // since the inspector evaluates the force pass's own formulas on the step's own inputs: density
  // 1e-4 and each term's acceleration 1e-3 relative (floored at 0.01 |g|, where a term nearly
  // vanishes and its relative error says nothing). The neighbour sets must be equal, except for
  // pairs within 1e-5 h of r = h, which float32 and float64 may put on either side. Particles the
  // walls put back at s/2 are not sampled (see sampleIds in the fixture).
  it('shows the float64 reference\'s neighbours, density, pressure and accelerations of the step, following the particle through the sort', async () => {
    const results = await page().run<InspectedParticle[]>(FIXTURE, 'inspectorAgainstReference', 12);
    for (const r of results) console.log('inspected:', JSON.stringify({ ...r, passes: undefined }));
    const passes = results[0].passes!;
    expect(passes.without).not.toContain('inspect');
    expect(passes.with).toEqual([...passes.without.slice(0, -1), 'inspect', 'timestep']);
    for (const r of results) {
      expect(r.found, `particle ${r.id}`).toBe(true);
      expect(r.slotHoldsId, `particle ${r.id}: its slot`).toBe(true);
      expect(r.voxelMatches, `particle ${r.id}: its voxel`).toBe(true);
      expect(r.neighbourCount).toBeGreaterThan(5);
      for (const off of r.borderline) expect(off).toBeLessThan(1e-5);
      expect(r.densityRel).toBeLessThan(1e-4);
      expect(r.pressureRel).toBeLessThan(1e-3);
      for (const term of COMPARED_TERMS) expect(r.accelerationRel[term], `particle ${r.id}: ${term}`).toBeLessThan(1e-3);
    }
    // The sort moved them: their slots are not their fill order.
    expect(results.filter((r) => r.slot !== r.id).length).toBeGreaterThanOrEqual(3);
    // Some lie within h of a wall (the ghost terms act), some are under pressure.
    expect(results.filter((r) => r.wallDistance < 0.00714).length).toBeGreaterThanOrEqual(2);
    expect(results.filter((r) => r.pressure > 0).length).toBeGreaterThanOrEqual(2);
    // The terms are not trivially zero: each is active on most of these particles.
    for (const term of COMPARED_TERMS) expect(results.filter((r) => r.accelerationScale[term] > 0.01).length).toBeGreaterThanOrEqual(3);
  });
});

describe('particle inspector with DFSPH and PBF', () => {
  const page = usePage();

  // DFSPH's and PBF's pressure is not a pair sum of the state but the solver's velocity
  // corrections: the inspector reports (v_end − v_start)/dt − the non-pressure terms (PBF: its
  // start velocity is the prediction, which holds them already). One particle's fluctuates from
  // step to step (each particle's correction is its own Jacobi solution); over the interior of
  // the column, which the floor holds up against gravity, it points up on average.
  for (const solver of ['dfsph', 'pbf'] as const)
    it(`${solver}: reports the non-pressure terms and the solver's pressure acceleration`, async () => {
      // Interior particles of the 16 × 32 × 8 block (id = x + 16 (y + 32 z)): x 4–11, y 2–12, z 2–5.
      const ids = [];
      for (const z of [2, 5]) for (const y of [2, 6, 12]) for (const x of [4, 11]) ids.push(x + 16 * (y + 32 * z));
      const all = await page().run<(Inspection | null)[]>(FIXTURE, 'solverInspections', solver, ids, 20);
      const found = all.filter((i): i is Inspection => i !== null);
      expect(found.length).toBe(ids.length);
      for (const i of found) {
        expect(i.solver).toBe(solver);
        expect(i.pressure).toBeNull();
        expect(i.neighbourCount).toBeGreaterThan(10);
        expect(Object.values(i.accelerations).flat().every(Number.isFinite)).toBe(true);
      }
      const upward = found.reduce((s, i) => s + i.accelerations.pressure[1], 0) / found.length;
      console.log(`${solver}: mean vertical pressure acceleration of ${found.length} interior particles ${upward.toFixed(2)} m/s² (each: ${found.map((i) => i.accelerations.pressure[1].toFixed(1)).join(', ')})`);
      expect(upward).toBeGreaterThan(0.2 * 9.81);
    });
});

describe('particle inspector on the demo page', () => {
  const page = usePage('/index.html?particles=2048&substeps=4&realtime=0&paused=1&stats=0&controls=0');
  const DEMO = '/tests/browser/fixtures/demo.ts';
  const view = () => page().run<{ inspect: number; text: string; simPasses: string[]; renderPasses: string[]; messages: string[] }>(FIXTURE, 'inspectorView', '#fluid');
  const shot = async () => decodePng(await (await page().page.$('#fluid'))!.screenshot());
  /** Pixels of the inspected particle's red marker. */
  const markerPixels = (image: Image) => {
    let n = 0;
    for (let i = 0; i < image.data.length; i += 4) if (image.data[i] > 200 && image.data[i + 1] < 90 && image.data[i + 2] < 80) n++;
    return n;
  };

  it('Alt+click picks the particle under the cursor: the panel shows its values after a step, the overlay marks it; −1 leaves out both passes', async () => {
    const p = page();
    await p.run(DEMO, 'ready', '#fluid');
    expect((await view()).simPasses).not.toContain('inspect');
    expect((await view()).renderPasses).not.toContain('inspector');
    const before = await shot();
    expect(markerPixels(before)).toBe(0);
    // The particle nearest the eye: no other hides it.
    const target = await p.run<{ id: number; x: number; y: number }>(FIXTURE, 'nearestParticleOnScreen', '#fluid');
    await p.page.keyboard.down('Alt');
    await p.page.mouse.click(target.x, target.y);
    await p.page.keyboard.up('Alt');
    // Until the inspect pass and the overlay are compiled (the first time: seconds on SwiftShader).
    for (let tries = 0; ; tries++) {
      const v = await view();
      if (v.simPasses.includes('inspect') && v.renderPasses.includes('inspector')) break;
      if (tries > 120) throw new Error(`the inspector did not start: ${JSON.stringify(v)}`);
      await new Promise((r) => setTimeout(r, 250));
    }
    await p.page.focus('#fluid');
    await p.page.keyboard.press('ArrowRight');
    await p.run(DEMO, 'frames', '#fluid', 4);
    const picked = await view();
    console.log('inspector panel:', picked.text);
    expect(picked.inspect).toBe(target.id);
    expect(picked.text).toContain(`particle ${picked.inspect}`);
    expect(picked.text).toMatch(/density [\d.]+ kg\/m³/);
    expect(picked.text).toMatch(/neighbours \d+/);
    expect(picked.simPasses.at(-2)).toBe('inspect');
    expect(picked.renderPasses.at(-1)).toBe('inspector');
    const marked = await shot();
    console.log(`marker pixels: ${markerPixels(marked)}`);
    expect(markerPixels(marked)).toBeGreaterThan(10);

    await p.run(DEMO, 'setParams', '#fluid', { inspect: -1 });
    await p.run(DEMO, 'frames', '#fluid', 2);
    const cleared = await view();
    expect(cleared.text).toBe('');
    expect(cleared.simPasses).not.toContain('inspect');
    expect(cleared.renderPasses).not.toContain('inspector');
    expect(p.errors).toEqual([]);
  });

  it('an id past the particle count is refused with a message naming the ids there are', async () => {
    const p = page();
    await p.run(DEMO, 'ready', '#fluid');
    await p.run(DEMO, 'setParams', '#fluid', { inspect: 99_999 });
    const v = await view();
    expect(v.messages.some((m) => /inspect=99999: this scene has [\d,]+ particles \(ids 0 to [\d,]+\)/.test(m))).toBe(true);
    expect(v.simPasses).not.toContain('inspect');
  });
});
