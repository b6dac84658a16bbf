import { PARAMS } from '../params/schema.ts';
import { median } from '../validation/statistics.ts';

/**
 * A step should fit in a frame at 30 fps: slower than that the simulation cannot take even one
 * step per frame at that rate, and the scene crawls.
 */
export const STEP_BUDGET_MS = 1000 / 30;
/** Steps measured before judging (their median, so one slow frame does not decide). */
const SAMPLES = 5;

export interface ParticleSuggestion {
  readonly particles: number;
  readonly message: string;
}

/**
 * A smaller particle count for a device too slow for this one, from the measured GPU step times
 * [ms]: the step's cost grows about linearly with the count (the per-particle-step figures of the
 * docs/performance.md are flat within ~15 % from 4,096 to 262,144), so the count that fits
 * the budget is N · budget / t_step, rounded down to a power of two. undefined: not enough samples
 * yet; null: fast enough, or nothing smaller would fit.
 */
export function slowDeviceSuggestion(particles: number, stepTimes: readonly number[]): ParticleSuggestion | null | undefined {
  if (stepTimes.length < SAMPLES) return undefined;
  const stepMs = median(stepTimes.slice(-SAMPLES));
  if (stepMs <= STEP_BUDGET_MS) return null;
  const suggested = 2 ** Math.floor(Math.log2((particles * STEP_BUDGET_MS) / stepMs));
  if (suggested < PARAMS.particles.min || suggested >= particles) return null;
  const n = (x: number) => x.toLocaleString('en');
  return {
    particles: suggested,
    message: `This GPU takes ${stepMs.toFixed(0)} ms per step at ${n(particles)} particles, more than a frame at 30 fps: about ${n(suggested)} would keep one step per frame.`,
  };
}
