/**
 * npm run bench:pruning [-- --particles 16384 --width 960 --height 540 --gpu]
 *
 * What leaving out the unused features saves, per scene: GPU ms per step and per frame (step plus
 * rendering) with the pruning on and off. Writes bench/results/pruning-<adapter>.json and .md.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { machineDescription, parseArgs, runInHeadlessPage, slug } from './lib/headless.ts';
import type { PruningPoint } from './browser/pruning-bench.ts';

const args = parseArgs(process.argv.slice(2));
const config = {
  particles: Number(args.get('particles') ?? 16384),
  width: Number(args.get('width') ?? 960),
  height: Number(args.get('height') ?? 540),
  samples: Number(args.get('samples') ?? 15),
};
console.log(`bench: pruning, ${config.particles} particles per scene, ${config.width}×${config.height}`);
const { result, browserVersion } = await runInHeadlessPage<{ adapter: string; points: PruningPoint[] }>({
  pagePath: '/scripts/headless/page.html',
  modulePath: '/bench/browser/pruning-bench.ts',
  exportName: 'runPruningBenchmark',
  arg: config,
  gpu: args.has('gpu'),
});
const cases = [...new Set(result.points.map((p) => p.label))];
const rows = cases.map((s) => {
  const on = result.points.find((p) => p.label === s && p.prune)!;
  const off = result.points.find((p) => p.label === s && !p.prune)!;
  const saving = (a: number, b: number) => `${(100 * (1 - a / b)).toFixed(0)} %`;
  return `| ${s} | ${on.particles.toLocaleString('en')} | ${off.stepMs.toFixed(2)} | ${on.stepMs.toFixed(2)} | ${saving(on.stepMs, off.stepMs)} | ${off.frameMs.toFixed(2)} | ${on.frameMs.toFixed(2)} | ${saving(on.frameMs, off.frameMs)} |`;
});
const markdown = [
  `Pruning benchmark on **${result.adapter}**, ${browserVersion}, ${new Date().toISOString().slice(0, 10)}: each scene at its defaults and one lean setup, ${config.width}×${config.height}, median of ${config.samples} frames per build, the two builds sampled alternately (GPU timestamps).`,
  '',
  '| case | particles | step, full [ms] | step, pruned [ms] | saved | frame, full [ms] | frame, pruned [ms] | saved |',
  '|---|---:|---:|---:|---:|---:|---:|---:|',
  ...rows,
].join('\n');
mkdirSync(new URL('./results/', import.meta.url), { recursive: true });
const base = `pruning-${slug(result.adapter)}`;
writeFileSync(new URL(`./results/${base}.json`, import.meta.url), JSON.stringify({ kind: 'pruning-benchmark', date: new Date().toISOString(), adapter: result.adapter, browser: browserVersion, machine: machineDescription(), config, points: result.points }, null, 2) + '\n');
writeFileSync(new URL(`./results/${base}.md`, import.meta.url), markdown + '\n');
console.log(`\n${markdown}\n\nbench: wrote bench/results/${base}.json and .md`);
