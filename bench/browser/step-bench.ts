/**
 * The step benchmark, run in a page (headless by `npm run bench`): median GPU time per step and per
 * pass from timestamp queries, and wall time per step, for each particle count and sort path.
 */
import { acquireGpu, adapterLabel, type AdapterDescription } from '../../src/gpu/device.ts';
import { GpuProfiler, timeSubmission } from '../../src/gpu/profiler.ts';
import { fillBoxes } from '../../src/physics/fill.ts';
import { deriveConstants } from '../../src/physics/parameters.ts';
import { findNeighbors } from '../../src/reference/neighbors.ts';
import { Simulation, type IndexMethod, type SortMethod } from '../../src/sim/simulation.ts';
import { benchBlock } from './blocks.ts';
import { median } from '../../src/validation/statistics.ts';

export interface StepBenchConfig {
  counts: number[];
  sorts: SortMethod[];
  /** The bitonic path's voxel index (src/sim/passes/grid-index.ts). */
  index: IndexMethod;
  hOverSpacing: number;
  /** Voxels per h of the GPU grid (1, 2 or 3). */
  cellsPerH: 1 | 2 | 3;
  /** The force pass over the density pass's neighbour list (true), or walking the grid (false). */
  neighbourList: boolean;
  warmupSteps: number;
  /** Timed steps: at least minSteps, and more until minMs of GPU time is covered (at most maxSteps). */
  minSteps: number;
  maxSteps: number;
  minMs: number;
}

export interface StepBenchPoint {
  count: number;
  sort: SortMethod;
  hOverSpacing: number;
  cellCount: number;
  meanNeighbours: number;
  steps: number;
  /** Median over steps of the summed pass times [ms] (GPU timestamps), null without timestamps. */
  gpuMsPerStep: number | null;
  /** Median per pass [ms]. */
  perPassMs: Record<string, number>;
  /** Wall time per step, steps submitted back to back [ms]. */
  wallMsPerStep: number;
  /** gpuMsPerStep (or wall) / count, in microseconds. */
  usPerParticleStep: number;
}

export interface StepBenchResult {
  adapter: string;
  adapterDescription: AdapterDescription;
  userAgent: string;
  timestamps: boolean;
  config: StepBenchConfig;
  points: StepBenchPoint[];
}

function meanNeighbourCount(positions: Float32Array, params: ReturnType<typeof benchBlock>['params']): number {
  const lists = findNeighbors(Float64Array.from(positions), positions.length / 3, deriveConstants(params).grid, params.smoothingRadius);
  return (lists.indices.length - positions.length / 3) / (positions.length / 3); // self excluded
}

export async function runStepBenchmark(config: StepBenchConfig): Promise<StepBenchResult> {
  const gpu = await acquireGpu(navigator.gpu);
  const { device } = gpu;
  // A validation error makes a step a no-op that times as ~0 ms: the run must fail instead.
  const gpuErrors: string[] = [];
  device.addEventListener('uncapturederror', (e) => gpuErrors.push((e as GPUUncapturedErrorEvent).error.message));
  const profiler = new GpuProfiler(device);
  const points: StepBenchPoint[] = [];
  for (const count of config.counts) {
    const { params, fluid } = benchBlock(count, config.hOverSpacing);
    const positions = fillBoxes(fluid, params.particleSpacing, 7);
    const meanNeighbours = meanNeighbourCount(positions, params);
    for (const sort of config.sorts) {
      const sim = await Simulation.create(device, { params, positions, sort, index: config.index, cellsPerH: config.cellsPerH, neighbourList: config.neighbourList });
      console.log(`bench: N=${count} ${sort}: warm-up ${config.warmupSteps} steps`);
      sim.step(config.warmupSteps);
      await device.queue.onSubmittedWorkDone();
      const stepTimes: number[] = [];
      const perPass = new Map<string, number[]>();
      let covered = 0;
      while (stepTimes.length < config.maxSteps && (stepTimes.length < config.minSteps || covered < config.minMs)) {
        profiler.begin();
        sim.step(1, profiler);
        const timings = await profiler.collect();
        if (!timings) break;
        const total = timings.reduce((s, t) => s + t.ms, 0);
        stepTimes.push(total);
        covered += total;
        for (const t of timings) perPass.set(t.label, [...(perPass.get(t.label) ?? []), t.ms]);
      }
      const wallSteps = Math.max(config.minSteps, Math.min(config.maxSteps, stepTimes.length));
      const wall = await timeSubmission(device, () => sim.step(wallSteps));
      const gpuMsPerStep = stepTimes.length > 0 ? median(stepTimes) : null;
      const point: StepBenchPoint = {
        count,
        sort,
        hOverSpacing: config.hOverSpacing,
        cellCount: sim.gridSpec.cellCount,
        meanNeighbours,
        steps: stepTimes.length,
        gpuMsPerStep,
        perPassMs: Object.fromEntries([...perPass].map(([label, ms]) => [label, median(ms)])),
        wallMsPerStep: wall / wallSteps,
        usPerParticleStep: (1000 * (gpuMsPerStep ?? wall / wallSteps)) / count,
      };
      if (gpuErrors.length > 0) throw new Error(`bench: N=${count} ${sort}: WebGPU errors: ${gpuErrors.slice(0, 3).join('; ')}`);
      points.push(point);
      console.log(
        `bench: N=${count} ${sort}: ${gpuMsPerStep?.toFixed(2) ?? '-'} ms/step GPU, ${point.wallMsPerStep.toFixed(2)} ms/step wall, ` +
          `${point.usPerParticleStep.toFixed(3)} µs/particle-step (${stepTimes.length} steps, ${meanNeighbours.toFixed(1)} neighbours)`,
      );
      sim.destroy();
    }
  }
  profiler.destroy();
  device.destroy();
  return {
    adapter: adapterLabel(gpu.adapterDescription),
    adapterDescription: gpu.adapterDescription,
    userAgent: navigator.userAgent,
    timestamps: gpu.hasTimestamps,
    config,
    points,
  };
}
