import type { Box, Vec3 } from './vec.ts';
import { mulberry32 } from './random.ts';

/** A region of fluid at rest: a box, or a ball. */
export type FluidShape = ({ readonly kind: 'box' } & Box) | { readonly kind: 'ball'; readonly center: Vec3; readonly radius: number };

export function shapeVolume(shape: FluidShape): number {
  if (shape.kind === 'ball') return (4 / 3) * Math.PI * shape.radius ** 3;
  return (shape.max[0] - shape.min[0]) * (shape.max[1] - shape.min[1]) * (shape.max[2] - shape.min[2]);
}

function boundsOf(shape: FluidShape): Box {
  if (shape.kind === 'box') return shape;
  const { center: c, radius: r } = shape;
  return { min: [c[0] - r, c[1] - r, c[2] - r], max: [c[0] + r, c[1] + r, c[2] + r] };
}

/**
 * Hydrostatic start: still water under gravity is compressed by its own weight, ρ/ρ0 = 1 + g(H − y)/c²
 * with the c² of the pressure force (k/2 for Müller's, see forceSoundSpeed2). Filled at uniform spacing it would start pressure-free and first fall,
 * ringing like a spring until the compression wave has crossed it (a vertical oscillation of
 * ~g·H/c that only the viscosity damps). With this, each box's layers are moved down so the
 * spacing shrinks with depth: mass conservation dy_c = dy/(ρ/ρ0) gives, for a layer at height y of
 * a block [y0, H], y_c = y0 + (c²/g) ln((1 + g(H − y0)/c²) / (1 + g(H − y)/c²)).
 */
export interface HydrostaticStart {
  /** |g| [m/s²] (downwards, −y). */
  readonly gravity: number;
  /** c² [m²/s²] of the pressure force. */
  readonly soundSpeed2: number;
}

function compressedHeight(y: number, y0: number, top: number, h: HydrostaticStart): number {
  if (!(h.gravity > 0) || !(h.soundSpeed2 > 0)) return y;
  const r = h.gravity / h.soundSpeed2;
  return y0 + Math.log((1 + r * (top - y0)) / (1 + r * (top - y))) / r;
}

/**
 * Fills shapes with particles on a cubic lattice of spacing s, the first layer s/2 inside each face
 * of the shape's box (so a block of width a holds a/s particles and touches its walls the way the
 * fluid would), plus a seeded uniform jitter of ±jitter·s per axis to break the lattice's symmetry,
 * mirrored at those s/2 planes so that no centre starts outside them.
 * A ball keeps the lattice points of its bounding box whose centre lies inside it.
 *
 * Returns float32 positions (xyz per particle): the CPU reference starts from exactly the values the
 * GPU is given, so the two differ only by arithmetic, never by the initial state.
 */
export function fillShapes(
  shapes: readonly FluidShape[],
  spacing: number,
  seed: number,
  jitter = 0.05,
  hydrostatic?: HydrostaticStart,
): Float32Array {
  if (!(spacing > 0)) throw new RangeError(`particle spacing must be positive, got ${spacing}`);
  const random = mulberry32(seed);
  const out: number[] = [];
  for (const shape of shapes) {
    const box = boundsOf(shape);
    const counts = [0, 1, 2].map((a) => Math.max(0, Math.floor((box.max[a] - box.min[a]) / spacing + 1e-6)));
    for (let k = 0; k < counts[2]; k++)
      for (let j = 0; j < counts[1]; j++)
        for (let i = 0; i < counts[0]; i++) {
          const lattice = [i, j, k].map((n, a) => box.min[a] + (n + 0.5) * spacing);
          if (shape.kind === 'ball' && Math.hypot(...lattice.map((x, a) => x - shape.center[a])) > shape.radius) continue;
          // Boxes rest on something and are compressed by their weight; a ball is in free fall.
          if (hydrostatic && shape.kind === 'box') lattice[1] = compressedHeight(lattice[1], box.min[1], box.min[1] + counts[1] * spacing, hydrostatic);
          for (let a = 0; a < 3; a++) {
            let x = lattice[a] + (random() * 2 - 1) * jitter * spacing;
            // A box's centres stay s/2 inside its faces, where the walls keep them: the jitter is
            // mirrored there. Put back on the face by the first step instead, a centre would be
            // pressed into its neighbours, which an incompressible solve turns into a velocity
            // ∝ 1/dt (DFSPH at dt ≤ 1e-4 s: 12× its energy budget).
            if (shape.kind === 'box') {
              const low = box.min[a] + spacing / 2, high = box.max[a] - spacing / 2;
              if (x < low) x = 2 * low - x;
              else if (x > high) x = 2 * high - x;
            }
            out.push(x);
          }
        }
  }
  return new Float32Array(out);
}

/** How many particles fillShapes makes at spacing s (without making them). */
export function latticeCount(shapes: readonly FluidShape[], spacing: number): number {
  let n = 0;
  for (const shape of shapes) {
    const box = boundsOf(shape);
    const counts = [0, 1, 2].map((a) => Math.max(0, Math.floor((box.max[a] - box.min[a]) / spacing + 1e-6)));
    if (shape.kind === 'box') {
      n += counts[0] * counts[1] * counts[2];
      continue;
    }
    for (let k = 0; k < counts[2]; k++)
      for (let j = 0; j < counts[1]; j++)
        for (let i = 0; i < counts[0]; i++) {
          const d = [i, j, k].map((m, a) => box.min[a] + (m + 0.5) * spacing - shape.center[a]);
          if (Math.hypot(d[0], d[1], d[2]) <= shape.radius) n++;
        }
  }
  return n;
}

/** fillShapes for boxes. */
export function fillBoxes(blocks: readonly Box[], spacing: number, seed: number, jitter = 0.05): Float32Array {
  return fillShapes(
    blocks.map((b) => ({ kind: 'box', min: b.min, max: b.max })),
    spacing,
    seed,
    jitter,
  );
}
