import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';
import type { BodyReferenceErrors, FloatingBox, HeldBoxForce, InsideCount, MomentumRun } from './fixtures/bodies.ts';
import { MARTIN_MOYCE_A as a } from '../../src/validation/martin-moyce.ts';
import type { SceneDescriptor } from '../../src/scenes/types.ts';

const FIXTURE = '/tests/browser/fixtures/bodies.ts';
const SOLVERS = ['wcsph', 'dfsph', 'pbf'] as const;

/** A still tank with a floating box (500 kg/m³, tilted) under the surface. */
const heldUnder: SceneDescriptor = {
  id: 'hydrostatic', title: 'box under water', description: '', interaction: false, camera: { yaw: 0, pitch: 0 }, defaults: {},
  domain: { min: [0, 0, 0], max: [2 * a, 1.5 * a, a] },
  fluid: [{ kind: 'box', min: [0, 0, 0], max: [2 * a, 1.2 * a, a] }],
  bodies: [{ label: 'box', shape: { kind: 'box', halfExtents: [0.3 * a, 0.2 * a, 0.25 * a] }, position: [a, 0.6 * a, 0.5 * a], orientation: [0, 0, 0.1305, 0.9914], density: 500 }],
};

/**
 * The bodies (src/physics/bodies.ts, src/sim/boundaries/bodies.ts): GPU against the float64 twin,
 * and the physics of docs/bodies.md for the default solver (npm run bench:bodies measures all three).
 */
describe('bodies in the water', () => {
  const page = usePage();

  // Float32 against float64 from the same particles (read back after 40 steps, the water and the
  // box moving): a density is a sum of ~30 fluid and ~40 boundary terms of O(ρ0/30) each, 1e-6
  // relative in float32: 1e-4 allowed. The force on the box is a sum of ~400 boundary particles'
  // forces of ~40 terms each that cancel to a fraction of their magnitudes (pressure on all
  // sides): its error is measured against Σ|f_b|, 1e-4 allowed (float32's 6e-8 per term; the
  // pressures k(ρ − ρ0) lose a further 1e-3 relative to the density's 1e-6 near ρ0). The velocity
  // after the step is v + dt (F/M + g): 1e-3 allowed.
  for (const solver of SOLVERS)
    it(`the density with the bodies' term${solver === 'wcsph' ? ', the force on a body and its step' : ''} match the float64 twin (${solver})`, async () => {
      const e = await page().run<BodyReferenceErrors>(FIXTURE, 'bodyReferenceErrors', { solver, descriptor: heldUnder, warmSteps: 40 });
      console.log(`bodies vs float64 (${solver}):`, JSON.stringify(e));
      expect(e.boundaryDensityMax).toBeGreaterThan(0.1);
      expect(e.densityMaxRel).toBeLessThan(1e-4);
      if (solver === 'wcsph') {
        expect(Math.abs(e.force[1])).toBeGreaterThan(0.01);
        expect(e.forceRel).toBeLessThan(1e-4);
        expect(e.velocityRel).toBeLessThan(1e-3);
      }
    });

  it('the stability guard\'s checkpoint holds the bodies: a restore puts them back with the fluid', async () => {
    const r = await page().run<{ taken: number[][]; movedOn: number[][]; restored: number[][]; restoredTable: number[][]; steps: [number, number] }>(FIXTURE, 'checkpointWithBodies');
    expect(r.taken).toHaveLength(3);
    // The bodies fall between the checkpoint and the restore: the test is not vacuous.
    expect(Math.abs(r.movedOn[0][1] - r.taken[0][1])).toBeGreaterThan(1e-4);
    // Copies of the same bytes: equal exactly, in the states the bodies' pass writes and in the table the fluid reads.
    expect(r.restored).toEqual(r.taken);
    expect(r.restoredTable).toEqual(r.taken);
    expect(r.steps[1]).toBe(r.steps[0]);
  });

  it('the pointer grabs a body with a spring: its nearest face comes to the cursor and rests there; bodies out of reach stay', async () => {
    const r = await page().run<{ gaps: number[]; rise: number; speed: number; othersMoved: number; maxSpeed: number }>(FIXTURE, 'grabbedBody', 0.02, 0.6);
    console.log(`grab: gap to the cursor ${r.gaps.map((g) => (1000 * g).toFixed(2)).join(', ')} mm; rose ${(1000 * r.rise).toFixed(1)} mm, max speed ${r.maxSpeed.toFixed(3)} m/s, others moved ${r.othersMoved.toExponential(1)} m`);
    // 3 Hz, critically damped: from 20 mm the gap is e^(−ωt)(1 + ωt) of it, under 0.1 mm after 0.6 s.
    expect(r.rise).toBeGreaterThan(0.019);
    expect(Math.abs(r.gaps.at(-1)!)).toBeLessThan(5e-4);
    expect(r.speed).toBeLessThan(0.01);
    // No overshoot beyond the rounding of a critically damped spring's explicit steps.
    expect(Math.min(...r.gaps)).toBeGreaterThan(-5e-4);
    // A critically damped spring's peak speed from rest, ω · 20 mm / e = 0.139 m/s (the 5 g cap, 49 m/s², is above its 7.1 m/s² here).
    expect(r.maxSpeed).toBeGreaterThan(0.12);
    expect(r.maxSpeed).toBeLessThan(0.16);
    expect(r.othersMoved).toBeLessThan(1e-6);
  });

  // Archimedes: the submerged fraction of a floating box within 5 % of ρ_b/ρ0.
  it('a box of 500 kg/m³ floats half submerged (DFSPH)', async () => {
    const r = await page().run<FloatingBox>(FIXTURE, 'floatingBox', { solver: 'dfsph', density: 500 });
    console.log('floating box (dfsph):', JSON.stringify(r));
    expect(Math.abs(r.submergedFraction - r.expected) / r.expected).toBeLessThan(0.05);
    expect(r.tilt).toBeLessThan(0.1);
  });

  // The fixed box standing on the floor in still water: the fluid presses its top face down with
  // ρ0 g (H − top) A and nothing else (its sides' forces cancel), within 5 %.
  it('the obstacle at rest feels the hydrostatic force on its wetted faces (DFSPH)', async () => {
    const r = await page().run<HeldBoxForce>(FIXTURE, 'heldBoxForce', { solver: 'dfsph', where: 'floor' });
    console.log('obstacle at rest:', JSON.stringify(r));
    expect(Math.abs(r.force[1] - r.expected[1]) / Math.abs(r.expected[1])).toBeLessThan(0.05);
    expect(Math.hypot(r.force[0], r.force[2])).toBeLessThan(0.05 * Math.abs(r.expected[1]));
  });

  // Zero gravity, a ball of water striking a free box: fluid plus body keep their momentum within
  // 1 % (the box takes ~10 % of it).
  it('fluid and body conserve linear momentum (DFSPH)', async () => {
    const r = await page().run<MomentumRun>(FIXTURE, 'momentumZeroGravity', { solver: 'dfsph' });
    console.log('momentum:', JSON.stringify(r));
    expect(r.bodyShare).toBeGreaterThan(0.05);
    expect(r.maxChange).toBeLessThan(0.01);
  });

  // The dam break striking the obstacle: the fluid centres a step leaves inside the box are put back
  // on its surface (counted; docs/bodies.md has the counts over the stiff matrix), so none is left
  // inside, and the run stays finite.
  it('no fluid is left inside the obstacle (DFSPH, the obstacle scene)', async () => {
    const r = await page().run<InsideCount>(FIXTURE, 'insideCount', { solver: 'dfsph', case: 'defaults', values: { particles: 4096 }, steps: 120 });
    console.log('obstacle:', JSON.stringify(r));
    expect(r.nonFinite).toBe(0);
    expect(r.time).toBeGreaterThan(0.25);
    expect(r.insideAtEnd).toBe(0);
  });
});

describe('the obstacle scene\'s overlay', () => {
  const page = usePage('/index.html?scene=obstacle&particles=2048&stats=1');

  // The rows' form: at the page's speed the front has not reached the box yet, so the figures are 0.
  it('shows the force and the torque of the water on the box, with the load\'s history', async () => {
    const p = page();
    await p.run('/tests/browser/fixtures/demo.ts', 'ready', '#fluid', 1);
    const lines = await p.run<string[]>('/tests/browser/fixtures/first-use.ts', 'overlayUntil', '#fluid', 'box: force of the water', 60);
    const row = lines.find((l) => l.startsWith('box: force of the water')) ?? '';
    console.log(`obstacle overlay: ${row}`);
    expect(row).toMatch(/^box: force of the water \(-?[\d.]+, -?[\d.]+, -?[\d.]+\) N, torque \(-?[\d.]+, -?[\d.]+, -?[\d.]+\) N·m [▁▂▃▄▅▆▇█]+ peak [\d.]+ N$/);
  });
});
