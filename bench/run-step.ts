/**
 * npm run bench [-- --counts 4096,16384 --sorts counting,bitonic --index slot-step|binary-search --h 2 --cells 2 --no-list --tag name --gpu --node]
 *
 * Median GPU ms per step and per pass for each particle count and sort path, in headless Chromium
 * (SwiftShader unless --gpu), or with --node in Node itself through Dawn (the `webgpu` package: the
 * same simulation modules, no browser). Writes bench/results/step-<tag>-<adapter>.json and .md.
 */
import { existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { machineDescription, parseArgs, runInHeadlessPage, slug } from './lib/headless.ts';
import { ensureVulkanEnvironment, installNodeWebGpu } from './lib/node-webgpu.ts';
import type { StepBenchConfig, StepBenchResult } from './browser/step-bench.ts';
import type { AbRecord } from './lib/ab-record.ts';
import type { SortMethod } from '../src/sim/simulation.ts';

const args = parseArgs(process.argv.slice(2));
const list = (key: string, fallback: string) => String(args.get(key) ?? fallback).split(',');
const config: StepBenchConfig = {
  counts: list('counts', '4096,32768,65536,262144').map(Number),
  sorts: list('sorts', 'counting,bitonic') as SortMethod[],
  // The bitonic path's voxel index: binary-search is the slides' stage 1.2.
  index: args.get('index') === 'binary-search' ? 'binary-search' : 'slot-step',
  // h = 1.7 s: ~20 neighbours, the load the performance target is stated for.
  hOverSpacing: Number(args.get('h') ?? 1.7),
  cellsPerH: ([1, 2, 3] as const).find((c) => c === Number(args.get('cells') ?? 2)) ?? 2,
  neighbourList: !args.has('no-list'),
  warmupSteps: Number(args.get('warmup') ?? 5),
  minSteps: Number(args.get('steps') ?? 5),
  maxSteps: 50,
  minMs: 1500,
};
const node = args.has('node');
const tag = `${String(args.get('tag') ?? 'current')}${node ? '-node' : ''}`;
if (node) ensureVulkanEnvironment(args.has('gpu'));

console.log(`bench: step benchmark, N = ${config.counts.join(', ')}, sorts = ${config.sorts.join(', ')}, h = ${config.hOverSpacing} × spacing, voxels of h/${config.cellsPerH}`);
const started = Date.now();
const { result, browserVersion } = node
  ? await (async () => {
      const runtime = await installNodeWebGpu();
      const { runStepBenchmark } = (await import('./browser/step-bench.ts')) as typeof import('./browser/step-bench.ts');
      return { result: await runStepBenchmark(config), browserVersion: runtime };
    })()
  : await runInHeadlessPage<StepBenchResult>({
      pagePath: '/scripts/headless/page.html',
      modulePath: '/bench/browser/step-bench.ts',
      exportName: 'runStepBenchmark',
      arg: config,
      gpu: args.has('gpu'),
    });

const record = {
  kind: 'step-benchmark',
  tag,
  date: new Date().toISOString(),
  adapter: result.adapter,
  adapterDescription: result.adapterDescription,
  browser: browserVersion,
  userAgent: result.userAgent,
  machine: machineDescription(),
  timestamps: result.timestamps,
  config: result.config,
  points: result.points,
  wallSeconds: (Date.now() - started) / 1000,
};

const passes = [...new Set(result.points.flatMap((p) => Object.keys(p.perPassMs)))];
const rows = result.points.map(
  (p) =>
    `| ${p.count.toLocaleString('en')} | ${p.sort} | ${p.meanNeighbours.toFixed(1)} | ${p.gpuMsPerStep?.toFixed(2) ?? '-'} | ${p.usPerParticleStep.toFixed(3)} | ` +
    passes.map((l) => (p.perPassMs[l] !== undefined ? p.perPassMs[l].toFixed(2) : '')).join(' | ') +
    ' |',
);
const ratios = config.counts
  .map((n) => {
    const c = result.points.find((p) => p.count === n && p.sort === 'counting');
    const b = result.points.find((p) => p.count === n && p.sort === 'bitonic');
    return c && b && c.gpuMsPerStep && b.gpuMsPerStep ? `N = ${n.toLocaleString('en')}: ${(b.gpuMsPerStep / c.gpuMsPerStep).toFixed(2)}×` : null;
  })
  .filter((s) => s !== null);
const markdown = [
  `Step benchmark (${tag}) on **${result.adapter}**, ${browserVersion}, ${record.date.slice(0, 10)}; h = ${config.hOverSpacing} × spacing, voxels of h/${config.cellsPerH}${config.neighbourList ? '' : ', no neighbour list (forces walk the grid)'}, median of ≥ ${config.minSteps} steps, GPU timestamps.`,
  '',
  `| particles | sort | neighbours | ms/step | µs/particle-step | ${passes.join(' | ')} |`,
  `|---:|---|---:|---:|---:|${passes.map(() => '---:').join('|')}|`,
  ...rows,
  '',
  ratios.length > 0 ? `Bitonic / counting time per step: ${ratios.join(', ')}.` : '',
  ...abSummary(result.adapter),
].join('\n');

/** The before/after of each optimisation measured on this adapter (npm run bench:ab), as a table. */
function abSummary(adapter: string): string[] {
  const dir = new URL('./results/', import.meta.url);
  if (!existsSync(dir)) return [];
  const abs = readdirSync(dir)
    .filter((f) => f.startsWith('ab-') && f.endsWith('.json'))
    .map((f) => JSON.parse(readFileSync(new URL(f, dir), 'utf8')) as AbRecord)
    .filter((a) => a.adapter === adapter)
    .sort((a, b) => a.date.localeCompare(b.date));
  if (abs.length === 0) return [];
  const cell = (a: AbRecord, count: number) => {
    const s = a.summary.find((x) => x.count === count);
    if (!s) return '';
    // The pass that changed most, among those with at least 2 % of the step (tiny ones are noise).
    const total = Object.values(s.beforePassMs).reduce((x, y) => x + y, 0);
    const [pass, ratio] = Object.entries(s.passRatios).filter(([l]) => s.beforePassMs[l] >= 0.02 * total).sort((x, y) => Math.abs(Math.log(y[1])) - Math.abs(Math.log(x[1])))[0] ?? ['', 1];
    return `step ×${s.medianRatio.toFixed(2)}, ${pass} ×${ratio.toFixed(2)}`;
  };
  const counts = [...new Set(abs.flatMap((a) => a.summary.map((s) => s.count)))].sort((a, b) => a - b);
  return [
    '',
    'Before/after of the optimisations on this adapter (npm run bench:ab, bench/results/ab-*.md: median after/before ratio of alternating rounds, and the pass with ≥ 2 % of the step that changed most):',
    '',
    `| change | before → after | ${counts.map((c) => c.toLocaleString('en')).join(' | ')} |`,
    `|---|---|${counts.map(() => '---').join('|')}|`,
    ...abs.map((a) => `| ${a.name} (${a.date.slice(0, 10)}) | ${a.base} → ${a.after} | ${counts.map((c) => cell(a, c)).join(' | ')} |`),
  ];
}

mkdirSync(new URL('./results/', import.meta.url), { recursive: true });
const base = `step-${slug(tag)}-${slug(result.adapter)}`;
writeFileSync(new URL(`./results/${base}.json`, import.meta.url), JSON.stringify(record, null, 2) + '\n');
writeFileSync(new URL(`./results/${base}.md`, import.meta.url), markdown + '\n');
console.log(`\n${markdown}\n\nbench: wrote bench/results/${base}.json and .md in ${record.wallSeconds.toFixed(0)} s`);
// Dawn keeps the event loop alive after the device is gone.
if (node) process.exit(0);
