import type { DerivedConstants } from '../../physics/parameters.ts';
import type { StepFeatures } from '../features.ts';

/**
 * Something besides the fluid that the fluid's loops see: today the tank's walls (their ghost
 * lattice's density and pressure, src/sim/boundaries/tank-walls.ts); next, bodies in the water.
 * A source's GPU data exists only while the step includes it (pruning), and its terms are compiled
 * into the neighbour loops of every solver (src/sim/shaders.ts, the 'walls' part). The simulation
 * writes each source with the parameters and rebinds the passes when one says its buffers changed.
 */
export interface BoundarySource {
  readonly id: string;
  /** Whether a step with these features includes it. */
  included(features: StepFeatures): boolean;
  /** Makes, updates or drops its GPU data for these features and constants; true when its buffers changed (the passes must rebind). */
  write(features: StepFeatures, constants: DerivedConstants): boolean;
  destroy(): void;
}
