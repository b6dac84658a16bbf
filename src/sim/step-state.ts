import { STEP_STATE } from './uniforms.ts';
import { TIME_STEP_LIMITS, type TimeStepLimit } from '../physics/timestep.ts';

/** What the GPU keeps between steps, read back (StepState in shaders/common.wgsl). */
export interface StepStateReadback {
  readonly dt: number;
  readonly time: number;
  readonly steps: number;
  readonly escaped: number;
  /** Fluid centres that steps left inside a body and put back on its surface, summed over all steps. */
  readonly insideBodies: number;
  readonly nonFinite: number;
  /** Which limit set the last dt (adaptive stepping). */
  readonly limitedBy: TimeStepLimit;
  /** DFSPH's solves in the last step, and their corrections summed over all steps (zero with WCSPH). */
  readonly solves: {
    readonly divergence: SolveStats;
    readonly density: SolveStats;
  };
}

export interface SolveStats {
  /** Corrections applied in the last step. */
  readonly iterations: number;
  /** The mean error the last step's solve ended at. */
  readonly error: number;
  /** Corrections summed over all steps since the reset. */
  readonly totalIterations: number;
  /** Steps since the reset whose solve the encoded iteration limit stopped above its tolerance. */
  readonly unconvergedSteps: number;
}

export function decodeStepState(bytes: ArrayBuffer): StepStateReadback {
  const view = new DataView(bytes);
  const f = (name: string) => view.getFloat32(STEP_STATE.field(name).offset, true);
  const u = (name: string) => view.getUint32(STEP_STATE.field(name).offset, true);
  return {
    dt: f('dt'),
    time: f('time'),
    steps: u('steps'),
    escaped: u('escaped'),
    insideBodies: u('insideBodies'),
    nonFinite: u('nonFinite'),
    limitedBy: TIME_STEP_LIMITS[u('limitedBy')] ?? 'sound',
    solves: {
      divergence: { iterations: u('divergenceIterations'), error: f('divergenceError'), totalIterations: u('divergenceIterationsTotal'), unconvergedSteps: u('divergenceUnconverged') },
      density: { iterations: u('densityIterations'), error: f('densityError'), totalIterations: u('densityIterationsTotal'), unconvergedSteps: u('densityUnconverged') },
    },
  };
}
