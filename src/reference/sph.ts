import { spikyGradFactor } from '../physics/kernels.ts';
import { ghostTerms, type WallDistance } from '../physics/walls.ts';
import { deriveConstants, pairTermActive, pairTermCoefficient, pistonWall, wallInset, type DerivedConstants, type SphParameters } from '../physics/parameters.ts';
import { PAIR_TERMS, type PairTermId, type ReferencePair, type ReferenceState } from '../physics/pair-terms/index.ts';
import { findNeighbors, type NeighborLists } from './neighbors.ts';
import { pushAcceleration, type Push } from './push.ts';
import type { ParticleState } from './state.ts';

// The state's home is ./state.ts (push.ts reads it too); callers of the step find it here as well.
export { createState, type ParticleState } from './state.ts';
import { equationOfState } from '../physics/state-equation.ts';

/**
 * The CPU reference SPH step in float64: the ground truth the GPU step is tested against, and the
 * place where the equations are meant to be read. Pass for pass it has the GPU's structure:
 * grid (neighbours) → density → forces → integrate (with walls).
 *
 * Equations (Müller et al. 2003; Harada et al. 2007), for particle i with neighbours j:
 *   density     ρ_i = Σ_j m_j W_poly6(r_ij)                                  (self included)
 *   pressure    p_i = p0 + k (ρ_i − ρ0)
 *   pressure    a_i = −(1/ρ_i) Σ_j m_j (p_i + p_j) / (2 ρ_j) ∇W_spiky(r_ij)
 *   pair terms  a_i = s_i Σ_j f(i, j), each term's own (src/physics/pair-terms: Müller's viscosity,
 *               Monaghan's artificial viscosity, …)
 *   total       a_i = pressure + the pair terms + g
 *   integrate   v ← v + a dt,  x ← x + v dt                   (semi-implicit Euler)
 */

/** What one reference step computed, for comparison with the GPU. */
export interface StepRecord {
  readonly density: Float64Array;
  readonly pressure: Float64Array;
  /** Acceleration from the pressure term alone, xyz per particle. */
  readonly pressureAcceleration: Float64Array;
  /** Each pair term's acceleration alone, xyz per particle (zero where the step leaves it out). */
  readonly pairTermAccelerations: PairTermAccelerations;
  /** Total acceleration (pressure + pair terms + gravity + push), xyz per particle. */
  readonly acceleration: Float64Array;
  /** How many particles the walls put back this step (a component is counted once per axis). */
  readonly wallContacts: number;
}

/** Each pair term's acceleration, xyz per particle, by the term's id. */
export type PairTermAccelerations = Readonly<Record<PairTermId, Float64Array>>;

/**
 * The six walls as (axis, position, inward sign) at `time` (the x = min wall is the piston, if any),
 * for the ghost-wall terms.
 */
export function wallPlanes(p: SphParameters, time: number): { axis: number; position: number; inward: 1 | -1 }[] {
  const piston = pistonWall(p, time).x;
  return [0, 1, 2].flatMap((axis) => [
    { axis, position: axis === 0 ? piston : p.domain.min[axis], inward: 1 as const },
    { axis, position: p.domain.max[axis], inward: -1 as const },
  ]);
}

export function wallDistances(walls: ReturnType<typeof wallPlanes>, x: Float64Array, i: number): WallDistance[] {
  return walls.map((w) => ({ axis: w.axis, inward: w.inward, d: (x[3 * i + w.axis] - w.position) * w.inward }));
}

/**
 * ρ_i = Σ_j m W(|x_i − x_j|) with the solver's density kernel (c.kernels: poly6 for WCSPH, the
 * cubic spline for DFSPH), over the neighbour lists (which include i itself), plus the
 * ghost walls' m D(d) for each wall closer than h when wallModel is 'ghost'.
 */
export function computeDensity(state: ParticleState, neighbors: NeighborLists, c: DerivedConstants, p?: SphParameters): Float64Array {
  const { position: x, count } = state;
  const density = new Float64Array(count);
  const walls = c.walls && p ? wallPlanes(p, state.time) : [];
  for (let i = 0; i < count; i++) {
    let sum = 0;
    for (let s = neighbors.offsets[i]; s < neighbors.offsets[i + 1]; s++) {
      const j = neighbors.indices[s];
      const dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1], dz = x[3 * i + 2] - x[3 * j + 2];
      sum += c.kernels.density(dx * dx + dy * dy + dz * dz, c.kernel);
    }
    if (walls.length > 0) sum += ghostTerms(c.walls!, wallDistances(walls, x, i)).density;
    density[i] = c.particleMass * sum;
  }
  return density;
}

/** The equation of state (src/physics/state-equation.ts) of every particle. */
export function computePressure(density: Float64Array, p: SphParameters): Float64Array {
  return density.map((rho) => equationOfState(rho, p));
}

/**
 * The pressure and pair-term accelerations.
 *
 * Which density divides which term, and why:
 * - Inside each sum, m_j/ρ_j is the volume of neighbour j: the SPH estimate of a field's gradient
 *   or Laplacian at i weights each neighbour by its volume (the slides' A_S = Σ m_j A_j/ρ_j W).
 * - The sums give force densities (N/m³); dividing by ρ_i turns them into accelerations.
 * - Pressure uses (p_i + p_j)/2 instead of p_j (Müller's symmetrisation), and viscosity uses the
 *   difference v_j − v_i: with both, the force on i from j, m_i a_ij = m_i m_j (…)/(ρ_i ρ_j),
 *   is exactly minus the force on j from i, so momentum is conserved pair by pair.
 */
export function computeAccelerations(
  state: ParticleState,
  density: Float64Array,
  pressure: Float64Array,
  neighbors: NeighborLists,
  p: SphParameters,
  c: DerivedConstants,
): { pressure: Float64Array; pairTerms: PairTermAccelerations } {
  const { position: x, velocity: v, count } = state;
  const m = c.particleMass;
  const walls = c.walls ? wallPlanes(p, state.time) : [];
  const aPressure = new Float64Array(3 * count);
  const pairTerms = {} as Record<PairTermId, Float64Array>;
  for (const term of PAIR_TERMS) pairTerms[term.id] = new Float64Array(3 * count);
  const active = PAIR_TERMS.filter((term) => pairTermActive(term, p)).map((term) => ({ out: pairTerms[term.id], ...term.reference(pairTermCoefficient(term, p), p, c) }));
  const termState: ReferenceState = { velocity: v, density, mass: m, kernel: c.kernel };
  const pair: ReferencePair = { i: 0, j: 0, dx: 0, dy: 0, dz: 0, r: 0 };
  const sums = active.map(() => new Float64Array(3));
  for (let i = 0; i < count; i++) {
    let px = 0, py = 0, pz = 0;
    for (const sum of sums) sum.fill(0);
    for (let s = neighbors.offsets[i]; s < neighbors.offsets[i + 1]; s++) {
      const j = neighbors.indices[s];
      if (j === i) continue;
      const dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1], dz = x[3 * i + 2] - x[3 * j + 2];
      const r = Math.sqrt(dx * dx + dy * dy + dz * dz);
      // −m_j (p_i + p_j)/(2ρ_j) ∇W(r⃗_ij), with ∇W = g·r⃗_ij (g < 0: the gradient points from i to j).
      const fp = (-m * (pressure[i] + pressure[j]) / (2 * density[j])) * spikyGradFactor(r, c.kernel);
      px += fp * dx; py += fp * dy; pz += fp * dz;
      pair.i = i; pair.j = j; pair.dx = dx; pair.dy = dy; pair.dz = dz; pair.r = r;
      active.forEach((term, t) => term.addPair(pair, termState, sums[t]));
    }
    const invRho = 1 / density[i];
    aPressure[3 * i] = px * invRho; aPressure[3 * i + 1] = py * invRho; aPressure[3 * i + 2] = pz * invRho;
    // Ghost walls: mirror particles at ρ_i, p_i: −Σ m (p_i + p_i)/(2ρ_i) ∇W / ρ_i = −(m p_i/ρ_i²) Σ F n̂.
    if (walls.length > 0) {
      const f = ghostTerms(c.walls!, wallDistances(walls, x, i)).force;
      for (let a = 0; a < 3; a++) aPressure[3 * i + a] += -m * pressure[i] * invRho * invRho * f[a];
    }
    active.forEach((term, t) => {
      const scale = term.scale(i, termState);
      for (let a = 0; a < 3; a++) term.out[3 * i + a] = scale * sums[t][a];
    });
  }
  return { pressure: aPressure, pairTerms };
}

/** The pair terms' accelerations summed at component k (3i + axis). */
export function pairTermTotal(terms: PairTermAccelerations, k: number): number {
  let total = 0;
  for (const term of PAIR_TERMS) total += terms[term.id][k];
  return total;
}

/** Semi-implicit (symplectic) Euler: the new velocity moves the particle. */
export function integrate(state: ParticleState, acceleration: Float64Array, dt: number): void {
  const { position: x, velocity: v } = state;
  for (let k = 0; k < 3 * state.count; k++) {
    v[k] += acceleration[k] * dt;
    x[k] += v[k] * dt;
  }
}

/**
 * Box walls: a centre that got closer than s/2 to a face (wallInset) is put back at s/2 and its
 * normal velocity relative to the wall is reflected and scaled by the restitution e. Each axis is
 * handled on its own, which is what makes corners (two or three faces crossed in one step) come out
 * right. The x = min wall is the piston where there is one, at its position at `time`. Returns the
 * number of corrections.
 */
export function applyWalls(state: ParticleState, p: SphParameters, time = state.time): number {
  const { position: x, velocity: v } = state;
  const e = p.wallRestitution;
  const piston = pistonWall(p, time);
  const inset = wallInset(p);
  let contacts = 0;
  for (let i = 0; i < state.count; i++) {
    for (let a = 0; a < 3; a++) {
      const k = 3 * i + a;
      const low = (a === 0 ? piston.x : p.domain.min[a]) + inset;
      const high = p.domain.max[a] - inset;
      const wallSpeed = a === 0 ? piston.u : 0;
      if (x[k] < low) {
        x[k] = low;
        if (v[k] < wallSpeed) v[k] = wallSpeed - e * (v[k] - wallSpeed);
        contacts++;
      } else if (x[k] > high) {
        x[k] = high;
        if (v[k] > 0) v[k] = -e * v[k];
        contacts++;
      }
    }
  }
  return contacts;
}

/** One whole reference step: neighbours, density, forces (and the user's push, if any), integrate, walls. Mutates `state`. */
export function referenceStep(state: ParticleState, p: SphParameters, c: DerivedConstants = deriveConstants(p), push?: Push): StepRecord {
  const neighbors = findNeighbors(state.position, state.count, c.grid, p.smoothingRadius);
  const density = computeDensity(state, neighbors, c, p);
  const pressure = computePressure(density, p);
  const forces = computeAccelerations(state, density, pressure, neighbors, p, c);
  const acceleration = push ? pushAcceleration(state, push) : new Float64Array(3 * state.count);
  for (let i = 0; i < state.count; i++)
    for (let a = 0; a < 3; a++) {
      const k = 3 * i + a;
      acceleration[k] += forces.pressure[k] + pairTermTotal(forces.pairTerms, k) + p.gravity[a];
    }
  integrate(state, acceleration, p.timeStep);
  state.time += p.timeStep;
  const wallContacts = applyWalls(state, p);
  return {
    density,
    pressure,
    pressureAcceleration: forces.pressure,
    pairTermAccelerations: forces.pairTerms,
    acceleration,
    wallContacts,
  };
}
