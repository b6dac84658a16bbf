import { PARAMS } from '../params/schema.ts';
import { formatNumber } from '../params/format.ts';
import type { SphParameters } from '../physics/parameters.ts';
import { blowUpSpeed } from '../physics/timestep.ts';
import type { FluidStats } from '../sim/passes/stats.ts';

/**
 * The blow-up policy: what counts as a blown-up state and what is done about it. A state with
 * NaN/Inf, or particles faster than ten times the speed of sound, the free-fall speed across the
 * tank and the push's speed (src/physics/timestep.ts, blowUpSpeed: an explicit step past its
 * stability limit gets there long before it overflows, since the walls keep every particle in the
 * box), is replaced by the last good checkpoint (src/app/stability-guard.ts) with dt halved — the
 * fixed dt, or the adaptive one's maximum — and a warning; with no good checkpoint yet the scene
 * starts over.
 */

/** Why this state has blown up, or null when it has not. */
export function blowUpReason(fluid: FluidStats, p: SphParameters): string | null {
  if (fluid.nonFinite > 0 || fluid.step.nonFinite > 0) return 'NaN/Inf';
  const limit = blowUpSpeed(p);
  if (fluid.maxSpeed > limit) return `particles at ${formatNumber(fluid.maxSpeed)} m/s, over ${formatNumber(limit)} m/s, ten times what sound, falling and the push give`;
  return null;
}

/** The dt a blown-up run continues with: half the current one, within the schema's range. */
export function halvedTimeStep(dt: number): number {
  return Math.max(PARAMS.dt.min, dt / 2);
}

/** The warning for a blow-up at time `at` [s], handled by restoring the last good state or by restarting. */
export function blowUpMessage(reason: string, at: number, dt: number, handled: 'restored' | 'restarted'): string {
  const when = `The simulation became unstable (${reason}) near t = ${formatNumber(at)} s`;
  return handled === 'restored'
    ? `${when}. The last good state was restored and dt halved to ${formatNumber(dt)} s.`
    : `${when} before a good state was saved. It was restarted with dt halved to ${formatNumber(dt)} s.`;
}
