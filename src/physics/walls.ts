import { kernelCoefficients, MULLER_KERNELS, type KernelPair } from './kernels.ts';

/**
 * The "virtual particles" the seed slides ask for, as an equivalent wall term: behind each wall
 * lies a ghost lattice that continues the fluid's (layers at −s/2, −3s/2, … of spacing s), at the
 * fluid particle's own density and pressure (a mirror). Summed over that lattice, its density and
 * pressure-gradient contributions depend only on the distance d to the wall, so they are tabulated
 * once here and the passes add, per wall within h:
 *   ρ_i += m D(d)
 *   a_i += −(m p_i / ρ_i²) F(d) n̂     (n̂ the wall's inward normal; F < 0, so this pushes out of the wall)
 * where D(d) = Σ_ghosts W and F(d) = Σ_ghosts ∇W · n̂ with the solver's kernel pair (src/physics/kernels.ts).
 *
 * The ghosts sit laterally where the fluid's lattice puts its particles. The particle mass is
 * calibrated on that lattice (particleMass), so a lattice particle at s/2 from a wall then sums to
 * exactly ρ0, like one inside: a fluid at rest starts in equilibrium against its walls. (Averaging
 * over lateral offsets instead gives the lateral integral, ~5 % less at h = 2s, and pushes a resting
 * fluid off its walls.)
 *
 * Closer than s/2 (where the lattice's first layer sits) the terms are held at their s/2 values
 * and the force is zero: a particle gets there only by overshooting in one step, and the walls then
 * put it back on the face. Were D to keep rising towards d = 0, putting a particle back on the face
 * would place it high up a steep potential it never climbed, and every such contact would add
 * energy (measured: +45 % of the released potential energy in a 0.08 s dam break).
 *
 * DFSPH's tables reach the face instead (reach 'face'): its density solve predicts the density from
 * the gradient of D, which must therefore be D's derivative on both sides of the lattice layer.
 * Held at s/2, D has a kink exactly where the resting layer sits, and the solve sees no wall at all
 * for a particle a rounding error closer (measured: the predicted density of the wall layers 30 %
 * off its finite-difference rate, a still tank 2–9 % compressed each step). Its walls keep centres
 * s/2 inside as WCSPH's do, and its solves see that clamp: their density rate is that of the
 * velocities the walls leave (src/reference/dfsph.ts, clampedVelocity).
 */
export const WALL_TABLE_SIZE = 64;

/**
 * Where the table starts: at the lattice's first layer, s/2 ('lattice', WCSPH), or a little behind
 * the face ('face', DFSPH) with s/2 on a sample (FACE_SAMPLE), so that the resting layer reads an
 * exact sample rather than an interpolation (1e-4 off ρ0 otherwise).
 */
export type WallTableReach = 'lattice' | 'face';
const FACE_SAMPLE = 16;

function tableStart(spacing: number, h: number, reach: WallTableReach): number {
  if (reach === 'lattice') return spacing / 2;
  const step = (h - spacing / 2) / (WALL_TABLE_SIZE - 1 - FACE_SAMPLE);
  return spacing / 2 - FACE_SAMPLE * step;
}

export interface WallTable {
  /** The table spans d ∈ [d0, h] (d0 by WallTableReach); closer than d0 the density is D(d0) and the force 0. */
  readonly d0: number;
  readonly h: number;
  /** D at d = d0 + i·(h − d0)/(SIZE − 1) [1/m³]. */
  readonly density: Float64Array;
  /** F at the same distances [1/m⁴]. */
  readonly force: Float64Array;
  /**
   * Where two walls meet, each wall's ghost half-space also covers the quadrant behind both, which
   * would count it twice (3 % too dense along every edge at h = 2s). By inclusion–exclusion the
   * quadrant is subtracted once: Q(d1, d2) = Σ_quadrant W, and its gradient's component along the
   * first wall's normal (along the second's: swap the arguments). SIZE × SIZE, row d1, column d2.
   * (Corners, where three walls meet, keep the small octant term uncorrected.)
   */
  readonly quadrantDensity: Float64Array;
  readonly quadrantForce: Float64Array;
}

export function wallTable(spacing: number, h: number, kernels: KernelPair = MULLER_KERNELS, reach: WallTableReach = 'lattice'): WallTable {
  const d0 = tableStart(spacing, h, reach);
  const c = kernelCoefficients(h);
  const N = WALL_TABLE_SIZE;
  const density = new Float64Array(N);
  const force = new Float64Array(N);
  const quadrantDensity = new Float64Array(N * N);
  const quadrantForce = new Float64Array(N * N);
  const n = Math.ceil(h / spacing) + 1;
  const at = (t: number) => d0 + (t / (N - 1)) * (h - d0);
  for (let t = 0; t < N; t++) {
    const d = at(t);
    let sumD = 0, sumF = 0;
    for (let k = 0; (k + 0.5) * spacing < h + d; k++) {
      const dz = d + (k + 0.5) * spacing; // particle minus ghost, along the inward normal
      for (let i = -n; i <= n; i++)
        for (let j = -n; j <= n; j++) {
          const dx = i * spacing, dy = j * spacing;
          const r2 = dx * dx + dy * dy + dz * dz;
          if (r2 >= c.h2) continue;
          sumD += kernels.density(r2, c);
          sumF += kernels.gradient(Math.sqrt(r2), c) * dz;
        }
    }
    density[t] = sumD;
    force[t] = sumF;
    for (let u = 0; u < N; u++) {
      const d2 = at(u);
      let qD = 0, qF = 0;
      for (let k1 = 0; (k1 + 0.5) * spacing < h + d; k1++)
        for (let k2 = 0; (k2 + 0.5) * spacing < h + d2; k2++) {
          const a = d + (k1 + 0.5) * spacing, b = d2 + (k2 + 0.5) * spacing;
          for (let i = -n; i <= n; i++) {
            const r2 = a * a + b * b + (i * spacing) ** 2;
            if (r2 >= c.h2) continue;
            qD += kernels.density(r2, c);
            qF += kernels.gradient(Math.sqrt(r2), c) * a;
          }
        }
      quadrantDensity[t * N + u] = qD;
      quadrantForce[t * N + u] = qF;
    }
  }
  return { d0, h, density, force, quadrantDensity, quadrantForce };
}

/** Table coordinate of distance d: (d − d0)/(h − d0) · (SIZE − 1), clamped to the table. */
function tableCoordinate(t: WallTable, d: number): number {
  return Math.min(Math.max((d - t.d0) / (t.h - t.d0), 0), 1) * (WALL_TABLE_SIZE - 1);
}

/** Linear interpolation in a 1-D table; 0 beyond h (D is held at D(d0) below d0; F must be zeroed by the caller). */
export function sampleWallTable(t: WallTable, values: Float64Array, d: number): number {
  if (d >= t.h) return 0;
  const x = tableCoordinate(t, d);
  const i = Math.min(Math.floor(x), WALL_TABLE_SIZE - 2);
  const f = x - i;
  return values[i] * (1 - f) + values[i + 1] * f;
}

/** Bilinear interpolation in a SIZE × SIZE quadrant table; 0 when either distance is beyond h. */
export function sampleQuadrant(t: WallTable, values: Float64Array, d1: number, d2: number): number {
  if (d1 >= t.h || d2 >= t.h) return 0;
  const N = WALL_TABLE_SIZE;
  const table = values;
  const x = tableCoordinate(t, d1), y = tableCoordinate(t, d2);
  const i = Math.min(Math.floor(x), N - 2), j = Math.min(Math.floor(y), N - 2);
  const fx = x - i, fy = y - j;
  const v = (a: number, b: number) => table[a * N + b];
  return (v(i, j) * (1 - fy) + v(i, j + 1) * fy) * (1 - fx) + (v(i + 1, j) * (1 - fy) + v(i + 1, j + 1) * fy) * fx;
}

/** A wall: its axis, its inward sign and the particle's distance to it. */
export interface WallDistance {
  readonly axis: number;
  readonly inward: 1 | -1;
  readonly d: number;
}

/**
 * Σ over walls of the ghost density (multiply by m), and of the ghost pressure gradient (multiply
 * by −m p_i/ρ_i² for the acceleration), with the edges' quadrants subtracted once.
 */
export function ghostTerms(table: WallTable, walls: readonly WallDistance[]): { density: number; force: [number, number, number] } {
  let density = 0;
  const force: [number, number, number] = [0, 0, 0];
  const near = walls.filter((w) => w.d < table.h);
  // The force acts only at d ≥ d0 (see the note on d0 above).
  const pushes = (d: number) => (d >= table.d0 ? 1 : 0);
  for (const w of near) {
    density += sampleWallTable(table, table.density, w.d);
    force[w.axis] += sampleWallTable(table, table.force, w.d) * w.inward * pushes(w.d);
  }
  for (let a = 0; a < near.length; a++)
    for (let b = a + 1; b < near.length; b++) {
      const p = near[a], q = near[b];
      if (p.axis === q.axis) continue;
      density -= sampleQuadrant(table, table.quadrantDensity, p.d, q.d);
      force[p.axis] -= sampleQuadrant(table, table.quadrantForce, p.d, q.d) * p.inward * pushes(p.d);
      force[q.axis] -= sampleQuadrant(table, table.quadrantForce, q.d, p.d) * q.inward * pushes(q.d);
    }
  return { density, force };
}
