/**
 * The bodies' shapes (src/physics/bodies.ts) in their own frame: volume, inertia, extent and signed
 * distance, float64. The GPU's signed distance is shaders/body-shapes.wgsl.
 */
import type { Vec3 } from './vec.ts';

/** A body's shape in its own frame (centred on its origin; a cylinder's axis is its y axis). */
export type BodyShape =
  | { readonly kind: 'box'; readonly halfExtents: Vec3 }
  | { readonly kind: 'ball'; readonly radius: number }
  | { readonly kind: 'cylinder'; readonly radius: number; readonly halfHeight: number };

/** Shape ids as the GPU's Body struct numbers them (shaders/body-shapes.wgsl). */
export const SHAPE_IDS = { box: 0, ball: 1, cylinder: 2 } as const;

export function volumeOf(shape: BodyShape): number {
  switch (shape.kind) {
    case 'box':
      return 8 * shape.halfExtents[0] * shape.halfExtents[1] * shape.halfExtents[2];
    case 'ball':
      return (4 / 3) * Math.PI * shape.radius ** 3;
    case 'cylinder':
      return Math.PI * shape.radius ** 2 * 2 * shape.halfHeight;
  }
}

/** The principal moments of inertia [kg m²] of a solid body of mass M, in its frame. */
export function inertiaOf(shape: BodyShape, mass: number): Vec3 {
  switch (shape.kind) {
    case 'box': {
      const [a, b, c] = shape.halfExtents.map((e) => 2 * e);
      return [(mass * (b * b + c * c)) / 12, (mass * (a * a + c * c)) / 12, (mass * (a * a + b * b)) / 12];
    }
    case 'ball': {
      const i = 0.4 * mass * shape.radius ** 2;
      return [i, i, i];
    }
    case 'cylinder': {
      const r2 = shape.radius ** 2;
      const l = 2 * shape.halfHeight;
      const side = (mass * (3 * r2 + l * l)) / 12;
      return [side, 0.5 * mass * r2, side];
    }
  }
}

/** The half extents of the shape's box in its own frame. */
export function halfExtentsOf(shape: BodyShape): Vec3 {
  switch (shape.kind) {
    case 'box':
      return shape.halfExtents;
    case 'ball':
      return [shape.radius, shape.radius, shape.radius];
    case 'cylinder':
      return [shape.radius, shape.halfHeight, shape.radius];
  }
}

/**
 * Signed distance from the shape's surface to p (body frame): negative inside. Exact for the ball
 * and the box (outside and inside), and for the cylinder.
 */
export function signedDistance(shape: BodyShape, p: Vec3): number {
  switch (shape.kind) {
    case 'box':
      return boxDistance(shape.halfExtents, p);
    case 'ball':
      return Math.hypot(p[0], p[1], p[2]) - shape.radius;
    case 'cylinder': {
      const radial = Math.hypot(p[0], p[2]) - shape.radius;
      const axial = Math.abs(p[1]) - shape.halfHeight;
      const outside = Math.hypot(Math.max(radial, 0), Math.max(axial, 0));
      return outside + Math.min(Math.max(radial, axial), 0);
    }
  }
}

function boxDistance(e: Vec3, p: Vec3): number {
  const q = [Math.abs(p[0]) - e[0], Math.abs(p[1]) - e[1], Math.abs(p[2]) - e[2]];
  const outside = Math.hypot(Math.max(q[0], 0), Math.max(q[1], 0), Math.max(q[2], 0));
  return outside + Math.min(Math.max(q[0], q[1], q[2]), 0);
}
