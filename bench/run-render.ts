/**
 * npm run bench:render [-- --counts 16384,65536 --width 1920 --height 1080 --iterations 0,30
 *                         --smoothing curvature-flow,narrow-range --settle 800 --tag before --gpu]
 *
 * Per-pass GPU time of rendering one frame, with and without fragment culling to the fluid's
 * screen rectangle. Writes bench/results/render-[<tag>-]<adapter>.json and .md.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { machineDescription, parseArgs, slug, withHeadlessPage } from './lib/headless.ts';
import type { RenderBenchConfig, RenderBenchPoint } from './browser/render-bench.ts';
import type { SmoothingMethod } from '../src/render/settings.ts';

const args = parseArgs(process.argv.slice(2));
const list = (key: string, fallback: string) => String(args.get(key) ?? fallback).split(',').map(Number);
const config: RenderBenchConfig = {
  counts: list('counts', '16384,65536'),
  width: Number(args.get('width') ?? 1920),
  height: Number(args.get('height') ?? 1080),
  iterations: list('iterations', '0,30'),
  smoothing: String(args.get('smoothing') ?? 'curvature-flow,narrow-range').split(',') as SmoothingMethod[],
  frames: Number(args.get('frames') ?? 3),
  settleSteps: Number(args.get('settle') ?? 800),
};
console.log(`bench: render benchmark ${config.width}×${config.height}, N = ${config.counts.join(', ')}, iterations ${config.iterations.join(', ')}`);
const MODULE = '/bench/browser/render-bench.ts';
const SETTLE_CHUNK = 50;
const { result, browserVersion } = await withHeadlessPage({ pagePath: '/scripts/headless/page.html', gpu: args.has('gpu') }, async (call, browserVersion) => {
  const points: RenderBenchPoint[] = [];
  let adapter = '';
  for (const count of config.counts) {
    const prepared = await call<{ adapter: string; particles: number }>(MODULE, 'prepareRenderScene', count);
    adapter = prepared.adapter;
    for (let done = 0; done < config.settleSteps; ) {
      done = await call<number>(MODULE, 'settleRenderScene', Math.min(SETTLE_CHUNK, config.settleSteps - done));
      process.stdout.write(`\rbench: N=${prepared.particles}: settling, ${done}/${config.settleSteps} steps   `);
    }
    process.stdout.write('\n');
    points.push(...(await call<RenderBenchPoint[]>(MODULE, 'measureRenderScene', config)));
  }
  await call(MODULE, 'closeRenderBenchmark', null);
  return { result: { adapter, points }, browserVersion };
});
const passes = [...new Set(result.points.flatMap((p) => Object.keys(p.perPassMs)))];
const rows = result.points.map(
  (p) => `| ${p.particles.toLocaleString('en')} | ${p.smoothing} | ${p.iterations} | ${p.cull ? 'on' : 'off'} | ${p.frameMs.toFixed(2)} | ${passes.map((l) => p.perPassMs[l]?.toFixed(2) ?? '').join(' | ')} |`,
);
const markdown = [
  `Render benchmark on **${result.adapter}**, ${browserVersion}, ${new Date().toISOString().slice(0, 10)}: dam break after ${config.settleSteps} steps (default render settings otherwise: the final view), ${config.width}×${config.height}, median of ${config.frames} frames.`,
  '',
  `| particles | smoothing | curvature iterations | cull to fluid | ms/frame | ${passes.join(' | ')} |`,
  `|---:|---|---:|---|---:|${passes.map(() => '---:').join('|')}|`,
  ...rows,
].join('\n');
mkdirSync(new URL('./results/', import.meta.url), { recursive: true });
const tag = args.get('tag');
const base = `render-${typeof tag === 'string' ? `${slug(tag)}-` : ''}${slug(result.adapter)}`;
writeFileSync(new URL(`./results/${base}.json`, import.meta.url), JSON.stringify({ kind: 'render-benchmark', date: new Date().toISOString(), adapter: result.adapter, browser: browserVersion, machine: machineDescription(), config, points: result.points }, null, 2) + '\n');
writeFileSync(new URL(`./results/${base}.md`, import.meta.url), markdown + '\n');
console.log(`\n${markdown}\n\nbench: wrote bench/results/${base}.json and .md`);
