import type { Ray } from './push-geometry.ts';

/**
 * The particle a click picks: of the spheres (radius `radius`) the ray passes through, the
 * nearest to the eye; when it passes through none, the one closest to the ray within `slack`
 * radii (a click beside a lone droplet still picks it). `positions` xyzw per particle, in the
 * order of `ids`. Null when nothing is that close. No DOM, so it is unit-tested.
 */
export function pickParticle(ray: Ray, positions: Float32Array, ids: Uint32Array, radius: number, slack = 3): number | null {
  let hit: { t: number; id: number } | null = null;
  let near: { d2: number; id: number } | null = null;
  const [ox, oy, oz] = ray.origin;
  const [dx, dy, dz] = ray.direction;
  const r2 = radius * radius;
  for (let k = 0; k < ids.length; k++) {
    const px = positions[4 * k] - ox, py = positions[4 * k + 1] - oy, pz = positions[4 * k + 2] - oz;
    const t = px * dx + py * dy + pz * dz;
    if (t <= 0) continue;
    const d2 = px * px + py * py + pz * pz - t * t;
    if (d2 <= r2) {
      const entry = t - Math.sqrt(r2 - d2);
      if (!hit || entry < hit.t) hit = { t: entry, id: ids[k] };
    } else if (!near || d2 < near.d2) near = { d2, id: ids[k] };
  }
  if (hit) return hit.id;
  return near && near.d2 <= (slack * radius) ** 2 ? near.id : null;
}
