import type { ParticleState } from './state.ts';

/**
 * The user's push, as the force pass applies it (shaders/forces.wgsl): particles within `radius`
 * of `point` are drawn towards the cursor's velocity u at a rate that falls off to 0 at the rim,
 *   a_i = strength · (1 − r_i/R)² · (u − v_i)   for r_i = |x_i − point| < R, else 0.
 * Kept apart from the SPH terms: it is an external body force, not part of the fluid's equations.
 */
export interface Push {
  readonly point: readonly [number, number, number];
  readonly velocity: readonly [number, number, number];
  /** R [m]. */
  readonly radius: number;
  /** [1/s]. */
  readonly strength: number;
}

/** The push's acceleration of every particle, xyz per particle (0 outside the radius). */
export function pushAcceleration(state: ParticleState, push: Push): Float64Array {
  const { position: x, velocity: v, count } = state;
  const a = new Float64Array(3 * count);
  for (let i = 0; i < count; i++) {
    const r = Math.hypot(x[3 * i] - push.point[0], x[3 * i + 1] - push.point[1], x[3 * i + 2] - push.point[2]);
    const falloff = Math.max(1 - r / push.radius, 0);
    const rate = push.strength * falloff * falloff;
    for (let k = 0; k < 3; k++) a[3 * i + k] = rate * (push.velocity[k] - v[3 * i + k]);
  }
  return a;
}
