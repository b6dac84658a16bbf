/**
 * npm run report [-- --quick] [--gpu]
 * npm run report -- --replot bench/results/report-<adapter>.json   (the plots again, from a run's data)
 * npm run report -- --add-dfsph bench/results/report-<adapter>.json (the DFSPH points of the full plan
 *   only, merged into a saved run's other points, convergence reference and stability map)
 * npm run report -- --add-pbf bench/results/report-<adapter>.json   (the same for the PBF points)
 *
 * Error against run time: the validation sweep (dam break against Martin & Moyce 1952, the
 * hydrostatic tank, convergence to the finest run) and the stability map of fixed stepping, in
 * headless Chromium (SwiftShader unless --gpu). Writes bench/results/report-<adapter>.json, .csv
 * and .md, and the plots docs/report-*.png and docs/stability-map.png.
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { machineDescription, parseArgs, slug, withHeadlessPage } from './lib/headless.ts';
import type { RunResult } from '../src/validation/sweep.ts';
import { planSettings, type SweepPlan, type RunSetting } from '../src/validation/plan.ts';
import type { AdaptivePoint, MapPoint } from '../src/validation/stability-map.ts';
import { curveDifference } from '../src/validation/metrics.ts';
import { paretoFront, settingLabel, solverOfRun } from '../src/validation/plots.ts';
import { SOLVERS } from '../src/physics/solvers.ts';

const args = parseArgs(process.argv.slice(2));
const quick = args.has('quick');
const gpu = args.has('gpu');
const plan: SweepPlan = quick
  ? {
      cases: ['dam-break', 'hydrostatic'],
      particles: [1024, 2048],
      stiffness: [20, 225],
      timeSteps: [1e-4, 'adaptive'],
      bitonicAt: [],
      reference: { particles: 4096, maxDt: 1e-4 },
      dfsph: { particles: [1024, 2048], tolerances: [{ eta: 0.01, etav: 0.1 }], maxDt: 0.005 },
      pbf: { particles: [1024, 2048], iterations: [4], maxDts: [1 / 120] },
    }
  : {
      cases: ['dam-break', 'hydrostatic'],
      particles: gpu ? [8192, 32768, 131072, 524288] : [1024, 2048, 4096, 8192],
      stiffness: [20, 225],
      timeSteps: [2e-4, 1e-4, 'adaptive'],
      bitonicAt: gpu ? [32768] : [4096],
      reference: { particles: gpu ? 1_048_576 : 16384, maxDt: 5e-5 },
      // DFSPH at the papers' tolerances and at ten times them.
      dfsph: { particles: gpu ? [8192, 32768, 131072, 524288] : [1024, 2048, 4096, 8192], tolerances: [{ eta: 0.01, etav: 0.1 }, { eta: 0.1, etav: 1 }, { eta: 1, etav: 10 }], maxDt: 0.005 },
      // PBF at the default 4 iterations and at 8, its default largest dt (the guards then set it) and 1 ms.
      pbf: { particles: gpu ? [8192, 32768, 131072, 524288] : [1024, 2048, 4096, 8192], iterations: [4, 8], maxDts: [1 / 120, 1e-3] },
    };
const mapConfig = {
  ks: [3, 10, 30, 100, 300, 1000, 3000],
  dts: [1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 1 / 30],
  particles: 1000,
};

const MODULE = '/bench/browser/report.ts';

/** Writes the report's PNGs (data URLs from the page) into docs/. */
function writePlots(plots: Record<string, string>): void {
  mkdirSync(new URL('../docs/', import.meta.url), { recursive: true });
  for (const [name, url] of Object.entries(plots)) writeFileSync(new URL(`../docs/${name}`, import.meta.url), Buffer.from(url.split(',')[1], 'base64'));
}

const replot = args.get('replot');
if (typeof replot === 'string') {
  // The plots only, drawn again from a full run's results (no simulation).
  const saved = JSON.parse(readFileSync(replot, 'utf8')) as { adapter: string; runs: RunResult[]; stabilityMap: { points: MapPoint[]; h: number } };
  const plots = await withHeadlessPage({ pagePath: '/scripts/headless/page.html' }, (call) =>
    call<Record<string, string>>(MODULE, 'renderPlots', { runs: saved.runs, map: saved.stabilityMap.points, h: saved.stabilityMap.h, adapter: saved.adapter }),
  );
  writePlots(plots);
  console.log(`report: drew ${Object.keys(plots).map((n) => `docs/${n}`).join(', ')} again from ${replot}`);
  process.exit(0);
}
/** --add-dfsph / --add-pbf FILE: that solver's points only, merged into FILE's other points. */
const added = (['dfsph', 'pbf'] as const).map((solver) => ({ solver, file: args.get(`add-${solver}`) })).find((a) => typeof a.file === 'string');
const saved = added
  ? (JSON.parse(readFileSync(String(added.file), 'utf8')) as { runs: RunResult[]; reference: RunResult | null; stabilityMap: { points: MapPoint[]; adaptive: AdaptivePoint[]; h: number } })
  : null;
const started = Date.now();
console.log(`report: ${quick ? 'quick' : 'full'} sweep, ${plan.particles.join('/')} particles × k ${plan.stiffness.join('/')} × dt ${plan.timeSteps.join('/')} × ${plan.cases.join(', ')}`);
const outcome = await withHeadlessPage({ pagePath: '/scripts/headless/page.html', gpu }, async (call, browserVersion) => {
  const about = await call<{ adapter: string; adapterDescription: unknown; userAgent: string }>(MODULE, 'describe', null);
  // With --add-<solver>: only that solver's settings; the others come from the saved run.
  const settings = planSettings(plan).filter((setting) => !added || setting.overrides?.solver === added.solver);
  const runs: RunResult[] = saved ? saved.runs.filter((r) => r.setting.overrides?.solver !== added!.solver) : [];
  for (const [i, setting] of settings.entries()) {
    const o = setting.overrides;
    const solver = o?.solver === 'dfsph' ? ` DFSPH η=${o.eta}% η_v=${o.etav}%` : o?.solver === 'pbf' ? ` PBF ${o.pbfiter} iterations dt≤${setting.maxDt}` : '';
    const label = `run ${i + 1}/${settings.length} ${setting.case} N=${setting.particles} k=${setting.k} dt=${setting.dt} ${setting.sort}${solver}`;
    const r = await call<RunResult>(MODULE, 'runOne', { setting, label });
    runs.push(r);
    const elapsed = (Date.now() - started) / 1000;
    console.log(`report: ${label}: ${r.stable ? `error ${r.error?.toPrecision(3)}` : 'UNSTABLE'}, ${r.wallPerSimSecond.toPrecision(3)} s/s, ${r.steps} steps (${elapsed.toFixed(0)} s elapsed)`);
  }
  let reference: RunResult | null = saved?.reference ?? null;
  if (plan.reference && !saved) {
    const setting: RunSetting = { case: 'dam-break', particles: plan.reference.particles, k: plan.stiffness[plan.stiffness.length - 1], dt: 'adaptive', maxDt: plan.reference.maxDt, sort: 'counting' };
    reference = await call<RunResult>(MODULE, 'runOne', { setting, label: `convergence reference N=${setting.particles}` });
    console.log(`report: reference done: ${reference.stable ? `error ${reference.error?.toPrecision(3)}` : 'UNSTABLE'}, ${reference.steps} steps`);
  }
  const rows: { points: MapPoint[]; adaptive: AdaptivePoint; h: number }[] = [];
  if (!saved) for (const k of mapConfig.ks) rows.push(await call(MODULE, 'runStabilityRow', { k, dts: mapConfig.dts, particles: mapConfig.particles }));
  const map = saved?.stabilityMap ?? { points: rows.flatMap((r) => r.points), adaptive: rows.map((r) => r.adaptive), h: rows[0].h };
  const withConvergence: RunResult[] = runs.map((r) =>
    r.setting.case === 'dam-break' && reference?.stable && r.stable && r.curve ? { ...r, details: { ...r.details, convergence: curveDifference(r.curve, reference.curve) } } : r,
  );
  const plots = await call<Record<string, string>>(MODULE, 'renderPlots', { runs: withConvergence, map: map.points, h: map.h, adapter: about.adapter });
  return { about, browserVersion, withConvergence, reference, map, plots };
});
const { about, browserVersion, withConvergence, reference, map, plots } = outcome;

const adapter = about.adapter;
const record = {
  kind: 'accuracy-cost-report',
  date: new Date().toISOString(),
  adapter,
  adapterDescription: about.adapterDescription,
  browser: browserVersion,
  userAgent: about.userAgent,
  machine: machineDescription(),
  plan,
  definitions: {
    damBreakError: 'RMS over the Martin & Moyce (n² = 2) points of Z_sim − Z_exp at equal T, the simulated T shifted by +0.175 for the gate release (unshifted in the JSON), Z = x_front/a, T = t√(2g/a); x_front = the largest x among particles with ρ ≥ 0.4 ρ0',
    hydrostaticError:
      'relative L2 error over depth bins (h tall) of the force pressure (p − p0)/2 against ρ0 g (H − y), H = mass / (ρ0 · floor area), bins averaged over 20 samples per period of the column\'s slowest acoustic mode (T = 4H/√(k/2)) across the last two periods; μ = 0.5 Pa·s to damp the start. Müller\'s symmetrised force sees half the EOS pressure inside the fluid, hence p/2. ∇p ratio: the force pressure\'s least-squares gradient over the interior bins ÷ ρ0 g (1 exact)',
    convergence: 'RMS over time of x_front − x_front(finest run) [m]',
    cost: 'wall time of the steps per simulated second (readbacks excluded); GPU ms per step from timestamp queries',
  },
  runs: withConvergence.map(({ curve, ...r }) => ({ ...r, curve: r.setting.case === 'dam-break' ? curve : undefined })),
  reference: reference ? { ...reference } : null,
  stabilityMap: map,
  wallSeconds: (Date.now() - started) / 1000,
};

const csvHeader = 'case,particles,k,dt,sort,stable,error,convergence_m,gradient_ratio,sim_time_s,steps,wall_per_sim_second,gpu_ms_per_step,particle_steps_per_second';
const csv = [
  csvHeader,
  ...withConvergence.map((r) =>
    [r.setting.case, r.particles, r.setting.k, r.setting.dt, r.setting.sort, r.stable, r.error ?? '', r.details.convergence ?? '', r.details.gradientRatio ?? '', r.simTime.toFixed(4), r.steps, r.wallPerSimSecond.toPrecision(4), r.gpuMsPerStep?.toFixed(3) ?? '', r.particleStepsPerSecond.toPrecision(4)].join(','),
  ),
].join('\n');

const table = (c: 'dam-break' | 'hydrostatic') => {
  const list = withConvergence.filter((r) => r.setting.case === c);
  // The Pareto front of each solver (a run on it is beaten by no run of the same solver).
  const front = new Set(SOLVERS.flatMap((solver) => paretoFront(list.filter((r) => r.stable && solverOfRun(r) === solver), (r) => r.wallPerSimSecond, (r) => r.error ?? Infinity)));
  const extra = c === 'dam-break' ? '| convergence [mm] ' : '| ∇p ratio | density max / mean [%] | mean speed [m/s] ';
  return [
    `| setting | particles | error ${extra}| wall s per sim s | GPU ms/step | particle-steps/s | Pareto |`,
    `|---|---:|---:|${c === 'dam-break' ? '---:|' : '---:|---:|---:|'}---:|---:|---:|:-:|`,
    ...list.map((r) => {
      const e = r.stable ? (r.error ?? NaN).toFixed(c === 'dam-break' ? 3 : 4) : 'unstable';
      const more =
        c === 'dam-break'
          ? `| ${r.details.convergence !== undefined ? (1000 * r.details.convergence).toFixed(2) : '–'} `
          : `| ${r.stable ? r.details.gradientRatio.toFixed(3) : '–'} | ${r.stable ? `${(100 * r.details.densityMax).toFixed(2)} / ${(100 * r.details.densityMean).toFixed(2)}` : '–'} | ${r.stable ? r.details.meanSpeed.toFixed(4) : '–'} `;
      return `| ${settingLabel(r)} | ${r.particles.toLocaleString('en')} | ${e} ${more}| ${r.wallPerSimSecond.toPrecision(3)} | ${r.gpuMsPerStep?.toFixed(2) ?? '–'} | ${r.particleStepsPerSecond.toExponential(2)} | ${front.has(r) ? '●' : ''} |`;
    }),
  ].join('\n');
};
const mapRows = mapConfig.ks.map((k) => `| ${k} | ${mapConfig.dts.map((dt) => (map.points.find((p) => p.k === k && p.dt === dt)?.stable ? '✓' : '✗')).join(' | ')} | ${map.adaptive.find((a) => a.k === k)?.stepsPerSimSecond.toFixed(0) ?? ''} |`);
const markdown = [
  `# Accuracy against cost on ${adapter}`,
  '',
  `${browserVersion}, ${record.date.slice(0, 10)}, ${quick ? 'quick' : 'full'} sweep; dam break with water's μ = 0.001 Pa·s, α = 0.02, ghost walls, h = 2 × spacing.`,
  '',
  '## Dam break against Martin & Moyce 1952 (n² = 2)',
  '',
  record.definitions.damBreakError + '. Convergence: ' + record.definitions.convergence + ` (finest: ${plan.reference?.particles} particles, adaptive dt ≤ ${plan.reference?.maxDt} s${reference?.stable ? `, its own error ${reference.error?.toFixed(3)}` : ''}).`,
  '',
  table('dam-break'),
  '',
  '## Hydrostatic tank',
  '',
  record.definitions.hydrostaticError + '; density error |ρ − ρ0|/ρ0 below the top h (the compression the finite k allows).',
  '',
  table('hydrostatic'),
  '',
  '## Stability map of fixed stepping (dam break, ~1,000 particles)',
  '',
  `✓ stable, ✗ unstable after ${mapConfig.ks.length * mapConfig.dts.length} runs of 0.05 s (or 500 steps); last column: steps per simulated second the adaptive step takes at that k. CFL bound: dt = 0.4 h/√k, h = ${(1000 * map.h).toFixed(2)} mm.`,
  '',
  `| k [m²/s²] | ${mapConfig.dts.map((d) => `dt ${d.toPrecision(2)}`).join(' | ')} | adaptive steps/s |`,
  `|---:|${mapConfig.dts.map(() => ':-:').join('|')}|---:|`,
  ...mapRows,
].join('\n');

mkdirSync(new URL('./results/', import.meta.url), { recursive: true });
const base = `report-${slug(adapter)}${quick ? '-quick' : ''}`;
writeFileSync(new URL(`./results/${base}.json`, import.meta.url), JSON.stringify(record, null, 2) + '\n');
writeFileSync(new URL(`./results/${base}.csv`, import.meta.url), csv + '\n');
writeFileSync(new URL(`./results/${base}.md`, import.meta.url), markdown + '\n');
if (!quick) writePlots(plots);
console.log(`\n${markdown}\n\nreport: wrote bench/results/${base}.{json,csv,md}${quick ? '' : ' and docs/report-*.png, docs/stability-map.png'} in ${record.wallSeconds.toFixed(0)} s`);
