/**
 * Rigid bodies in the water as boundary particles (Akinci et al. 2012, "Versatile rigid-fluid
 * coupling for incompressible SPH"): each body's surface is sampled with particles b, fixed in the
 * body's frame, whose volume
 *   V_b = 1 / Σ_k W(x_b − x_k)          (k: the body's boundary particles, b itself included)
 * makes a densely sampled patch count as much as a sparse one; a fluid particle i sees each as the
 * mass Ψ_b = ρ0 V_b of fluid at rest (eq. 4–5): ρ_i = Σ_j m W_ij + Σ_b Ψ_b W_ib. The pressure and
 * friction forces a fluid particle feels from b, reversed, are the fluid's force on the body (eq.
 * 10 and 13), summed per body into a force and a torque that move it as a rigid body.
 *
 * Float64 and plain data: shared by the scene setup, the GPU upload (src/sim/boundaries/bodies.ts)
 * and the float64 twin (src/reference/bodies.ts).
 */
import type { Vec3 } from './vec.ts';
import { runNow, type Sliced } from './sliced.ts';
import { inertiaOf, signedDistance, volumeOf, type BodyShape } from './body-geometry.ts';
import { LocalGrid, boundaryStrength, boundaryVolumes, sampleLayers } from './boundary-sampling.ts';
import { IDENTITY, conjugate, rotate, type Quat } from './quaternion.ts';

export * from './body-geometry.ts';
export * from './boundary-sampling.ts';
export * from './quaternion.ts';

/** A body as a scene places it: its shape, its pose at t = 0 and its density (or fixed in place). */
export interface BodySpec {
  readonly label: string;
  readonly shape: BodyShape;
  readonly position: Vec3;
  readonly orientation?: Quat;
  /** kg/m³, or 'fixed': an obstacle that does not move. */
  readonly density: number | 'fixed';
}

/** At most this many bodies in a scene: the GPU's body table is a uniform array of this length. */
export const MAX_BODIES = 8;

export interface BoundaryBody {
  readonly spec: BodySpec;
  /** Body-frame positions (xyz), in the local grid's voxel order. */
  readonly points: Float64Array;
  /** γ V_b of each point [m³] (boundaryStrength), in the same order: the fluid's loops weigh it as the mass ρ0 γ V_b. */
  readonly volumes: Float64Array;
  readonly grid: LocalGrid;
  /** kg; Infinity for a fixed body. */
  readonly mass: number;
  /** Principal moments in the body's frame [kg m²]; Infinity for a fixed body. */
  readonly inertia: Vec3;
}

/**
 * Samples and weighs each body: boundary particles at BOUNDARY_SPACING × the fluid's spacing,
 * their volumes γ V_b with the density kernel (boundaryStrength), sorted into the body's voxels of h.
 */
export function prepareBodies(bodies: readonly BodySpec[], spacing: number, h: number, kernel: (r2: number) => number): BoundaryBody[] {
  if (bodies.length > MAX_BODIES) throw new RangeError(`at most ${MAX_BODIES} bodies in a scene, got ${bodies.length}`);
  const strength = boundaryStrength(spacing, h, kernel);
  return bodies.map((spec) => {
    const raw = sampleLayers(spec.shape, spacing, h);
    const rawGrid = new LocalGrid(raw, h);
    const points = new Float64Array(raw.length);
    rawGrid.order.forEach((from, to) => points.set(raw.subarray(3 * from, 3 * from + 3), 3 * to));
    // Sorted, the points are in the order of their voxels: the same grid indexes them in place.
    const grid = new LocalGrid(points, h);
    const volumes = boundaryVolumes(points, h, kernel).map((v) => strength * v);
    const fixed = spec.density === 'fixed';
    const mass = fixed ? Infinity : (spec.density as number) * volumeOf(spec.shape);
    const inertia = fixed ? ([Infinity, Infinity, Infinity] as const) : inertiaOf(spec.shape, mass);
    return { spec, points, volumes, grid, mass, inertia };
  });
}

/** The points (xyz) farther than `margin` outside every body at its starting pose. */
export function outsideBodies(positions: Float32Array, bodies: readonly BodySpec[], margin: number): Float32Array {
  return runNow(outsideBodiesSlices(positions, bodies, margin));
}

/** outsideBodies as a sliced job (src/physics/sliced.ts): a page's fill of millions of particles pauses between slices. */
export function* outsideBodiesSlices(positions: Float32Array, bodies: readonly BodySpec[], margin: number): Sliced<Float32Array> {
  const kept = new Float32Array(positions.length);
  const frames = bodies.map((body) => ({ body, toLocal: conjugate(body.orientation ?? IDENTITY) }));
  let n = 0;
  for (let i = 0; i < positions.length; i += 3) {
    const d: [number, number, number] = [0, 0, 0];
    const inside = frames.some(({ body, toLocal }) => {
      d[0] = positions[i] - body.position[0];
      d[1] = positions[i + 1] - body.position[1];
      d[2] = positions[i + 2] - body.position[2];
      return signedDistance(body.shape, rotate(toLocal, d)) < margin;
    });
    if (!inside) {
      kept[n++] = positions[i];
      kept[n++] = positions[i + 1];
      kept[n++] = positions[i + 2];
    }
    if (i % (3 * 4096) === 0) yield i / positions.length;
  }
  return n === positions.length ? positions : kept.slice(0, n);
}
