import type { SphParameters } from '../physics/parameters.ts';
import { initialTimeStep } from '../physics/timestep.ts';
import type { FluidStats } from '../sim/passes/stats.ts';
import { LiveValidation, type LiveError } from './live-validation.ts';
import { LiveSeries } from './live-series.ts';
import { SpeedMeter } from './speed-meter.ts';
import { StabilityGuard } from './stability-guard.ts';

/**
 * What the current run has learnt from the GPU since it started: its clock and dt, the last
 * statistics and live error read back, the blow-up checkpoints, the speed, the escapes already
 * reported. All of it belongs to one run, so one method forgets it all when the fluid is refilled
 * (no reset can leave a piece of the old run behind).
 */
export class RunState {
  /** Counts restarts: a readback from before the last one is of another scene or run. */
  generation = 0;
  /** Simulated time [s] (the GPU's clock). */
  simTime = 0;
  /** dt [s]: the GPU's last, or until it reports one, the one expected (see expect). */
  dt: number;
  fluid: FluidStats | null = null;
  liveError: LiveError | null = null;
  escapedReported = 0;
  readonly live = new LiveValidation();
  /** The live validation's readings of this run (its CSV). */
  readonly series = new LiveSeries();
  readonly guard = new StabilityGuard();
  readonly speed = new SpeedMeter();

  constructor(params: SphParameters) {
    this.dt = expectedDt(params);
  }

  /** New parameters: dt is what they give until the GPU reports one. */
  expect(params: SphParameters): void {
    this.dt = expectedDt(params);
  }

  /** A new run, with `params`: everything learnt of the last one is forgotten. */
  restart(params: SphParameters): void {
    this.generation++;
    this.simTime = 0;
    this.fluid = null;
    this.liveError = null;
    this.live.reset();
    this.series.clear();
    this.guard.clear();
    this.speed.clear();
    this.escapedReported = 0;
    this.expect(params);
  }
}

/** dt before the GPU reports one: the fixed dt, or the adaptive first step. */
function expectedDt(p: SphParameters): number {
  return p.timeStepping === 'fixed' ? p.timeStep : initialTimeStep(p);
}
