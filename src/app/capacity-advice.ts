import type { ParamValues } from '../params/schema.ts';
import { latticeCount } from '../physics/fill.ts';
import { SCENES } from '../scenes/catalog.ts';
import { spacingFor } from '../scenes/setup.ts';
import { CapacityError } from '../sim/capacity.ts';

/**
 * The `particles` value to set where the count asked for does not fit the device, and the count it
 * fills: the lattice picks the count nearest to `particles`, which may lie above it, so the value
 * that fits can be below the device's limit. Null when even the smallest lattice does not fit.
 */
export function particlesThatFit(values: Readonly<ParamValues>, fits: number): { particles: number; filled: number } | null {
  const scene = SCENES[values.scene];
  let particles = fits;
  for (let attempt = 0; attempt < 40 && particles >= 1; attempt++) {
    const filled = latticeCount(scene.fluid, spacingFor(scene, particles));
    // The count itself is the rounder value to type, where it fills the same.
    if (filled <= fits) return latticeCount(scene.fluid, spacingFor(scene, filled)) === filled ? { particles: filled, filled } : { particles, filled };
    // Down by the overshoot, and at least one: the fill is a step function of the count asked for.
    particles = Math.min(particles - 1, Math.floor((particles * fits) / filled));
  }
  return null;
}

/** For a capacity error, the value of `particles` that fits and the count it fills, in words; null for other errors. */
export function capacityAdvice(error: unknown, values: Readonly<ParamValues>): string | null {
  if (!(error instanceof CapacityError) || error.fits === undefined) return null;
  const fit = particlesThatFit(values, error.fits);
  if (!fit) return null;
  const n = (x: number) => x.toLocaleString('en');
  return `particles=${values.particles} fills more than fit here; particles=${fit.particles} fills the ${SCENES[values.scene].title.toLowerCase()} with ${n(fit.filled)}, which fit.`;
}
