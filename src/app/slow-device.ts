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
 * The fewest particles the offer goes down to: below it a scene is a few layers of spheres, not a
 * fluid worth watching, so a device too slow even for this many is offered this many.
 */
export const FEWEST_OFFERED = 4096;

/**
 * A smaller particle count for a device too slow for this one, from the measured GPU step times
 * [ms]: the step's cost grows about linearly with the count (the per-particle-step figures of the
 * docs/performance.md are flat within ~15 % from 4,096 to 262,144), so the count that fits
 * the budget is N · budget / t_step, rounded down to a power of two, and never under
 * FEWEST_OFFERED. undefined: not enough samples yet; null: fast enough, or nothing smaller to offer.
 */
export function slowDeviceSuggestion(particles: number, stepTimes: readonly number[]): ParticleSuggestion | null | undefined {
  if (stepTimes.length < SAMPLES) return undefined;
  const stepMs = median(stepTimes.slice(-SAMPLES));
  if (stepMs <= STEP_BUDGET_MS) return null;
  const fits = 2 ** Math.floor(Math.log2((particles * STEP_BUDGET_MS) / stepMs));
  const suggested = Math.max(fits, FEWEST_OFFERED, PARAMS.particles.min);
  if (suggested >= particles) return null;
  const n = (x: number) => x.toLocaleString('en');
  const measured = `This GPU takes ${stepMs.toFixed(0)} ms per step at ${n(particles)} particles, more than a frame at 30 fps`;
  return {
    particles: suggested,
    message:
      fits >= suggested
        ? `${measured}: about ${n(suggested)} would keep one step per frame.`
        : `${measured}: ${n(suggested)}, the fewest offered, would take about ${((stepMs * suggested) / particles).toFixed(0)} ms.`,
  };
}
