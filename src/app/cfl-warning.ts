import { formatNumber } from '../params/format.ts';
import type { SphParameters } from '../physics/parameters.ts';
import { CFL_FACTOR, cflNumber, soundSpeed } from '../physics/timestep.ts';

/** CFL numbers above this are flagged (explicit SPH is stable for dt ≤ ~0.4 h/c). */
export const CFL_WARNING = CFL_FACTOR;

/**
 * How far above CFL_WARNING an adaptive step's CFL number may read without a warning. The GPU sets
 * dt = 0.4 h/(c + |v|max) in float32 and the page recomputes dt (c + |v|max)/h from the same |v|max
 * in float64: the two agree to a few float32 roundings (~1e-7 relative each). 1e-4 is far above
 * that and far below the 0.01 the overlay prints.
 */
export const ADAPTIVE_CFL_ROUNDING = 1e-4;

/**
 * Whether a CFL number deserves the warning: a fixed dt above the bound (the user chose it), or an
 * adaptive dt beyond its own bound by more than rounding (e.g. at the 1e-7 s floor). An adaptive
 * step sitting exactly at 0.4 is the step doing its job, not a reason to warn.
 */
export function cflAboveBound(cfl: number, adaptive: boolean): boolean {
  return cfl > (adaptive ? CFL_WARNING * (1 + ADAPTIVE_CFL_ROUNDING) : CFL_WARNING);
}

/** The warning for a fixed dt above the acoustic CFL bound 0.4 h/c, given at once, before anything explodes; null when there is none. */
export function fixedTimeStepWarning(p: SphParameters): string | null {
  const cfl = cflNumber(p, p.timeStep);
  if (p.timeStepping !== 'fixed' || cfl <= CFL_FACTOR) return null;
  const bound = (CFL_FACTOR * p.smoothingRadius) / soundSpeed(p);
  return (
    `The fixed time step dt = ${formatNumber(p.timeStep)} s is above the stable limit 0.4 h/c = ${formatNumber(bound)} s ` +
    `for k = ${formatNumber(p.stiffness)} m²/s² (CFL number ${cfl.toFixed(2)} > ${CFL_FACTOR}): the simulation will become unstable. ` +
    'Lower dt or k, or turn on the adaptive time step.'
  );
}
