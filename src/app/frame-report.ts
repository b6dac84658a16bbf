import type { GpuProfiler, PassTiming } from '../gpu/profiler.ts';
import { pbfSettings, solverOf } from '../physics/parameters.ts';
import { cflNumber } from '../physics/timestep.ts';
import type { FluidStats } from '../sim/passes/stats.ts';
import type { AppCore } from './app-core.ts';
import { blowUpMessage, blowUpReason, halvedTimeStep } from './blow-up.ts';
import { cflAboveBound } from './cfl-warning.ts';

/** What a submitted frame left to read back. */
export interface SubmittedFrame {
  readonly frame: number;
  readonly frameMs: number;
  readonly steps: number;
  /** Whether the frame reduced the statistics. */
  readonly statsEncoded: boolean;
  /** The profiler that timed the frame, when the stats are shown (null: not timed). */
  readonly profiler: GpuProfiler | null;
}

/**
 * What a frame's readbacks say, once the GPU is done with it: its statistics checked for a blow-up
 * (and the blow-up handled), the run's clock, dt and speed advanced, the escape and dt-floor
 * warnings, and with the stats shown the FrameStats the overlay draws. Apart from the encoding
 * (src/app/frame-encoder.ts) because it runs later, on results, where the encoding only records.
 */
export async function reportFrame(core: AppCore, submitted: SubmittedFrame): Promise<void> {
  const { frame, frameMs, steps, statsEncoded, profiler } = submitted;
  const simulation = core.simulation;
  const run = core.run;
  const stepLabels = new Set(simulation.passLabels);
  const [timings, fluid] = await Promise.all([profiler ? profiler.collect() : Promise.resolve(null), statsEncoded ? simulation.readouts.collectStats() : Promise.resolve(null)]);
  if (core.destroyed) return;
  if (fluid) {
    run.fluid = fluid;
    if (guardCheck(core, frame, fluid)) return;
    run.simTime = fluid.step.time;
    if (fluid.step.dt > 0) run.dt = fluid.step.dt;
    run.speed.note(fluid.step.time);
    if (fluid.step.escaped > run.escapedReported) {
      run.escapedReported = fluid.step.escaped;
      core.warn({ key: 'escaped', message: `${fluid.step.escaped} particles got more than h out of the tank and were put back (a sign of an unstable step).` });
    }
    core.warn({
      key: 'dt-floor',
      message: fluid.step.limitedBy === 'minimum' ? 'The adaptive time step is at its floor of 1e-7 s: the simulation is barely advancing. Lower k or the viscosity.' : null,
    });
  }
  if (!profiler) return;
  const sum = (filter: (t: PassTiming) => boolean) => (timings ? timings.filter(filter).reduce((s, t) => s + t.ms, 0) : null);
  const p = core.setup.params;
  const last = run.fluid;
  const vmax = last?.maxSpeed;
  const dt = last?.step.dt ?? run.dt;
  const cfl = vmax !== undefined ? cflNumber(p, dt, vmax) : null;
  const solver = solverOf(p);
  core.events.emit('stats', {
    fps: frameMs > 0 ? 1000 / frameMs : 0,
    frameMs,
    stepMs: steps > 0 ? sum((t) => stepLabels.has(t.label)) : null,
    renderMs: sum((t) => !stepLabels.has(t.label)),
    passes: timings ?? [],
    particles: simulation.particleCount,
    stepsPerFrame: steps,
    simTime: run.simTime,
    dt,
    limitedBy: p.timeStepping === 'adaptive' ? (last?.step.limitedBy ?? null) : null,
    solver,
    solves: solver === 'dfsph' ? (last?.step.solves ?? null) : null,
    constraintIterations: solver === 'pbf' ? pbfSettings(p).iterations : null,
    speed: run.speed.speed,
    escaped: last?.step.escaped ?? 0,
    fluid: last,
    cfl,
    cflWarning: cfl !== null && cflAboveBound(cfl, p.timeStepping === 'adaptive'),
    validation: run.liveError,
  });
}

/**
 * Checks a frame's statistics for a blow-up and handles it as src/app/blow-up.ts says: the last good
 * checkpoint back, or with none a refill, either with dt halved. Returns true when it intervened.
 */
function guardCheck(core: AppCore, frame: number, fluid: FluidStats): boolean {
  const reason = blowUpReason(fluid, core.setup.params);
  const restore = core.run.guard.report(frame, reason !== null);
  if (restore === undefined || reason === null) return false;
  const dt = halvedTimeStep(core.values.dt);
  const at = fluid.step.time;
  core.inBackground(async () => {
    core.values = { ...core.values, dt };
    if (restore !== null && core.simulation.checkpoints.restore(restore)) {
      await core.updateParameters();
      core.run.guard.clear();
      core.warn({ key: 'unstable', message: blowUpMessage(reason, at, dt, 'restored') });
    } else {
      await core.refill();
      core.warn({ key: 'unstable', message: blowUpMessage(reason, at, dt, 'restarted') });
    }
    core.checkTimeStep();
    core.events.emit('change', { values: core.values, keys: ['dt'] });
  });
  return true;
}
