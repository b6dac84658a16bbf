import { GpuProfiler } from '../gpu/profiler.ts';
import type { ParamValues } from '../params/schema.ts';
import { buildScene, sceneDefaults } from '../scenes/setup.ts';
import { Simulation } from '../sim/simulation.ts';
import { solverOfSetting, type RunSetting, type ValidationCase } from './plan.ts';
import { columnPeriod, compareWithExperiment, hydrostaticError, runSurgeFront, stillDepth, surgeFront, type HydrostaticError, type ParticleSample } from './metrics.ts';
import { median } from './statistics.ts';
import { blowUpSpeed } from '../physics/timestep.ts';
import { readSolverPressure, readState } from '../sim/probe.ts';

/**
 * The accuracy/cost sweep of the report (npm run report, bench.html): each run simulates one
 * validation case at one setting and returns one point (error, cost). DOM-free.
 */
export interface RunResult {
  readonly setting: RunSetting;
  readonly particles: number;
  /** False when the run blew up (NaN, or faster than 10× the speed of sound): no error then. */
  readonly stable: boolean;
  /** The case's error: RMS of Z − Z_exp (dam break), relative L2 of the pressure profile (hydrostatic). */
  readonly error: number | null;
  readonly details: Readonly<Record<string, number>>;
  /** The dam break's front over time (for the convergence study). */
  readonly curve: { t: number; x: number }[];
  readonly simTime: number;
  readonly steps: number;
  /** Wall time of the steps (readbacks excluded) per simulated second [s/s]. */
  readonly wallPerSimSecond: number;
  /** Median GPU time of a step from timestamp queries [ms] (null without them). */
  readonly gpuMsPerStep: number | null;
  readonly particleStepsPerSecond: number;
  /** Steps per simulated second. */
  readonly stepsPerSimSecond: number;
  /** DFSPH: the solves' mean corrections per step over the run (null with WCSPH). */
  readonly iterationsPerStep: { readonly divergence: number; readonly density: number } | null;
}

/** Physical settings shared by every run: water's viscosity, the default stabilisation. */
const COMMON: Partial<ParamValues> = { viscosity: 0.001, av: 0.02, walls: 'ghost', clamp: true, restitution: 0.3, h: 2 };

/** Simulated time of each case: the dam break to T = 3.4 (past the last measured point), the tank until settled. */
export const CASE_DURATION: Record<ValidationCase, number> = { 'dam-break': 0.18, hydrostatic: 0.4 };

/**
 * Per case: the tank is judged in its steady state, which a larger viscosity reaches sooner (the
 * steady state does not depend on μ); the dam break runs with water's.
 */
const CASE_SETTINGS: Record<ValidationCase, Partial<ParamValues>> = { 'dam-break': {}, hydrostatic: { viscosity: 0.5 } };



export async function runValidation(device: GPUDevice, setting: RunSetting, progress?: (fraction: number) => void): Promise<RunResult> {
  const values: ParamValues = {
    ...sceneDefaults(setting.case, solverOfSetting(setting)),
    ...COMMON,
    particles: setting.particles,
    k: setting.k,
    adaptive: setting.dt === 'adaptive',
    dt: setting.dt === 'adaptive' ? (setting.maxDt ?? 1 / 30) : setting.dt,
    sort: setting.sort,
    ...CASE_SETTINGS[setting.case],
    ...setting.overrides,
  };
  const setup = buildScene(setting.case, values);
  const p = setup.params;
  const sim = await Simulation.create(device, { params: p, positions: setup.positions, sort: setting.sort });
  const profiler = new GpuProfiler(device);
  const duration = CASE_DURATION[setting.case];
  const g = Math.hypot(...p.gravity);
  const depth = stillDepth(p, sim.particleCount, sim.derived.particleMass);
  // The tank is sampled 20 times per period of its slowest acoustic mode over the last two periods
  // (or the second half of the run, if shorter), which averages its ringing out.
  const period = columnPeriod(depth, p.stiffness);
  const averageFrom = Math.max(duration / 2, duration - 2 * period);
  const sampleEvery = setting.case === 'dam-break' ? 0.004 : period / 20;
  const tankSamples: ParticleSample[] = [];
  const speedLimit = blowUpSpeed(p);
  const curve: { t: number; x: number }[] = [];
  const gpuTimes: number[] = [];
  let wall = 0, steps = 0, time = 0, stable = true;
  let state = await readState(sim);
  curve.push({ t: 0, x: surgeFront({ ...state, stride: 4, density: setup.positions.map(() => p.restDensity) }, p.restDensity) });
  while (time < duration && stable) {
    // Steps in chunks whose size follows the current dt, each chunk timed on its own.
    const chunk = Math.max(1, Math.min(400, Math.ceil(sampleEvery / Math.max(state.step.dt, 1e-7))));
    if (gpuTimes.length < 5 && profiler.enabled) {
      profiler.begin();
      sim.step(1, profiler);
      const t = await profiler.collect();
      if (t) gpuTimes.push(t.reduce((s, x) => s + x.ms, 0));
      steps++;
    }
    await device.queue.onSubmittedWorkDone();
    const start = performance.now();
    sim.step(chunk);
    await device.queue.onSubmittedWorkDone();
    wall += (performance.now() - start) / 1000;
    steps += chunk;
    state = await readState(sim);
    time = state.step.time;
    let maxSpeed = 0, finite = true;
    for (let i = 0; i < state.count; i++) {
      const v = Math.hypot(state.velocities[4 * i], state.velocities[4 * i + 1], state.velocities[4 * i + 2]);
      if (!Number.isFinite(v) || !Number.isFinite(state.positions[4 * i])) finite = false;
      else maxSpeed = Math.max(maxSpeed, v);
    }
    stable = finite && maxSpeed < speedLimit && state.step.nonFinite === 0;
    if (setting.case === 'dam-break') curve.push({ t: time, x: runSurgeFront({ ...state, stride: 4 }, p, time) });
    else if (time >= averageFrom) tankSamples.push({ ...state, stride: 4, pressure: await readSolverPressure(sim) });
    progress?.(Math.min(1, time / duration));
  }
  let error: number | null = null;
  let details: Record<string, number> = {};
  if (stable && setting.case === 'dam-break') {
    // The primary error shifts the simulated time by +0.175 in T for the gate release, as published
    // comparisons do (the gate of the experiment takes time to open; the simulation's column is
    // free at t = 0, and runs ahead by about that much). The unshifted error is kept as well.
    const shifted = compareWithExperiment(curve, g);
    const unshifted = compareWithExperiment(curve, g, { shift: 0 });
    error = shifted.rms;
    details = { rmsZ: shifted.rms, rmsZUnshifted: unshifted.rms, points: shifted.points };
  } else if (stable) {
    const e: HydrostaticError = hydrostaticError(tankSamples, p, depth);
    error = e.pressureL2;
    details = {
      pressureL2: e.pressureL2,
      pressureL2PerParticle: e.pressureL2PerParticle,
      gradientRatio: e.gradientRatio,
      densityMax: e.densityMax,
      densityMean: e.densityMean,
      meanSpeed: e.meanSpeed,
      samples: e.samples,
      depth,
      period,
    };
  }
  const result: RunResult = {
    setting,
    particles: sim.particleCount,
    stable,
    error,
    details,
    curve,
    simTime: time,
    steps,
    wallPerSimSecond: time > 0 ? wall / time : NaN,
    gpuMsPerStep: gpuTimes.length ? median(gpuTimes) : null,
    particleStepsPerSecond: wall > 0 ? (sim.particleCount * steps) / wall : 0,
    stepsPerSimSecond: time > 0 ? state.step.steps / time : NaN,
    iterationsPerStep:
      p.solver === 'dfsph' && state.step.steps > 0
        ? { divergence: state.step.solves.divergence.totalIterations / state.step.steps, density: state.step.solves.density.totalIterations / state.step.steps }
        : null,
  };
  profiler.destroy();
  sim.destroy();
  return result;
}

export { planSettings, type RunSetting, type SweepPlan, type ValidationCase } from './plan.ts';
