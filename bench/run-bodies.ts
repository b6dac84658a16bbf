/**
 * npm run bench:bodies [-- --only archimedes,held,momentum,sinking,inside,cost] [--solvers wcsph,dfsph,pbf] [--gpu]
 *
 * The bodies' physics and cost for the three solvers (src/validation/bodies.ts; docs/bodies.md):
 * Archimedes (a box of 250, 500 and 750 kg/m³ floating in the pool: its submerged fraction against
 * ρ_b/ρ0), the hydrostatic force on a fixed box (submerged: ρ0 g V; on the floor: the top face's
 * pressure), linear momentum in zero gravity, a ball of 1500 kg/m³ sinking to the floor, the fluid
 * that entered a body over the stiff matrix (the obstacle scene), and the step's cost with and
 * without the box. Each check is its own page call. Writes bench/results/bodies-<adapter>.json and .md;
 * with --solvers, the rows of those solvers replace theirs in the results already there.
 */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import type { Solver } from '../src/physics/solvers.ts';
import type { FloatingBox, HeldBoxForce, InsideCount, MomentumRun, SinkingBall, StepCost } from '../src/validation/bodies.ts';
import type { ParamValues } from '../src/params/schema.ts';
import { machineDescription, parseArgs, slug, withHeadlessPage } from './lib/headless.ts';

const args = parseArgs(process.argv.slice(2));
const only = new Set(String(args.get('only') ?? 'archimedes,held,momentum,sinking,inside,cost').split(','));
const SOLVERS = String(args.get('solvers') ?? 'wcsph,dfsph,pbf').split(',') as Solver[];
const MODULE = '/bench/browser/bodies.ts';
const started = Date.now();
const log = (line: string) => console.log(`bodies: ${line} (${((Date.now() - started) / 1000).toFixed(0)} s)`);

/** The stiff matrix's extremes (tests/browser/stability.test.ts), on the obstacle scene. */
const STIFF: { name: string; values: Partial<ParamValues>; steps: number }[] = [
  { name: 'defaults', values: {}, steps: 150 },
  { name: 'k = 3 m²/s²', values: { k: 3 }, steps: 150 },
  { name: 'k = 3000 m²/s²', values: { k: 3000 }, steps: 150 },
  { name: 'no viscosity', values: { viscosity: 0 }, steps: 150 },
  { name: 'viscosity 100 Pa·s', values: { viscosity: 100 }, steps: 150 },
  { name: 'gravity 100 m/s²', values: { gravity: 100 }, steps: 150 },
  { name: 'dt at most 1e-4 s', values: { dt: 1e-4 }, steps: 300 },
];

const outcome = await withHeadlessPage({ pagePath: '/scripts/headless/page.html', gpu: args.has('gpu') }, async (call, browserVersion) => {
  const about = await call<{ adapter: string }>('/bench/browser/report.ts', 'describe', null);
  const archimedes: FloatingBox[] = [], held: HeldBoxForce[] = [], momentum: MomentumRun[] = [], sinking: SinkingBall[] = [], inside: InsideCount[] = [], cost: StepCost[] = [];
  for (const solver of SOLVERS) {
    if (only.has('archimedes'))
      for (const density of [250, 500, 750]) {
        const r = await call<FloatingBox>(MODULE, 'floatingBox', { solver, density });
        archimedes.push(r);
        log(`${solver} box ${density} kg/m³: submerged ${r.submergedFraction.toFixed(3)} (expected ${r.expected.toFixed(3)})`);
      }
    if (only.has('held'))
      for (const where of ['submerged', 'floor'] as const) {
        const r = await call<HeldBoxForce>(MODULE, 'heldBoxForce', { solver, where });
        held.push(r);
        log(`${solver} held box (${where}): F_y ${r.force[1].toFixed(4)} N (expected ${r.expected[1].toFixed(4)} N)`);
      }
    if (only.has('momentum')) {
      const r = await call<MomentumRun>(MODULE, 'momentumZeroGravity', { solver });
      momentum.push(r);
      log(`${solver} momentum: largest change ${(100 * r.maxChange).toFixed(3)} %`);
    }
    if (only.has('sinking')) {
      const r = await call<SinkingBall>(MODULE, 'sinkingBall', { solver });
      sinking.push(r);
      log(`${solver} sinking ball: clearance ${r.clearance.toFixed(2)} s, speed ${r.speed.toFixed(4)} m/s`);
    }
    if (only.has('inside'))
      for (const c of STIFF) {
        const r = await call<InsideCount>(MODULE, 'insideCount', { solver, case: c.name, values: { particles: 4096, ...c.values }, steps: c.steps });
        inside.push(r);
        log(`${solver} obstacle, ${c.name}: ${r.insideBodies} put back over ${r.steps} steps, ${r.insideAtEnd} inside at the end${r.nonFinite ? ', NON-FINITE' : ''}`);
      }
    if (only.has('cost'))
      for (const bodies of [false, true]) {
        const r = await call<StepCost>(MODULE, 'stepCost', { solver, bodies });
        cost.push(r);
        log(`${solver} obstacle ${bodies ? 'with' : 'without'} the box: ${r.msPerStep.toFixed(1)} ms per step, ${r.nsPerParticleStep.toFixed(0)} ns per particle`);
      }
  }
  return { about, browserVersion, archimedes, held, momentum, sinking, inside, cost };
});

const adapter = outcome.about.adapter;
const date = new Date().toISOString();
mkdirSync(new URL('./results/', import.meta.url), { recursive: true });
const base = new URL(`./results/bodies-${slug(adapter)}`, import.meta.url);
// Rows of the solvers not run now come from the results already there.
if (args.has('solvers') && existsSync(`${base.pathname}.json`)) {
  const previous = JSON.parse(readFileSync(`${base.pathname}.json`, 'utf8'));
  for (const key of ['archimedes', 'held', 'momentum', 'sinking', 'inside', 'cost'] as const) {
    const kept = (previous[key] ?? []).filter((r: { solver: Solver }) => !SOLVERS.includes(r.solver));
    const all = ['wcsph', 'dfsph', 'pbf'];
    (outcome as Record<string, unknown>)[key] = [...kept, ...(outcome[key] as { solver: Solver }[])].sort((x, y) => all.indexOf(x.solver) - all.indexOf(y.solver));
  }
}
const pct = (x: number) => `${(100 * x).toFixed(1)} %`;
const lines = [`# Bodies in the water (${adapter}, ${date.slice(0, 10)})`, '', 'npm run bench:bodies; the checks are src/validation/bodies.ts.', ''];
if (outcome.archimedes.length) {
  lines.push('## Archimedes: a box floating in the pool (8,192 particles, 0.6 s, the last third averaged)', '', '| solver | ρ_b [kg/m³] | submerged fraction | ρ_b/ρ0 | error | fluid put back |', '|---|---:|---:|---:|---:|---:|');
  for (const r of outcome.archimedes) lines.push(`| ${r.solver} | ${r.density} | ${r.submergedFraction.toFixed(3)} | ${r.expected.toFixed(3)} | ${pct((r.submergedFraction - r.expected) / r.expected)} | ${r.insideBodies} |`);
  lines.push('');
}
if (outcome.held.length) {
  lines.push('## The fluid\'s force on a fixed box in still water (0.4 s, the last third averaged)', '', '| solver | box | F_y [N] | expected [N] | error | |F_x, F_z| / |expected| |', '|---|---|---:|---:|---:|---:|');
  for (const r of outcome.held) lines.push(`| ${r.solver} | ${r.where} | ${r.force[1].toFixed(4)} | ${r.expected[1].toFixed(4)} | ${pct((r.force[1] - r.expected[1]) / Math.abs(r.expected[1]))} | ${pct(Math.hypot(r.force[0], r.force[2]) / Math.abs(r.expected[1]))} |`);
  lines.push('');
}
if (outcome.momentum.length) {
  lines.push('## Linear momentum in zero gravity (a ball of water at 0.3 m/s strikes a free box)', '', '| solver | largest |ΔP| / |P0| | the box\'s share of P0 at most | fluid put back |', '|---|---:|---:|---:|');
  for (const r of outcome.momentum) lines.push(`| ${r.solver} | ${pct(r.maxChange)} | ${pct(r.bodyShare)} | ${r.insideBodies} |`);
  lines.push('');
}
if (outcome.sinking.length) {
  lines.push('## A ball of 1500 kg/m³ sinks (μ = 0.001 Pa·s, 0.8 s)', '', '| solver | lowest point above the floor [spacings] | speed at the end [m/s] |', '|---|---:|---:|');
  for (const r of outcome.sinking) lines.push(`| ${r.solver} | ${r.clearance.toFixed(2)} | ${r.speed.toFixed(4)} |`);
  lines.push('');
}
if (outcome.inside.length) {
  lines.push('## Fluid inside the obstacle over the stiff matrix (4,096 particles)', '', '| solver | case | steps | put back (summed over the steps) | per step | inside at the end |', '|---|---|---:|---:|---:|---:|');
  for (const r of outcome.inside) lines.push(`| ${r.solver} | ${r.case} | ${r.steps} | ${r.insideBodies} | ${(r.insideBodies / r.steps).toFixed(2)} | ${r.insideAtEnd} |`);
  lines.push('');
}
if (outcome.cost.length) {
  lines.push('## Cost: the obstacle scene\'s first steps with and without its box (16,384 particles, its defaults)', '', '| solver | box | boundary particles | ms per step | ns per particle and step |', '|---|---|---:|---:|---:|');
  for (const r of outcome.cost) lines.push(`| ${r.solver} | ${r.bodies ? 'with' : 'without'} | ${r.boundaryParticles} | ${r.msPerStep.toFixed(1)} | ${r.nsPerParticleStep.toFixed(0)} |`);
  lines.push('');
}
writeFileSync(`${base.pathname}.json`, JSON.stringify({ kind: 'bodies', date, adapter, browser: outcome.browserVersion, machine: machineDescription(), ...outcome, about: undefined, wallSeconds: (Date.now() - started) / 1000 }, null, 2));
writeFileSync(`${base.pathname}.md`, lines.join('\n') + '\n');
log(`wrote ${base.pathname}.md`);
