import type { SphParameters } from '../../src/physics/parameters.ts';
import type { Box } from '../../src/physics/vec.ts';

/**
 * The benchmark's fluid: a dam-break column (width a = 0.05715 m, height 2a) of exactly
 * nx × 2nx × nz particles at spacing s = a/nx, in the 4a × 3a tank, with h = hOverSpacing · s.
 * h = 2s gives ~33 neighbours per particle inside the fluid ((4/3)π·2³ ≈ 33.5), h = 1.7s ~20.
 */
export const BENCH_SHAPES: Record<number, { nx: number; nz: number }> = {
  4096: { nx: 16, nz: 8 },
  16384: { nx: 32, nz: 8 },
  32768: { nx: 32, nz: 16 },
  65536: { nx: 32, nz: 32 },
  131072: { nx: 64, nz: 16 },
  262144: { nx: 64, nz: 32 },
  1048576: { nx: 128, nz: 32 },
};

export function benchBlock(count: number, hOverSpacing: number): { params: SphParameters; fluid: Box[] } {
  const shape = BENCH_SHAPES[count];
  if (!shape) throw new Error(`no benchmark shape for ${count} particles (have ${Object.keys(BENCH_SHAPES).join(', ')})`);
  const a = 0.05715;
  const s = a / shape.nx;
  const depth = shape.nz * s;
  return {
    params: {
      smoothingRadius: hOverSpacing * s,
      particleSpacing: s,
      restDensity: 1000,
      stiffness: 200,
      restPressure: 0,
      clampNegativePressure: true,
      viscosity: 0.2,
      artificialViscosity: 0.02,
      gravity: [0, -9.81, 0],
      timeStep: 1e-4,
      wallRestitution: 0.3,
      wallModel: 'reflect',
      timeStepping: 'fixed',
      domain: { min: [0, 0, 0], max: [4 * a, 3 * a, depth] },
    },
    fluid: [{ min: [0, 0, 0], max: [a, 2 * a, depth] }],
  };
}
