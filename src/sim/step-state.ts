import { STEP_STATE } from './uniforms.ts';
import { TIME_STEP_LIMITS, type TimeStepLimit } from '../physics/timestep.ts';

/** What the GPU keeps between steps, read back (StepState in shaders/common.wgsl). */
export interface StepStateReadback {
  readonly dt: number;
  readonly time: number;
  readonly steps: number;
  readonly escaped: number;
  readonly nonFinite: number;
  /** Which limit set the last dt (adaptive stepping). */
  readonly limitedBy: TimeStepLimit;
}

export function decodeStepState(bytes: ArrayBuffer): StepStateReadback {
  const view = new DataView(bytes);
  const f = (name: keyof typeof STEP_STATE.byName) => view.getFloat32(STEP_STATE.byName[name].offset, true);
  const u = (name: keyof typeof STEP_STATE.byName) => view.getUint32(STEP_STATE.byName[name].offset, true);
  return { dt: f('dt'), time: f('time'), steps: u('steps'), escaped: u('escaped'), nonFinite: u('nonFinite'), limitedBy: TIME_STEP_LIMITS[u('limitedBy')] ?? 'sound' };
}
