/** Rotations of the bodies (float64; the GPU's are shaders/body-shapes.wgsl). */
import type { Vec3 } from './vec.ts';

/** A unit quaternion (x, y, z, w) rotating the body's frame into the world's. */
export type Quat = readonly [number, number, number, number];
export const IDENTITY: Quat = [0, 0, 0, 1];

/** q · v · q⁻¹ for a unit quaternion q. */
export function rotate(q: Quat, v: Vec3): Vec3 {
  const [x, y, z, w] = q;
  // t = 2 q.xyz × v;  v' = v + w t + q.xyz × t
  const tx = 2 * (y * v[2] - z * v[1]);
  const ty = 2 * (z * v[0] - x * v[2]);
  const tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}

export function conjugate(q: Quat): Quat {
  return [-q[0], -q[1], -q[2], q[3]];
}

/** The quaternion after turning at ω [rad/s] for dt: q ← normalize(q + dt/2 (ω, 0) q). */
export function spin(q: Quat, omega: Vec3, dt: number): Quat {
  const [x, y, z, w] = q;
  const [a, b, c] = omega.map((o) => 0.5 * dt * o);
  const next = [x + (a * w + b * z - c * y), y + (b * w + c * x - a * z), z + (c * w + a * y - b * x), w - (a * x + b * y + c * z)];
  const n = Math.hypot(...next);
  return [next[0] / n, next[1] / n, next[2] / n, next[3] / n];
}
