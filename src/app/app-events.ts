import type { PassTiming } from '../gpu/profiler.ts';
import type { ParamKey, ParamValues } from '../params/schema.ts';
import type { RenderSettings } from '../render/settings.ts';
import type { FluidStats } from '../sim/passes/stats.ts';
import type { Inspection } from '../sim/simulation.ts';
import type { StepStateReadback } from '../sim/step-state.ts';
import type { Solver } from '../physics/solvers.ts';
import type { TimeStepLimit } from '../physics/timestep.ts';
import type { PassRun } from './pass-stepper.ts';
import type { LiveError } from './live-validation.ts';

/** What a FluidApp reports to the page, the element and the API (src/app/fluid-app.ts emits them). */

/** What the stats overlay shows, once per frame whose GPU results have come back. */
export interface FrameStats {
  readonly fps: number;
  /** Wall time between frames [ms]. */
  readonly frameMs: number;
  /** GPU time of one simulation step [ms] (null without timestamp queries). */
  readonly stepMs: number | null;
  /** GPU time of the frame's rendering [ms]. */
  readonly renderMs: number | null;
  readonly passes: readonly PassTiming[];
  readonly particles: number;
  readonly stepsPerFrame: number;
  /** Simulated time since the last reset [s] (the GPU's clock). */
  readonly simTime: number;
  /** The current dt [s] and, with adaptive stepping, which limit set it. */
  readonly dt: number;
  readonly limitedBy: TimeStepLimit | null;
  /** The pressure solver, and with DFSPH its solves in the last step read back. */
  readonly solver: Solver;
  readonly solves: StepStateReadback['solves'] | null;
  /** With PBF: its constraint iterations a step (fixed). */
  readonly constraintIterations: number | null;
  /** Simulated seconds per wall second over the last frames (1: real time). */
  readonly speed: number;
  /** Particles put back after getting more than h out of the box since the last reset. */
  readonly escaped: number;
  readonly fluid: FluidStats | null;
  /** CFL number dt·(c + |v|max)/h of the current dt, c = √k. */
  readonly cfl: number | null;
  /** Whether that CFL number is flagged (a fixed dt above the bound, an adaptive one beyond it by more than rounding). */
  readonly cflWarning: boolean;
  /** The scene's error against its reference (dam break, hydrostatic tank), when it has one. */
  readonly validation: LiveError | null;
}

/** A warning that stays until the condition is gone (message null clears it). */
export interface AppWarning {
  readonly key: 'cfl' | 'unstable' | 'escaped' | 'dt-floor' | 'readback' | 'inspect';
  readonly message: string | null;
}

export interface FluidAppEvents {
  stats: FrameStats;
  change: { values: ParamValues; keys: ParamKey[] };
  error: { message: string; error?: unknown };
  warning: AppWarning;
  reset: { particles: number };
  /** The renderer's settings changed without a parameter change (the pipeline mode's views). */
  render: Readonly<RenderSettings>;
  /** A pass run by stepPass(): its label, its place in the step, and the step's passes. */
  pass: PassRun;
  /** The inspected particle's values of the last step (null: not found yet, e.g. before the first step). */
  inspection: Inspection | null;
}
