/**
 * npm run bench:ab -- --base <commit> [--after <commit>] [--counts 32768,262144] [--rounds 3] [--h 1.7] [--sort counting|bitonic] [--name label]
 * npm run bench:ab -- --without bench/ablations/<optimisation>.patch [...]
 *
 * Before/after of the step, measured in one sitting: the step benchmark (counting sort unless --sort) of a base
 * commit, checked out into a temporary git worktree, and of this working tree (or of --after, in
 * a second worktree). With --without, "before" is HEAD with the patch applied: the build without
 * one optimisation that was kept (an ablation), for optimisations that no commit isolates. The two
 * run alternately (A B, then B A, …) so that a drift of the host's speed falls on both sides. SwiftShader's speed
 * on a shared host moves by tens of per cent within minutes, so each round's after/before ratio
 * (runs seconds apart) is the figure, and the median of the rounds' ratios is the result.
 * Writes bench/results/ab-<name>-<adapter>.json and .md.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { machineDescription, parseArgs, slug } from './lib/headless.ts';
import type { StepBenchPoint } from './browser/step-bench.ts';
import type { AbRecord, AbSummary } from './lib/ab-record.ts';
import { median } from '../src/validation/statistics.ts';

const args = parseArgs(process.argv.slice(2));
const ablation = args.get('without');
const base = typeof ablation === 'string' ? 'HEAD' : args.get('base');
if (typeof base !== 'string') throw new Error('bench:ab needs --base <commit> or --without <patch>');
const counts = String(args.get('counts') ?? '32768,262144').split(',').map(Number);
const rounds = Number(args.get('rounds') ?? 3);
const hOverSpacing = String(args.get('h') ?? 1.7);
const sort = String(args.get('sort') ?? 'counting');
const repo = new URL('..', import.meta.url).pathname;

const git = (...a: string[]) => {
  const r = spawnSync('git', a, { cwd: repo, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`git ${a.join(' ')}: ${r.stderr}`);
  return r.stdout.trim();
};
const afterArg = args.get('after');
const baseCommit = `${git('rev-parse', '--short', base)}${typeof ablation === 'string' ? ` without ${ablation}` : ''}`;
const afterLabel =
  typeof afterArg === 'string'
    ? git('rev-parse', '--short', afterArg)
    : // Results, docs and the README do not change what is measured.
      `${git('rev-parse', '--short', 'HEAD')}${git('status', '--porcelain', '--untracked-files=no', '--', '.', ':!bench/results', ':!docs', ':!README.md') !== '' ? ' + working tree' : ''}`;
const name = String(args.get('name') ?? (typeof ablation === 'string' ? ablation.replace(/^.*\//, '').replace(/\.patch$/, '') : `${baseCommit}-vs-${afterLabel}`));

/** A detached worktree of `commit` that shares this checkout's node_modules. */
function worktreeOf(commit: string): string {
  const dir = mkdtempSync(join(tmpdir(), 'sph-ab-'));
  git('worktree', 'add', '--detach', dir, commit);
  symlinkSync(join(repo, 'node_modules'), join(dir, 'node_modules'));
  return dir;
}

interface Run {
  side: 'before' | 'after';
  round: number;
  count: number;
  point: StepBenchPoint;
  adapter: string;
  date: string;
}

/** One step benchmark in `dir`; returns its single point. */
function benchIn(dir: string, count: number): { point: StepBenchPoint; adapter: string; date: string } {
  const tag = 'ab-scratch';
  const r = spawnSync('npx', ['tsx', 'bench/run-step.ts', '--counts', String(count), '--sorts', sort, '--h', hOverSpacing, '--tag', tag], {
    cwd: dir,
    encoding: 'utf8',
  });
  if (r.status !== 0) throw new Error(`bench in ${dir} failed:\n${r.stdout}\n${r.stderr}`);
  const results = join(dir, 'bench', 'results');
  const file = readdirSync(results).find((f) => f.startsWith(`step-${tag}-`) && f.endsWith('.json'));
  if (!file) throw new Error(`bench in ${dir} wrote no results`);
  const record = JSON.parse(readFileSync(join(results, file), 'utf8')) as { points: StepBenchPoint[]; adapter: string; date: string };
  for (const f of readdirSync(results).filter((f) => f.startsWith(`step-${tag}-`))) rmSync(join(results, f));
  return { point: record.points[0], adapter: record.adapter, date: record.date };
}

const runs: Run[] = [];
const started = Date.now();
const worktrees: string[] = [];
try {
  const beforeDir = worktreeOf(base);
  worktrees.push(beforeDir);
  if (typeof ablation === 'string') {
    const r = spawnSync('git', ['apply', join(repo, ablation)], { cwd: beforeDir, encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`${ablation} does not apply to HEAD: ${r.stderr}`);
  }
  const afterDir = typeof afterArg === 'string' ? worktreeOf(afterArg) : repo;
  if (afterDir !== repo) worktrees.push(afterDir);
  for (let round = 1; round <= rounds; round++) {
    for (const count of counts) {
      // A B in odd rounds, B A in even ones.
      const order: Run['side'][] = round % 2 === 1 ? ['before', 'after'] : ['after', 'before'];
      for (const side of order) {
        const measured = benchIn(side === 'before' ? beforeDir : afterDir, count);
        runs.push({ side, round, count, ...measured });
        console.log(`bench:ab: round ${round}/${rounds}, N = ${count.toLocaleString('en')}, ${side} (${side === 'before' ? baseCommit : afterLabel}): ${measured.point.gpuMsPerStep?.toFixed(2)} ms/step, ${measured.point.usPerParticleStep.toFixed(3)} µs/particle-step`);
      }
    }
  }
} finally {
  for (const dir of worktrees) git('worktree', 'remove', '--force', dir);
}

const find = (side: Run['side'], round: number, count: number) => runs.find((r) => r.side === side && r.round === round && r.count === count)!.point;
const ms = (p: StepBenchPoint) => p.gpuMsPerStep ?? p.wallMsPerStep;
const passes = [...new Set(runs.flatMap((r) => Object.keys(r.point.perPassMs)))];

const summary: AbSummary[] = counts.map((count) => {
  const pairs = Array.from({ length: rounds }, (_, i) => ({ before: find('before', i + 1, count), after: find('after', i + 1, count) }));
  const ratios = pairs.map((p) => ms(p.after) / ms(p.before));
  const passRatios = Object.fromEntries(
    passes
      .filter((l) => pairs.every((p) => p.before.perPassMs[l] !== undefined && p.after.perPassMs[l] !== undefined))
      .map((l) => [l, median(pairs.map((p) => p.after.perPassMs[l] / p.before.perPassMs[l]))]),
  );
  return {
    count,
    beforeUs: median(pairs.map((p) => p.before.usPerParticleStep)),
    afterUs: median(pairs.map((p) => p.after.usPerParticleStep)),
    ratios,
    medianRatio: median(ratios),
    passRatios,
    beforePassMs: Object.fromEntries(passes.map((l) => [l, median(pairs.map((p) => p.before.perPassMs[l] ?? 0))])),
    afterPassMs: Object.fromEntries(passes.map((l) => [l, median(pairs.map((p) => p.after.perPassMs[l] ?? 0))])),
  };
});

const adapter = runs[0].adapter;
const record = {
  kind: 'step-ab',
  name,
  date: new Date().toISOString(),
  base: baseCommit,
  after: afterLabel,
  adapter,
  machine: machineDescription(),
  hOverSpacing: Number(hOverSpacing),
  sort,
  rounds,
  summary,
  runs,
  wallSeconds: (Date.now() - started) / 1000,
} satisfies AbRecord & Record<string, unknown>;
const f2 = (x: number) => x.toFixed(2);
const markdown = [
  `Before/after of the step (${name}) on **${adapter}**, ${record.date.slice(0, 10)}: before = ${baseCommit}, after = ${record.after}; ${sort} sort, h = ${hOverSpacing} × spacing, ${rounds} rounds run alternately (A B, B A, …), each run the median of ≥ 5 steps (GPU timestamps). The ratio is after/before per round, runs seconds apart; its median is the result.`,
  '',
  `| particles | before µs/particle-step | after µs/particle-step | after/before per round | median ratio |`,
  `|---:|---:|---:|---|---:|`,
  ...summary.map((s) => `| ${s.count.toLocaleString('en')} | ${s.beforeUs.toFixed(3)} | ${s.afterUs.toFixed(3)} | ${s.ratios.map(f2).join(', ')} | ${f2(s.medianRatio)} |`),
  '',
  'Per pass: median ms before → after (median of the rounds\' after/before ratios).',
  '',
  `| particles | ${passes.join(' | ')} |`,
  `|---:|${passes.map(() => '---').join('|')}|`,
  ...summary.map(
    (s) =>
      `| ${s.count.toLocaleString('en')} | ` +
      passes.map((l) => (s.passRatios[l] !== undefined ? `${f2(s.beforePassMs[l])} → ${f2(s.afterPassMs[l])} (${f2(s.passRatios[l])})` : '')).join(' | ') +
      ' |',
  ),
].join('\n');
const out = `ab-${slug(name)}-${slug(adapter)}`;
writeFileSync(new URL(`./results/${out}.json`, import.meta.url), JSON.stringify(record, null, 2) + '\n');
writeFileSync(new URL(`./results/${out}.md`, import.meta.url), markdown + '\n');
console.log(`\n${markdown}\n\nbench:ab: wrote bench/results/${out}.json and .md in ${record.wallSeconds.toFixed(0)} s`);
