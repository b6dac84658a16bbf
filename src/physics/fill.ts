import type { Box, Vec3 } from './vec.ts';
import { mulberry32 } from './random.ts';
import { runNow, type Sliced } from './sliced.ts';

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

/** Lattice points per axis of a shape's bounding box at spacing s. */
function latticeDims(box: Box, spacing: number): [number, number, number] {
  const n = (a: number) => Math.max(0, Math.floor((box.max[a] - box.min[a]) / spacing + 1e-6));
  return [n(0), n(1), n(2)];
}

/** Whether lattice point (i, j, k) of a ball's bounding box `box` lies in the ball: the one test the fill and the count share. */
function inBall(ball: { readonly center: Vec3; readonly radius: number }, box: Box, spacing: number, i: number, j: number, k: number): boolean {
  const c = ball.center;
  return Math.hypot(box.min[0] + (i + 0.5) * spacing - c[0], box.min[1] + (j + 0.5) * spacing - c[1], box.min[2] + (k + 0.5) * spacing - c[2]) <= ball.radius;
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
  return runNow(fillSlices(shapes, spacing, seed, jitter, hydrostatic));
}

/**
 * fillShapes as a sliced job (src/physics/sliced.ts), which may pause after each row of the
 * lattice: a few million particles take the main thread far longer than a frame.
 */
export function* fillSlices(
  shapes: readonly FluidShape[],
  spacing: number,
  seed: number,
  jitter = 0.05,
  hydrostatic?: HydrostaticStart,
): Sliced<Float32Array> {
  if (!(spacing > 0)) throw new RangeError(`particle spacing must be positive, got ${spacing}`);
  const random = mulberry32(seed);
  const total = latticeCount(shapes, spacing);
  const out = new Float32Array(3 * total);
  let n = 0;
  for (const shape of shapes) {
    const box = boundsOf(shape);
    const counts = latticeDims(box, spacing);
    const ball = shape.kind === 'ball' ? shape : undefined;
    const top = box.min[1] + counts[1] * spacing;
    const lattice = [0, 0, 0];
    for (let k = 0; k < counts[2]; k++)
      for (let j = 0; j < counts[1]; j++) {
        const y = box.min[1] + (j + 0.5) * spacing;
        // Boxes rest on something and are compressed by their weight; a ball is in free fall.
        lattice[1] = hydrostatic && !ball ? compressedHeight(y, box.min[1], top, hydrostatic) : y;
        lattice[2] = box.min[2] + (k + 0.5) * spacing;
        for (let i = 0; i < counts[0]; i++) {
          if (ball && !inBall(ball, box, spacing, i, j, k)) continue;
          lattice[0] = box.min[0] + (i + 0.5) * spacing;
          for (let a = 0; a < 3; a++) {
            let x = lattice[a] + (random() * 2 - 1) * jitter * spacing;
            // A box's centres stay s/2 inside its faces, where the walls keep them: the jitter is
            // mirrored there. Put back on the face by the first step instead, a centre would be
            // pressed into its neighbours, which an incompressible solve turns into a velocity
            // ∝ 1/dt (DFSPH at dt ≤ 1e-4 s: 12× its energy budget).
            if (!ball) {
              const low = box.min[a] + spacing / 2, high = box.max[a] - spacing / 2;
              if (x < low) x = 2 * low - x;
              else if (x > high) x = 2 * high - x;
            }
            out[3 * n + a] = x;
          }
          n++;
        }
        yield total > 0 ? n / total : 1;
      }
  }
  return out;
}

/** How many particles fillShapes makes at spacing s (without making them). */
export function latticeCount(shapes: readonly FluidShape[], spacing: number): number {
  let n = 0;
  for (const shape of shapes) {
    const box = boundsOf(shape);
    const counts = latticeDims(box, spacing);
    if (shape.kind === 'box') {
      n += counts[0] * counts[1] * counts[2];
      continue;
    }
    for (let k = 0; k < counts[2]; k++) for (let j = 0; j < counts[1]; j++) n += ballRowCount(shape, box, spacing, counts[0], j, k);
  }
  return n;
}

/**
 * The points of lattice row (j, k) in a ball, by inBall's own test but without testing every point
 * (the scene setup counts the lattice at many spacings): the row crosses the ball where
 * |x − cx| ≤ w = √(r² − dy² − dz²). Points two or more spacings inside that chord are in the ball
 * and points two or more outside it are not, by a margin of at least s² in the squared distance,
 * which no rounding reaches; the few points near its ends are tested.
 */
function ballRowCount(ball: { readonly center: Vec3; readonly radius: number }, box: Box, spacing: number, nx: number, j: number, k: number): number {
  const c = ball.center;
  const dy = box.min[1] + (j + 0.5) * spacing - c[1];
  const dz = box.min[2] + (k + 0.5) * spacing - c[2];
  const w = Math.sqrt(Math.max(0, ball.radius ** 2 - dy * dy - dz * dz));
  // Lattice index m of x: x = min + (m + 1/2)·s.
  const lo = Math.ceil((c[0] - w - box.min[0]) / spacing - 0.5);
  const hi = Math.floor((c[0] + w - box.min[0]) / spacing - 0.5);
  const coreLo = Math.max(0, lo + 2);
  const coreHi = Math.min(nx - 1, hi - 2);
  let n = 0;
  for (let m = Math.max(0, lo - 1), last = Math.min(nx - 1, hi + 1); m <= last; m++) {
    if (m === coreLo && coreLo <= coreHi) {
      n += coreHi - coreLo + 1;
      m = coreHi;
    } else if (inBall(ball, box, spacing, m, j, k)) n++;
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
