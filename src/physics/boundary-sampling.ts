/**
 * The bodies' boundary particles (src/physics/bodies.ts; Akinci et al. 2012): their sampling in
 * layers under each body's surface, Akinci's volumes and the strength γ that calibrates them, and
 * the voxel grid in the body's frame that finds them.
 */
import type { Vec3 } from './vec.ts';
import { halfExtentsOf, type BodyShape } from './body-geometry.ts';

/**
 * Boundary particles per fluid spacing: a surface sampled at 0.75 s. Sparser, a fluid particle
 * pressed against a face can sit between boundary particles, where the summed kernel dips; the
 * boundary volumes even out the density but not the holes.
 */
export const BOUNDARY_SPACING = 0.75;

/**
 * Points on the shape's surface no farther than `spacing` apart (body frame, xyz per point):
 *   box:      the surface nodes of a lattice of whole cells along each edge (no point twice);
 *   ball:     a Fibonacci spiral of ⌈4πr²/s²⌉ points (even in area, no poles);
 *   cylinder: rings on the side at whole steps along the axis, and rings on the caps.
 */
export function sampleSurface(shape: BodyShape, spacing: number): Float64Array {
  const points: number[] = [];
  if (shape.kind === 'box') {
    const e = shape.halfExtents;
    const n = e.map((h) => Math.max(1, Math.ceil((2 * h) / spacing)));
    for (let i = 0; i <= n[0]; i++)
      for (let j = 0; j <= n[1]; j++)
        for (let k = 0; k <= n[2]; k++) {
          if (i > 0 && i < n[0] && j > 0 && j < n[1] && k > 0 && k < n[2]) continue;
          points.push(-e[0] + (2 * e[0] * i) / n[0], -e[1] + (2 * e[1] * j) / n[1], -e[2] + (2 * e[2] * k) / n[2]);
        }
  } else if (shape.kind === 'ball') {
    const r = shape.radius;
    const count = Math.max(12, Math.ceil((4 * Math.PI * r * r) / (spacing * spacing)));
    const golden = Math.PI * (3 - Math.sqrt(5));
    for (let i = 0; i < count; i++) {
      const y = 1 - (2 * (i + 0.5)) / count;
      const ring = Math.sqrt(1 - y * y);
      points.push(r * ring * Math.cos(golden * i), r * y, r * ring * Math.sin(golden * i));
    }
  } else {
    const { radius: r, halfHeight: hh } = shape;
    const around = Math.max(6, Math.ceil((2 * Math.PI * r) / spacing));
    const levels = Math.max(1, Math.ceil((2 * hh) / spacing));
    for (let l = 0; l <= levels; l++) {
      const y = -hh + (2 * hh * l) / levels;
      // Alternate rings are turned by half a step: a staggered side, no straight seams.
      const turn = (l % 2) * 0.5;
      for (let a = 0; a < around; a++) {
        const phi = (2 * Math.PI * (a + turn)) / around;
        points.push(r * Math.cos(phi), y, r * Math.sin(phi));
      }
    }
    const rings = Math.max(1, Math.round(r / spacing));
    for (const y of [-hh, hh]) {
      points.push(0, y, 0);
      for (let k = 1; k < rings; k++) {
        const rk = (r * k) / rings;
        const n = Math.max(6, Math.round((2 * Math.PI * rk) / spacing));
        for (let a = 0; a < n; a++) points.push(rk * Math.cos((2 * Math.PI * a) / n), y, rk * Math.sin((2 * Math.PI * a) / n));
      }
    }
  }
  return Float64Array.from(points);
}

/** The shape shrunk by d on every side (its surface d deeper). */
export function shrink(shape: BodyShape, d: number): BodyShape {
  switch (shape.kind) {
    case 'box':
      return { kind: 'box', halfExtents: shape.halfExtents.map((e) => e - d) as unknown as Vec3 };
    case 'ball':
      return { kind: 'ball', radius: shape.radius - d };
    case 'cylinder':
      return { kind: 'cylinder', radius: shape.radius - d, halfHeight: shape.halfHeight - d };
  }
}

/** The body's boundary particles: its surface shrunk to each of layerDepths, sampled BOUNDARY_SPACING × s apart. */
export function sampleLayers(shape: BodyShape, spacing: number, h: number): Float64Array {
  const thinnest = Math.min(...halfExtentsOf(shape));
  const layers = layerDepths(spacing, h, thinnest).map((d) => sampleSurface(shrink(shape, d), BOUNDARY_SPACING * spacing));
  const out = new Float64Array(layers.reduce((n, l) => n + l.length, 0));
  let at = 0;
  for (const layer of layers) {
    out.set(layer, at);
    at += layer.length;
  }
  return out;
}

/**
 * Akinci et al. 2012's volume of each boundary particle, V_b = 1/Σ_k W(|x_b − x_k|) over the
 * body's own particles (itself included), with the kernel the solver sums density with. A body's
 * particles are fixed in its frame, so the volumes are computed once; where two bodies touch, each
 * counts only its own particles (the contact keeps their surfaces apart).
 */
export function boundaryVolumes(points: Float64Array, h: number, kernel: (r2: number) => number): Float64Array {
  const n = points.length / 3;
  const volumes = new Float64Array(n);
  const grid = new LocalGrid(points, h);
  for (let b = 0; b < n; b++) {
    let sum = 0;
    grid.forEachNear(points[3 * b], points[3 * b + 1], points[3 * b + 2], (k) => {
      const dx = points[3 * b] - points[3 * k];
      const dy = points[3 * b + 1] - points[3 * k + 1];
      const dz = points[3 * b + 2] - points[3 * k + 2];
      sum += kernel(dx * dx + dy * dy + dz * dz);
    });
    volumes[b] = 1 / sum;
  }
  return volumes;
}

/**
 * A voxel grid over a body's boundary particles in the body's frame, voxels of h: the particles
 * sorted by voxel (x fastest) with each voxel's first slot, built once. A fluid particle, moved
 * into the body's frame, finds its boundary neighbours in the 27 voxels around its own — the
 * body's particles never need sorting again, however it moves.
 */
export class LocalGrid {
  readonly origin: Vec3;
  readonly dims: Vec3;
  /** Each voxel's first slot in `order`, then the count (dims product + 1 entries). */
  readonly cellStart: Uint32Array;
  /** The particles' indices in voxel order. */
  readonly order: Uint32Array;

  constructor(
    points: Float64Array,
    readonly cellSize: number,
  ) {
    const n = points.length / 3;
    const low = [Infinity, Infinity, Infinity];
    const high = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < n; i++)
      for (let a = 0; a < 3; a++) {
        low[a] = Math.min(low[a], points[3 * i + a]);
        high[a] = Math.max(high[a], points[3 * i + a]);
      }
    // A voxel of margin on each side: a search from outside the particles' box stays on the grid.
    this.origin = [low[0] - cellSize, low[1] - cellSize, low[2] - cellSize];
    this.dims = [0, 1, 2].map((a) => Math.floor((high[a] - low[a]) / cellSize) + 3) as unknown as Vec3;
    const cells = this.dims[0] * this.dims[1] * this.dims[2];
    const cellOf = new Uint32Array(n);
    const counts = new Uint32Array(cells + 1);
    for (let i = 0; i < n; i++) {
      cellOf[i] = this.cellIndex(this.cellCoord(points[3 * i], 0), this.cellCoord(points[3 * i + 1], 1), this.cellCoord(points[3 * i + 2], 2));
      counts[cellOf[i] + 1]++;
    }
    for (let c = 0; c < cells; c++) counts[c + 1] += counts[c];
    this.cellStart = counts.slice();
    const next = counts.slice(0, cells);
    this.order = new Uint32Array(n);
    for (let i = 0; i < n; i++) this.order[next[cellOf[i]]++] = i;
  }

  /** The voxel coordinate of x along axis a, clamped to the grid. */
  cellCoord(x: number, a: number): number {
    return Math.min(Math.max(Math.floor((x - this.origin[a]) / this.cellSize), 0), this.dims[a] - 1);
  }

  cellIndex(x: number, y: number, z: number): number {
    return x + this.dims[0] * (y + this.dims[1] * z);
  }

  /** Calls visit(k) for every particle in the 27 voxels around (x, y, z) (the caller tests r < h). */
  forEachNear(x: number, y: number, z: number, visit: (k: number) => void): void {
    const c = [this.cellCoord(x, 0), this.cellCoord(y, 1), this.cellCoord(z, 2)];
    for (let k = Math.max(c[2] - 1, 0); k <= Math.min(c[2] + 1, this.dims[2] - 1); k++)
      for (let j = Math.max(c[1] - 1, 0); j <= Math.min(c[1] + 1, this.dims[1] - 1); j++) {
        const first = this.cellIndex(Math.max(c[0] - 1, 0), j, k);
        const last = this.cellIndex(Math.min(c[0] + 1, this.dims[0] - 1), j, k);
        for (let s = this.cellStart[first]; s < this.cellStart[last + 1]; s++) visit(this.order[s]);
      }
  }
}

/** A body ready to simulate: its boundary particles in voxel order, their volumes, its mass and inertia. */

/**
 * Depths below a body's surface of its layers of boundary particles: (k + ½) s while within h, as
 * the ghost lattice lies behind the tank's walls (the fluid's first layer s/2 in front of a face,
 * the solid's s/2 behind it), at most as deep as the shape's thinnest half (a thin plank gets one).
 * One sheet on the surface, as in Akinci et al. 2012, either holds the fluid off by 1.2 s when its
 * volumes count fully (a submerged box's buoyancy 1.55 × ρ0 g V, measured), or, scaled down to the
 * density missing at s/2, lets fluid through between its particles: layers do neither.
 */
export function layerDepths(spacing: number, h: number, thinnestHalf: number): number[] {
  const depths: number[] = [];
  for (let k = 0; (k + 0.5) * spacing < h; k++) {
    const d = (k + 0.5) * spacing;
    if (d >= thinnestHalf) {
      if (k === 0) depths.push(thinnestHalf / 2);
      break;
    }
    depths.push(d);
  }
  return depths;
}

/**
 * The strength γ of the boundary particles, Ψ_b = γ ρ0 V_b with Akinci's V_b = 1/Σ_k W_bk, that
 * puts the fluid where the tank's walls put it: a fluid lattice (spacing s) whose first layer lies
 * s/2 in front of a flat face sums to ρ0 there. Measured on a flat slab of the layers (layerDepths,
 * particles BOUNDARY_SPACING × s apart in each): the outer layer's V_b, summed over fewer
 * neighbours than inside, is larger than the lattice's, and γ takes that back.
 */
export function boundaryStrength(spacing: number, h: number, kernel: (r2: number) => number): number {
  const n = Math.ceil(h / spacing) + 1;
  let full = 0;
  let half = 0;
  for (let i = -n; i <= n; i++)
    for (let j = -n; j <= n; j++)
      for (let k = -n; k <= n; k++) {
        const w = kernel((i * i + j * j + k * k) * spacing * spacing);
        full += w;
        if (k >= 0) half += w;
      }
  // The density missing at the first layer, relative to ρ0 (m = ρ0 / full).
  const missing = 1 - half / full;
  const depths = layerDepths(spacing, h, Infinity);
  const sb = BOUNDARY_SPACING * spacing;
  const m = Math.ceil(h / sb) + 1;
  // Σ_k W over the slab from a particle of layer a, and the slab's contribution at the fluid's first layer.
  const slabSum = (z: number, skip: (layer: number, i: number, j: number) => boolean = () => false) => {
    let sum = 0;
    depths.forEach((d, layer) => {
      for (let i = -m; i <= m; i++) for (let j = -m; j <= m; j++) if (!skip(layer, i, j)) sum += kernel((i * i + j * j) * sb * sb + (z + d) ** 2);
    });
    return sum;
  };
  let atFirst = 0;
  depths.forEach((d) => {
    const volume = 1 / slabSum(-d);
    for (let i = -m; i <= m; i++) for (let j = -m; j <= m; j++) atFirst += volume * kernel((i * i + j * j) * sb * sb + (spacing / 2 + d) ** 2);
  });
  return missing / atFirst;
}
