import { fillBoxes } from '../../src/physics/fill.ts';
import type { SphParameters } from '../../src/physics/parameters.ts';
import { mulberry32 } from '../../src/physics/random.ts';
import type { Box } from '../../src/physics/vec.ts';

/**
 * A small dam-break setup for tests: a column of water a wide and 2a high against the x = 0 wall
 * (Martin & Moyce 1952, a = 0.05715 m), `layers` particles deep, in a tank 4a long and 3a high.
 * Spacing a/16 makes the column 16 × 32 × layers particles (4,096 at 8 layers).
 */
export function damBreakSetup(options: { layers?: number; hOverSpacing?: number; columnCells?: number } = {}): {
  params: SphParameters;
  fluid: Box[];
} {
  const a = 0.05715;
  const columnCells = options.columnCells ?? 16;
  const spacing = a / columnCells;
  const depth = (options.layers ?? 8) * spacing;
  const h = (options.hOverSpacing ?? 2) * spacing;
  const params: SphParameters = {
    smoothingRadius: h,
    particleSpacing: spacing,
    restDensity: 1000,
    stiffness: 100,
    restPressure: 0,
    clampNegativePressure: true,
    viscosity: 0.5,
    artificialViscosity: 0,
    gravity: [0, -9.81, 0],
    timeStep: 2e-4,
    wallRestitution: 0.3,
      wallModel: 'reflect',
      timeStepping: 'fixed',
    domain: { min: [0, 0, 0], max: [4 * a, 3 * a, depth] },
  };
  return { params, fluid: [{ min: [0, 0, 0], max: [a, 2 * a, depth] }] };
}

/**
 * The GPU-against-reference tests' particle set: `fluid` filled at `spacing` (seed 1234, jitter
 * 0.1 s), with velocities uniform in ±speed per axis (seed 99).
 */
export function seededMovingBlock(fluid: readonly Box[], spacing: number, speed: number): { positions: Float32Array; velocities: Float32Array; count: number } {
  const positions = fillBoxes(fluid, spacing, 1234, 0.1);
  const count = positions.length / 3;
  const random = mulberry32(99);
  const velocities = new Float32Array(3 * count).map(() => (random() * 2 - 1) * speed);
  return { positions, velocities, count };
}
