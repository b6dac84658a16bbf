import type { SphParameters } from './parameters.ts';

/**
 * The linear equation of state of Harada et al. 2007, p = p0 + k(ρ − ρ0), clamped at 0 when
 * clampNegativePressure says so (shaders/common.wgsl, pressureOf, is its float32 form).
 */
export function equationOfState(rho: number, p: SphParameters): number {
  const pressure = p.restPressure + p.stiffness * (rho - p.restDensity);
  return p.clampNegativePressure ? Math.max(pressure, 0) : pressure;
}
