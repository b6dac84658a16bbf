import { describe, expect, it } from 'vitest';
import { usePage, type TestPage } from './harness/page.ts';
import type { StabilityCase, StabilityReport } from './fixtures/stability.ts';
import { PBF_DEFAULTS, type PbfSettings } from '../../src/physics/pbf.ts';

const FIXTURE = '/tests/browser/fixtures/stability.ts';

/**
 * The stiff and extreme matrix with adaptive stepping (dt at most 1/30 s unless a case says
 * otherwise). Stable means: no NaN, every particle inside the box, and no energy created — the
 * kinetic energy never exceeds the potential energy released plus the compression energy the
 * start held, with a tolerance of 5 % of that budget (explicit integration is not exactly
 * conservative). Cases that settle are also checked to come back near rest density.
 */
const CASES: MatrixCase[] = [
  { name: 'Müller-soft k = 3 m²/s²', params: { stiffness: 3 }, simTime: 0.1, maxSteps: 400 },
  { name: 'k = 3000 m²/s² (1000× stiffer)', params: { stiffness: 3000 }, maxSteps: 400 },
  { name: 'no viscosity', params: { viscosity: 0 }, simTime: 0.08, maxSteps: 400 },
  { name: 'viscosity 100 Pa·s', params: { viscosity: 100 }, maxSteps: 300 },
  { name: 'no gravity', params: { gravity: [0, 0, 0] }, simTime: 0.05, maxSteps: 300 },
  { name: 'gravity 100 m/s²', params: { gravity: [0, -100, 0] }, simTime: 0.05, maxSteps: 400 },
  { name: 'dt at most 1e-4 s', params: { timeStep: 1e-4 }, simTime: 0.03, maxSteps: 400 },
  { name: 'packed at half the rest spacing', start: 'half-spacing', maxSteps: 400 },
  { name: 'all particles in one voxel', start: 'one-voxel', maxSteps: 300 },
  { name: 'fluid in a corner', start: 'corner', simTime: 0.05, maxSteps: 400 },
  {
    name: 'a pool over the whole floor, settling',
    start: 'pool',
    simTime: 0.15,
    maxSteps: 1200,
    // Hydrostatic compression is 2 g H / k ≈ 0.2 % here (see forceSoundSpeed2) (H = a/2); after the start's pressure wave
    // has died down the density must be back within 1 % and the water nearly still: the mean speed
    // left by the jittered start's acoustic noise (≈ 2 cm/s, against ~1 m/s in a dam break).
    settles: { maxCompression: 0.01, meanSpeed: 0.03 },
  },
];

type MatrixCase = StabilityCase & { settles?: { maxCompression: number; meanSpeed: number } };

/** Runs one case and checks it is stable: finite, inside the box, no energy created; settled where it should. */
async function checkCase(page: TestPage, c: MatrixCase): Promise<void> {
  const r = await page.run<StabilityReport>(FIXTURE, 'runStabilityCase', c);
  console.log(
    `${c.name}: ${r.particles} particles, ${r.steps} steps to t = ${r.simTime.toFixed(4)} s, dt ${r.minDt.toExponential(2)}…${r.maxDt.toExponential(2)} s ` +
      `(limits: ${r.limitedBy.join(', ')}), energy excess ${r.energyExcess.toExponential(2)} J of ${r.energyScale.toExponential(2)} J, ` +
      `final max compression ${(100 * r.finalMaxCompression).toFixed(2)} %, mean speed ${r.finalMeanSpeed.toFixed(3)} m/s, escaped ${r.escaped}`,
  );
  expect(r.finite).toBe(true);
  expect(r.inside).toBe(true);
  expect(r.energyExcess).toBeLessThanOrEqual(0.05 * r.energyScale + 1e-9);
  if (c.settles) {
    expect(r.finalMaxCompression).toBeLessThan(c.settles.maxCompression);
    expect(r.finalMeanSpeed).toBeLessThan(c.settles.meanSpeed);
  }
}

/**
 * The benchmark's largest count (262,144 particles): the buffers, dispatch sizes and the solver's
 * iteration budget at that size, for a few steps (a WCSPH step takes about 1.3 s there on
 * SwiftShader, a DFSPH or PBF step 5–6 s; the energy is not tracked: its float64 start density
 * alone would take longer than the steps).
 */
async function checkLarge(page: TestPage, solver: string, params: StabilityCase['params'], steps: number): Promise<void> {
  const r = await page.run<StabilityReport>(FIXTURE, 'runStabilityCase', { name: 'large', particles: 262_144, maxSteps: steps, params, energy: false });
  console.log(`${solver} large: ${r.particles} particles, ${r.steps} steps, dt ${r.minDt.toExponential(2)}…${r.maxDt.toExponential(2)} s`);
  expect(r.particles).toBeGreaterThan(250_000);
  expect(r.steps).toBe(steps);
  expect(r.finite).toBe(true);
  expect(r.inside).toBe(true);
}

describe('stability on stiff and extreme cases (adaptive time step)', () => {
  const page = usePage();

  for (const c of CASES) {
    it(c.name, () => checkCase(page(), c));
  }

  it('the largest particle count of the benchmark (262,144) steps stably too', () => checkLarge(page(), 'WCSPH', {}, 6));

  // The energy budget has no surface energy (the cohesion's potential depends on the densities
  // through K_ij), so a strong surface tension is checked for what does not need it: finite, inside.
  it('surface tension at its largest (γ = 10) stays finite and inside the box', async () => {
    const r = await page().run<StabilityReport>(FIXTURE, 'runStabilityCase', { name: 'surface tension', params: { surfaceTension: 10 }, simTime: 0.05, maxSteps: 400 });
    console.log(`surface tension γ = 10: ${r.steps} steps to t = ${r.simTime.toFixed(4)} s, dt ${r.minDt.toExponential(2)}…${r.maxDt.toExponential(2)} s (limits: ${r.limitedBy.join(', ')}), escaped ${r.escaped}`);
    expect(r.finite).toBe(true);
    expect(r.inside).toBe(true);
  });
});

/**
 * The same matrix for DFSPH (src/physics/dfsph.ts), whose step is limited by the flow speed and
 * whose pressure needs no stiffness (the k cases do not apply), plus its own extremes: the density
 * tolerance from 0.01 % to 1 %, and a maximum of two iterations that every step hits. The energy
 * budget is the same: an incompressible solve must not create kinetic energy either.
 */
const DFSPH = { solver: 'dfsph' } as const;
/**
 * DFSPH held every case of this matrix but one until 2026-12-21: packed at half the rest spacing
 * (8× ρ0) the density solve's per-step cap on decompression turned into ever faster expansion as
 * dt shrank, and the divergence solve took back each step's expansion until it diverged. With the
 * cap a rate (R ρ0 per second, src/physics/decompression.ts) and dense particles left to the
 * density solve (src/physics/dfsph.ts) it relaxes to ρ0 within its energy budget. The set stays, for a case that fails the day it is
 * added: it runs as an expected failure, which turns red here the day it passes.
 */
const DFSPH_KNOWN_UNSTABLE = new Set<string>();
/**
 * All in one voxel, each particle has the other 499 as neighbours (past the neighbour list: the
 * loops walk the grid) and the solves take tens of corrections: a quarter of a second a step on SwiftShader.
 * 50 steps are twice as many as the case took to overflow before the dense-start safeguards.
 * Packed at half the spacing, 150 steps: the fill's ~300 neighbours a particle make each step
 * slow, and by then the fluid is back at ρ0 (its densest particle within 1 % of it).
 */
const DFSPH_STEPS: Record<string, Pick<MatrixCase, 'maxSteps'>> = { 'all particles in one voxel': { maxSteps: 50 }, 'packed at half the rest spacing': { maxSteps: 150 } };
const DFSPH_CASES: MatrixCase[] = [
  ...CASES.filter((c) => c.params?.stiffness === undefined).map((c) => ({ ...c, ...DFSPH_STEPS[c.name], name: `DFSPH: ${c.name}`, params: { ...c.params, ...DFSPH } })),
  { name: 'DFSPH: density tolerance 0.01 %', params: { ...DFSPH, dfsph: { densityTolerance: 1e-4, divergenceTolerance: 1e-3, maxIterations: 100 } }, simTime: 0.08, maxSteps: 400 },
  { name: 'DFSPH: density tolerance 1 %', params: { ...DFSPH, dfsph: { densityTolerance: 1e-2, divergenceTolerance: 1e-2, maxIterations: 100 } }, simTime: 0.08, maxSteps: 400 },
  { name: 'DFSPH: every step at the maximum of 2 iterations', params: { ...DFSPH, dfsph: { densityTolerance: 0, divergenceTolerance: 0, maxIterations: 2 } }, simTime: 0.08, maxSteps: 400 },
];

describe('DFSPH stability on the same extreme cases (adaptive time step)', () => {
  const page = usePage();

  for (const c of DFSPH_CASES) {
    if (DFSPH_KNOWN_UNSTABLE.has(c.name)) it.fails(`${c.name} (known unstable)`, () => checkCase(page(), c));
    else it(c.name, () => checkCase(page(), c));
  }

  it('DFSPH: 262,144 particles step stably too', () => checkLarge(page(), 'DFSPH', DFSPH, 2));
});

/**
 * The same matrix for PBF (src/physics/pbf.ts): its step is limited by the flow speed and the
 * external accelerations, it has no stiffness (the k cases do not apply) and no μ (the viscosity
 * cases become XSPH's c = 0 and 1), plus its own extremes: 1 and 20 iterations a step, the
 * paper's artificial pressure, and a fixed dt of 1/30 s with no guard at all. The energy budget
 * is the same: a position projection must not create kinetic energy either.
 */
const PBF = { solver: 'pbf' } as const;
const pbfWith = (settings: Partial<PbfSettings>) => ({ ...PBF, pbf: { ...PBF_DEFAULTS, ...settings } });
/**
 * PBF creates energy on one case (docs/solvers.md): at dt ≤ 1e-4 s the fill's density noise (the
 * lattice's ±5 % jitter: 1–3 % over ρ0 here and there) is taken back by the first steps' position
 * corrections, and a correction becomes velocity Δx/dt: 0.48 m/s of mean speed after 2.5 ms,
 * 40× the energy the start's compression holds at k = 200. Pre-stabilisation (Macklin et al.
 * 2014: the constraint projected on the positions before the prediction, moving both) would
 * take the noise back without velocity. Run as an expected failure, as DFSPH's. And the
 * vorticity confinement adds energy by construction (it gives back rotation the projection took):
 * at 10× its default ε it created 64 % of the case's energy budget (at the default, every other
 * PBF case, it stays within it). Packed at half the rest spacing it failed with the constraint's
 * cap of 20 % of ρ0 per step (28 % of its budget created); with the cap a rate, as DFSPH's
 * (src/physics/decompression.ts), it releases its energy (since 2026-12-21).
 */
const PBF_KNOWN_UNSTABLE = new Set(['PBF: dt at most 1e-4 s', 'PBF: vorticity confinement ε = 1 m/s (10× the default)']);
/**
 * PBF's pool settles compressed by ~g H dt²/(K h²) (src/physics/pbf.ts, K iterations: 2.5 % in
 * its corners at dt = 2.2 ms) and keeps the jitter of a position projection (5 cm/s).
 */
const PBF_SETTLES: Record<string, Pick<MatrixCase, 'settles'>> = { 'a pool over the whole floor, settling': { settles: { maxCompression: 0.03, meanSpeed: 0.06 } } };
const PBF_CASES: MatrixCase[] = [
  ...CASES.filter((c) => c.params?.stiffness === undefined && c.params?.viscosity === undefined).map((c) => ({ ...c, ...PBF_SETTLES[c.name], name: `PBF: ${c.name}`, params: { ...c.params, ...PBF } })),
  { name: 'PBF: no XSPH (c = 0)', params: pbfWith({ xsph: 0 }), simTime: 0.08, maxSteps: 400 },
  { name: 'PBF: XSPH c = 1', params: pbfWith({ xsph: 1 }), simTime: 0.08, maxSteps: 400 },
  { name: 'PBF: 1 iteration a step', params: pbfWith({ iterations: 1 }), simTime: 0.08, maxSteps: 400 },
  { name: 'PBF: 20 iterations a step', params: pbfWith({ iterations: 20 }), simTime: 0.08, maxSteps: 400 },
  { name: 'PBF: the paper\'s artificial pressure k = 0.1', params: pbfWith({ artificialPressure: 0.1 }), simTime: 0.08, maxSteps: 400 },
  { name: 'PBF: no vorticity confinement', params: pbfWith({ vorticity: 0 }), simTime: 0.08, maxSteps: 400 },
  { name: 'PBF: vorticity confinement ε = 1 m/s (10× the default)', params: pbfWith({ vorticity: 1 }), simTime: 0.08, maxSteps: 400 },
  { name: 'PBF: fixed dt = 1/30 s', params: { ...PBF, timeStepping: 'fixed', timeStep: 1 / 30 }, simTime: 0.5, maxSteps: 15 },
];

describe('PBF stability on the same extreme cases (adaptive time step)', () => {
  const page = usePage();

  for (const c of PBF_CASES) {
    if (PBF_KNOWN_UNSTABLE.has(c.name)) it.fails(`${c.name} (known unstable)`, () => checkCase(page(), c));
    else it(c.name, () => checkCase(page(), c));
  }

  it('PBF: 262,144 particles step stably too', () => checkLarge(page(), 'PBF', PBF, 2));
});
