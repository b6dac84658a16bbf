/**
 * npm run bench:walls [-- --particles 1000]
 *
 * What the wall model does to the density near the floor of the hydrostatic tank. Runs the
 * float64 CPU reference (the GPU step is tested against it, and it needs no browser) with
 * reflecting walls and with ghost walls, lets the column settle (0.4 s in all, as in the report,
 * and at least three periods of its slowest acoustic mode) and averages 40 samples over the last
 * two periods. Writes
 * bench/results/walls-cpu-reference.json and .md.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { deriveConstants } from '../src/physics/parameters.ts';
import { createState, referenceStep } from '../src/reference/sph.ts';
import { buildScene, sceneDefaults } from '../src/scenes/setup.ts';
import { columnPeriod, hydrostaticError, stillDepth, type ParticleSample } from '../src/validation/metrics.ts';
import { forceSoundSpeed2 } from '../src/physics/timestep.ts';
import { machineDescription, parseArgs } from './lib/headless.ts';

const args = parseArgs(process.argv.slice(2));
const particles = Number(args.get('particles') ?? 1000);
const stiffnesses = [20, 225];
const models = ['reflect', 'ghost'] as const;

interface WallPoint {
  walls: (typeof models)[number];
  k: number;
  particles: number;
  dt: number;
  steps: number;
  /** Mean ρ/ρ0 of the particles whose centres are within one spacing of the floor. */
  floorDensity: number;
  /** What the floor layer should read in the settled column: ρ0 (1 + g (H − y)/c²), c² = k/2. */
  floorDensityExpected: number;
  /** Mean ρ/ρ0 of the particles at mid-depth (one spacing either side of H/2). */
  midDensity: number;
  midDensityExpected: number;
  /** Mean height of the floor layer above the floor [spacings] (the lattice puts it at 0.5). */
  floorLayerHeight: number;
  pressureL2: number;
  gradientRatio: number;
  meanSpeed: number;
}

const points: WallPoint[] = [];
const started = Date.now();
for (const k of stiffnesses)
  for (const walls of models) {
    const values = { ...sceneDefaults('hydrostatic', 'wcsph'), particles, k, walls, adaptive: false };
    const setup = buildScene('hydrostatic', values);
    const spacing = setup.params.particleSpacing;
    const h = setup.params.smoothingRadius;
    // Fixed dt well inside the stable range (a quarter of the CFL bound h/√k, at most 1e-4 s).
    const dt = Math.min(1e-4, (0.25 * h) / Math.sqrt(k));
    const p = { ...setup.params, timeStep: dt };
    const c = deriveConstants(p);
    const state = createState(setup.positions);
    const n = state.count;
    const { min, max } = p.domain;
    const depth = stillDepth(p, n, c.particleMass);
    const period = columnPeriod(depth, k);
    // Like the report's tank: at least 0.4 s in all (μ = 0.5 Pa·s damps the start by then), and
    // at least three periods before the two that are sampled.
    const settleSteps = Math.ceil(Math.max(3 * period, 0.4 - 2 * period) / dt);
    const sampleEvery = Math.max(1, Math.round(period / 20 / dt));
    const totalSteps = settleSteps + 40 * sampleEvery;
    const samples: ParticleSample[] = [];
    let floorSum = 0, floorCount = 0, floorHeight = 0, midSum = 0, midCount = 0;
    for (let step = 1; step <= totalSteps; step++) {
      const record = referenceStep(state, p, c);
      if (step > settleSteps && (step - settleSteps) % sampleEvery === 0) {
        // The density of this step belongs to the positions before its integration; close enough
        // for a settled column (it moves ~1e-4 of a spacing per step), and what the GPU reports too.
        const positions = Float64Array.from(state.position);
        samples.push({ count: n, stride: 3, positions, velocities: Float64Array.from(state.velocity), density: record.density });
        for (let i = 0; i < n; i++) {
          const y = positions[3 * i + 1] - min[1];
          if (y < spacing) {
            floorSum += record.density[i] / p.restDensity;
            floorHeight += y / spacing;
            floorCount++;
          }
          if (Math.abs(y - depth / 2) < spacing) {
            midSum += record.density[i] / p.restDensity;
            midCount++;
          }
        }
      }
      if (step % 1000 === 0) process.stdout.write(`\rwalls: ${walls}, k = ${k}: ${Math.round((100 * step) / totalSteps)} %   `);
    }
    const g = Math.hypot(...p.gravity);
    const c2 = forceSoundSpeed2(k);
    const e = hydrostaticError(samples, p, depth);
    const point: WallPoint = {
      walls,
      k,
      particles: n,
      dt,
      steps: totalSteps,
      floorDensity: floorSum / floorCount,
      floorDensityExpected: 1 + (g * (depth - spacing / 2)) / c2,
      midDensity: midSum / midCount,
      midDensityExpected: 1 + (g * depth) / 2 / c2,
      floorLayerHeight: floorHeight / floorCount,
      pressureL2: e.pressureL2,
      gradientRatio: e.gradientRatio,
      meanSpeed: e.meanSpeed,
    };
    points.push(point);
    console.log(`\rwalls: ${walls}, k = ${k}: floor ρ/ρ0 ${point.floorDensity.toFixed(3)} (settled column: ${point.floorDensityExpected.toFixed(3)}), mid-depth ${point.midDensity.toFixed(3)} (${point.midDensityExpected.toFixed(3)}), pressure L2 ${e.pressureL2.toFixed(3)}`);
  }

const f = (x: number, d = 3) => x.toFixed(d);
const markdown = [
  `Wall models in the hydrostatic tank, float64 CPU reference, ${points[0].particles} particles, h = 2 × spacing, μ = 0.5 Pa·s, α = 0.02, ${new Date().toISOString().slice(0, 10)}.`,
  'Settled (at least 0.4 s in all, and three periods of the column\'s slowest acoustic mode 4H/√(k/2)), then 40 samples over two more periods. Expected densities: the settled column ρ0 (1 + g (H − y)/c²), c² = k/2 (the symmetrised force\'s sound speed).',
  '',
  '| k [m²/s²] | walls | floor layer ρ/ρ0 | expected | mid-depth ρ/ρ0 | expected | floor layer height [s] | pressure L2 | ∇p ratio | mean speed [m/s] |',
  '|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|',
  ...points.map((q) => `| ${q.k} | ${q.walls} | ${f(q.floorDensity)} | ${f(q.floorDensityExpected)} | ${f(q.midDensity)} | ${f(q.midDensityExpected)} | ${f(q.floorLayerHeight, 2)} | ${f(q.pressureL2)} | ${f(q.gradientRatio, 2)} | ${f(q.meanSpeed, 4)} |`),
].join('\n');
const out = new URL('./results/', import.meta.url);
mkdirSync(out, { recursive: true });
writeFileSync(new URL('walls-cpu-reference.json', out), JSON.stringify({ date: new Date().toISOString(), machine: machineDescription(), points }, null, 2) + '\n');
writeFileSync(new URL('walls-cpu-reference.md', out), markdown + '\n');
console.log(`\n${markdown}\n\nwalls: wrote bench/results/walls-cpu-reference.{json,md} in ${((Date.now() - started) / 1000).toFixed(0)} s`);
