/**
 * npm run bench:solvers [-- --rounds 2] [--particles 8000] [--scenes] [--gpu] [--only dam-break|hydrostatic] [--name label]
 *                       [--eta 0.01] [--etav 0.1]
 *
 * WCSPH, DFSPH and PBF, run in turn in one sitting (W D P, D P W, P W D, …: SwiftShader's speed
 * drifts by tens of per cent within minutes, so only runs side by side compare): the dam break
 * against Martin & Moyce and the hydrostatic tank (the report's validation cases,
 * src/validation/sweep.ts), with WCSPH at k = 225 m²/s² adaptive (the report's accurate
 * stiffness), DFSPH at the papers' tolerances and PBF at its defaults. --scenes adds every scene
 * at its defaults: steps per simulated second and ×real time per solver. --solvers dfsph,pbf runs
 * those solvers' validation only. Writes bench/results/solvers[-<name>|-<only>]-<adapter>.json and .md
 * (--name: a label of the sitting, so that earlier results files stay). --eta and --etav set DFSPH's
 * density and divergence tolerances in per cent (default the papers': 0.01 and 0.1).
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { machineDescription, parseArgs, slug, withHeadlessPage } from './lib/headless.ts';
import type { RunResult, RunSetting } from '../src/validation/sweep.ts';
import type { SceneRun } from './browser/solvers.ts';
import { SCENE_IDS } from '../src/params/schema.ts';
import type { Solver } from '../src/physics/solvers.ts';
import { median } from '../src/validation/statistics.ts';
import { DFSPH_DEFAULTS } from '../src/physics/dfsph.ts';

const args = parseArgs(process.argv.slice(2));
const rounds = Number(args.get('rounds') ?? 2);
const particles = Number(args.get('particles') ?? 8000);
const only = args.get('only');
/** --solvers dfsph: only these solvers' validation runs (the other's figures then come from an earlier run). */
const solvers = (typeof args.get('solvers') === 'string' ? String(args.get('solvers')).split(',') : ['wcsph', 'dfsph', 'pbf']) as Solver[];
const gpu = args.has('gpu');
/** DFSPH's tolerances in per cent, as the `eta` and `etav` parameters take them. */
const eta = Number(args.get('eta') ?? 100 * DFSPH_DEFAULTS.densityTolerance);
const etav = Number(args.get('etav') ?? 100 * DFSPH_DEFAULTS.divergenceTolerance);
const started = Date.now();

/** One comparison: the case at one count, per solver. */
const SOLVER_SETTINGS: Record<Solver, Partial<RunSetting>> = {
  wcsph: { k: 225, dt: 'adaptive', maxDt: 1 / 30 },
  dfsph: { k: 225, dt: 'adaptive', maxDt: 0.005, overrides: { solver: 'dfsph', eta, etav } },
  pbf: { k: 225, dt: 'adaptive', maxDt: 1 / 120, overrides: { solver: 'pbf' } },
};
const cases = (['dam-break', 'hydrostatic'] as const).filter((c) => only === undefined || only === c);
const settings: { solver: Solver; setting: RunSetting }[] = [];
for (const c of cases)
  for (const solver of solvers)
    settings.push({ solver, setting: { case: c, particles: c === 'dam-break' ? particles : 8192, sort: 'counting', k: 225, dt: 'adaptive', ...SOLVER_SETTINGS[solver] } as RunSetting });

const MODULE = '/bench/browser/solvers.ts';
const outcome = await withHeadlessPage({ pagePath: '/scripts/headless/page.html', gpu }, async (call, browserVersion) => {
  const about = await call<{ adapter: string }>('/bench/browser/report.ts', 'describe', null);
  const runs: { round: number; solver: Solver; result: RunResult }[] = [];
  for (let round = 0; round < rounds; round++) {
    for (const c of cases) {
      // Rotate which solver goes first, so drift shows as scatter, not bias.
      const group = settings.filter((s) => s.setting.case === c);
      const ordered = group.map((_, k) => group[(k + round) % group.length]);
      for (const { solver, setting } of ordered) {
        const label = `round ${round + 1}/${rounds} ${c} ${solver} N=${setting.particles}`;
        const result = await call<RunResult>('/bench/browser/report.ts', 'runOne', { setting, label });
        runs.push({ round, solver, result });
        console.log(
          `solvers: ${label}: ${result.stable ? `error ${result.error?.toPrecision(3)}` : 'UNSTABLE'}, ${result.wallPerSimSecond.toPrecision(3)} wall s per sim s, ${result.stepsPerSimSecond.toFixed(0)} steps/sim s${result.iterationsPerStep ? `, iterations/step ${result.iterationsPerStep.divergence.toFixed(2)} + ${result.iterationsPerStep.density.toFixed(2)}` : ''} (${((Date.now() - started) / 1000).toFixed(0)} s elapsed)`,
        );
      }
    }
  }
  const scenes: SceneRun[] = [];
  if (args.has('scenes'))
    for (const scene of SCENE_IDS)
      for (const solver of solvers) {
        const r = await call<SceneRun>(MODULE, 'runScene', { scene, solver });
        scenes.push(r);
        console.log(`solvers: ${scene} ${solver}: ${r.stepsPerSimSecond.toFixed(0)} steps/sim s, ×${r.realTime.toPrecision(2)} real time, ${r.stable ? 'stable' : 'UNSTABLE'}`);
      }
  return { about, browserVersion, runs, scenes };
});

const adapter = outcome.about.adapter;
const record = { kind: 'solver-comparison', date: new Date().toISOString(), adapter, browser: outcome.browserVersion, machine: machineDescription(), rounds, settings, runs: outcome.runs.map(({ result: { curve, ...r }, ...rest }) => ({ ...rest, result: r })), scenes: outcome.scenes, wallSeconds: (Date.now() - started) / 1000 };
const SOLVER_LABELS: Record<Solver, string> = { wcsph: 'WCSPH k = 225, adaptive', dfsph: `DFSPH η = ${eta} %, η_v = ${etav} %`, pbf: 'PBF, 4 iterations, dt ≤ 1/120 s' };
const lines = [`# ${solvers.map((x) => x.toUpperCase()).join(', ')} side by side (${adapter}, ${record.date.slice(0, 10)})`, '', 'The solvers run in turn, the first one rotating per round; figures are medians over the rounds, the ratios the medians of the rounds\' ratios.', ''];
// Only the cases that ran (--rounds 0 --scenes runs none).
for (const c of cases.filter((x) => outcome.runs.some((r) => r.result.setting.case === x))) {
  const of = (solver: Solver) => outcome.runs.filter((r) => r.solver === solver && r.result.setting.case === c).map((r) => r.result);
  const w = of('wcsph');
  const metric = c === 'dam-break' ? 'front RMS Z' : 'pressure L2 / density mean [%]';
  lines.push(`## ${c}, ${outcome.runs.find((r) => r.result.setting.case === c)?.result.particles ?? '?'} particles`, '', `| solver | ${metric} | wall s per sim s | steps per sim s | iterations per step (divergence + density) | stable |`, '|---|---:|---:|---:|---:|:-:|');
  for (const solver of solvers) {
    const [name, list] = [SOLVER_LABELS[solver], of(solver)];
    if (list.length === 0) continue;
    const err = c === 'dam-break' ? median(list.map((r) => r.error ?? NaN)).toFixed(3) : `${median(list.map((r) => r.error ?? NaN)).toFixed(3)} / ${(100 * median(list.map((r) => r.details.densityMean ?? NaN))).toFixed(3)}`;
    const it = list[0]?.iterationsPerStep ? `${median(list.map((r) => r.iterationsPerStep!.divergence)).toFixed(2)} + ${median(list.map((r) => r.iterationsPerStep!.density)).toFixed(2)}` : '–';
    lines.push(`| ${name} | ${err} | ${median(list.map((r) => r.wallPerSimSecond)).toPrecision(3)} | ${median(list.map((r) => r.stepsPerSimSecond)).toFixed(0)} | ${it} | ${list.every((r) => r.stable) ? '✓' : '✗'} |`);
  }
  for (const solver of solvers.filter((x) => x !== 'wcsph')) {
    const other = of(solver);
    const ratios = w.map((r, i) => (other[i] ? other[i].wallPerSimSecond / r.wallPerSimSecond : NaN));
    if (ratios.length > 0) lines.push('', `${solver.toUpperCase()} / WCSPH wall time per simulated second: ×${median(ratios).toFixed(3)} (rounds: ${ratios.map((x) => x.toFixed(3)).join(', ')})`);
  }
  lines.push('');
}
if (outcome.scenes.length > 0) {
  lines.push('## Every scene at its defaults', '', '| scene | particles | solver | steps per sim s | ×real time | stable |', '|---|---:|---|---:|---:|:-:|');
  for (const s of outcome.scenes) lines.push(`| ${s.scene} | ${s.particles} | ${s.solver} | ${s.stepsPerSimSecond.toFixed(0)} | ${s.realTime.toPrecision(2)} | ${s.stable ? '✓' : '✗'} |`);
}
mkdirSync(new URL('./results/', import.meta.url), { recursive: true });
const name = args.get('name') ?? only;
const base = new URL(`./results/solvers-${typeof name === 'string' ? `${name}-` : ''}${slug(adapter)}`, import.meta.url);
writeFileSync(`${base.pathname}.json`, JSON.stringify(record, null, 2));
writeFileSync(`${base.pathname}.md`, lines.join('\n') + '\n');
console.log(lines.join('\n'));
console.log(`solvers: wrote ${base.pathname}.json and .md in ${((Date.now() - started) / 1000).toFixed(0)} s`);
