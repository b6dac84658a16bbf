/**
 * The step benchmark for a machine with a GPU but no browser, Vite or node_modules (the device
 * machine): Dawn (the `webgpu` package's dawn.node) on the machine's Vulkan driver, the same
 * simulation passes and the same runStepBenchmark as `npm run bench`. bench/device/build.mjs
 * bundles this file; bench/device/run.sh runs the bundle there.
 *
 *   node step.mjs <out.json> [counts, default 32768,262144,1048576]
 */
import { writeFileSync } from 'node:fs';
import { installWebGpuGlobals } from '../lib/webgpu-globals.ts';

const [out, countsArg] = process.argv.slice(2);
if (!out) throw new Error('usage: node step.mjs <out.json> [counts]');
// Loaded at run time from beside the bundle (dawn.node cannot be bundled; a computed specifier
// keeps the bundler off it).
const webgpuEntry = new URL('./webgpu/index.js', import.meta.url).href;
const userAgent = `Node ${process.version}, Dawn (webgpu package)`;
installWebGpuGlobals((await import(webgpuEntry)) as typeof import('webgpu'), userAgent);

// After the globals: the simulation modules read GPUBufferUsage when they load.
const { runStepBenchmark } = await import('../browser/step-bench.ts');
const counts = (countsArg ?? '32768,262144,1048576').split(',').map(Number);
console.log(`device bench: N = ${counts.join(', ')}, counting sort, h = 1.7 s`);
const result = await runStepBenchmark({ counts, sorts: ['counting'], index: 'slot-step', hOverSpacing: 1.7, cellsPerH: 2, neighbourList: true, warmupSteps: 10, minSteps: 20, maxSteps: 200, minMs: 1000 });
writeFileSync(out, JSON.stringify({ kind: 'step-benchmark', tag: 'device', date: new Date().toISOString(), browser: userAgent, ...result }, null, 2) + '\n');
for (const p of result.points) {
  const ms = p.gpuMsPerStep ?? p.wallMsPerStep;
  console.log(`device bench: N=${p.count}: ${ms.toFixed(3)} ms/step (wall ${p.wallMsPerStep.toFixed(3)}), ${(1000 / ms).toFixed(1)} steps/s, ${((1000 * p.count) / ms).toExponential(3)} particle-steps/s`);
}
process.exit(0);
