import { ghostTerms } from '../physics/walls.ts';
import { deriveConstants, dfsphSettings, pistonWall, wallInset, type DerivedConstants, type SphParameters } from '../physics/parameters.ts';
import { densityCorrectionWeight, DIVERGENCE_DENSE_RATIO, jacobiNeighbourBound, JACOBI_RELAXATION, MIN_DENSITY_ITERATIONS, MIN_DIVERGENCE_ITERATIONS, SURFACE_DENSITY_RATIO, WARM_START_FRACTION } from '../physics/dfsph.ts';
import { findNeighbors, type NeighborLists } from './neighbors.ts';
import { decompressionTarget } from '../physics/decompression.ts';
import { applyWalls, computeAccelerations, pairTermTotal, computeDensity, wallDistances, wallPlanes } from './sph.ts';
import type { ParticleState } from './state.ts';

/**
 * The float64 reference of the DFSPH step (Bender & Koschier, SCA 2015 and IEEE TVCG 2017), pass
 * for pass the GPU's (src/sim/passes/dfsph-*.ts, shaders/dfsph-*.wgsl):
 *   neighbours → density → factor → divergence solve → non-pressure forces → v* → density solve
 *   → positions and walls (the velocities as the walls leave them: clampedVelocity).
 *
 * For particle i with neighbours j (mass m each) and the ghost walls' gradient sum
 * G_i = Σ_ghosts ∇W_ib (src/physics/walls.ts):
 *   density rate  Dρ_i/Dt = Σ_j m (v_i − v_j)·∇W_ij + m (v_i − v_wall)·G_i
 *   factor        α'_i = 1 / (|Σ_j m ∇W_ij + m G_i|² + Σ_j |m ∇W_ij|²)      (eq. 11 over ρ_i)
 *                 × min(1, n_max/n_i)  (n_i neighbours; jacobiNeighbourBound: dense starts only)
 *   correction    Δv_i = −Σ_j m (s_i + s_j) ∇W_ij − m s_i G_i              (eq. 9, s_i = dt κ_i/ρ_i)
 * With α' the Jacobi diagonal and ω = JACOBI_RELAXATION (src/physics/dfsph.ts), s_i is the
 * relaxed correction of particle i's own error:
 *   divergence solve  s_i = ω Dρ_i/Dt · α'_i        until mean |Dρ/Dt| dt/ρ0 ≤ η_v
 *   density solve     S_i ← max(S_i + ω_k ω (ρ*_i − ρ_t)/dt · α'_i + (ω_k − 1) s_i, 0),  ρ*_i = ρ_i + dt Dρ_i/Dt(v*),
 *                     ρ_t = max(ρ0, ρ_i − R dt ρ0) (R = DECOMPRESSION_RATE, src/physics/decompression.ts: ρ0 unless the start is far denser),
 *                     s_i the last correction, ω_k the Chebyshev weight of correction k (densityCorrectionWeight),
 *                     until the mean complementarity residual ≤ η: |ρ*_i − ρ_t|/ρ0 where S_i > 0,
 *                     max(ρ*_i − ρ_t, 0)/ρ0 where S_i = 0
 * The density solve's accumulated stiffness S_i (a pressure: a liquid is not pulled together by
 * the air) stays ≥ 0, and where it is positive the particle is held at ρ0: a projected Jacobi
 * iteration of the complementarity problem 0 ≤ S ⊥ ρ0 − ρ* ≥ 0. The projection lets a solve
 * take back what its warm start over-pushed (the paper's compression-only update cannot, and its
 * full warm start then heats a still tank: measured 2.5e-4 J against 4e-6 J in 0.6 s). The
 * divergence solve corrects compression only at a free surface (ρ_i below SURFACE_DENSITY_RATIO
 * ρ0), both signs inside, and nothing where ρ_i is above DIVERGENCE_DENSE_RATIO ρ0 (the density
 * solve is expanding such a particle). Each solve starts from WARM_START_FRACTION of the stiffness the
 * particle accumulated in the previous step, where the particle is inside the fluid now.
 * The ghosts are walls: they do not move (except the piston's) and take the particle's own s.
 */

/** The particle state and the stiffness each particle accumulated in the last step (the warm start). */
export interface DfsphState extends ParticleState {
  /** Per particle: the divergence solve's accumulated s. */
  readonly divergenceStiffness: Float64Array;
  /** Per particle: the density solve's accumulated s. */
  readonly densityStiffness: Float64Array;
}
// (densityStiffness is kept per unit dt: the velocity correction that holds a pressure grows with
// the step, so the warm start scales it to the next step's dt.)

export interface SolveRecord {
  /** Corrections applied (the warm start not counted). */
  readonly iterations: number;
  /** The mean error the solve stopped at. */
  readonly error: number;
}

export interface DfsphStepRecord {
  readonly density: Float64Array;
  /** ρ*_i = ρ_i + dt Dρ_i/Dt of the final velocities: the density solve's prediction of the next step's density. */
  readonly predictedDensity: Float64Array;
  /** α'_i. */
  readonly factor: Float64Array;
  readonly divergenceSolve: SolveRecord;
  readonly densitySolve: SolveRecord;
  /** Velocities after the divergence solve, xyz per particle. */
  readonly divergenceFreeVelocity: Float64Array;
  /** The pair terms (viscosity, artificial viscosity, …) and gravity, xyz per particle. */
  readonly nonPressureAcceleration: Float64Array;
  readonly wallContacts: number;
}

export function createDfsphState(state: ParticleState): DfsphState {
  return { ...state, divergenceStiffness: new Float64Array(state.count), densityStiffness: new Float64Array(state.count) };
}

interface SolveContext {
  readonly state: DfsphState;
  readonly neighbors: NeighborLists;
  readonly density: Float64Array;
  readonly factor: Float64Array;
  /** G_i, xyz per particle. */
  readonly ghost: Float64Array;
  readonly p: SphParameters;
  readonly c: DerivedConstants;
  readonly dt: number;
}

/** α'_i and G_i. */
function computeFactor(state: ParticleState, neighbors: NeighborLists, p: SphParameters, c: DerivedConstants): { factor: Float64Array; ghost: Float64Array } {
  const { position: x, count } = state;
  const m = c.particleMass;
  const factor = new Float64Array(count);
  const ghost = new Float64Array(3 * count);
  const walls = c.walls ? wallPlanes(p, state.time) : [];
  const neighbourBound = jacobiNeighbourBound(p.smoothingRadius, p.particleSpacing);
  for (let i = 0; i < count; i++) {
    let gx = 0, gy = 0, gz = 0, squares = 0, n = 0;
    for (let s = neighbors.offsets[i]; s < neighbors.offsets[i + 1]; s++) {
      const j = neighbors.indices[s];
      const dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1], dz = x[3 * i + 2] - x[3 * j + 2];
      const r2 = dx * dx + dy * dy + dz * dz;
      if (r2 > 0) n++;
      const f = m * c.kernels.gradient(Math.sqrt(r2), c.kernel);
      gx += f * dx; gy += f * dy; gz += f * dz;
      squares += f * f * (dx * dx + dy * dy + dz * dz);
    }
    if (walls.length > 0) ghost.set(ghostTerms(c.walls!, wallDistances(walls, x, i)).force, 3 * i);
    const tx = gx + m * ghost[3 * i], ty = gy + m * ghost[3 * i + 1], tz = gz + m * ghost[3 * i + 2];
    const denominator = tx * tx + ty * ty + tz * tz + squares;
    factor[i] = denominator > 0 ? Math.min(1, neighbourBound / Math.max(n, 1)) / denominator : 0;
  }
  return { factor, ghost };
}

/**
 * Component k (3i + axis) of the velocity the step will move particle i with: v, except where
 * x + dt v would leave the box the walls keep centres in (s/2 inside each face, the piston's where
 * it will be at the step's end), there the velocity that reaches the box's face. The walls put such
 * a particle back on that face (applyWalls), so this is the displacement it makes; the density
 * rate of both solves uses it, so that the density the solve predicts is the one the clamped
 * positions will have (shaders/wall-contact.wgsl, wallClampedVelocity).
 */
function clampedVelocity(ctx: SolveContext, v: Float64Array, k: number): number {
  const axis = k % 3;
  const x = ctx.state.position[k];
  const inset = wallInset(ctx.p);
  const low = (axis === 0 ? pistonWall(ctx.p, ctx.state.time + ctx.dt).x : ctx.p.domain.min[axis]) + inset;
  const high = ctx.p.domain.max[axis] - inset;
  return Math.min(Math.max(v[k], (low - x) / ctx.dt), (high - x) / ctx.dt);
}

/** Dρ_i/Dt of the velocities v (xyz per particle), as the walls will let the particles move. */
function densityRate(ctx: SolveContext, v: Float64Array, i: number): number {
  const { position: x } = ctx.state;
  const { neighbors, c } = ctx;
  const m = c.particleMass;
  const vi = [clampedVelocity(ctx, v, 3 * i), clampedVelocity(ctx, v, 3 * i + 1), clampedVelocity(ctx, v, 3 * i + 2)];
  let rate = 0;
  for (let s = neighbors.offsets[i]; s < neighbors.offsets[i + 1]; s++) {
    const j = neighbors.indices[s];
    const dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1], dz = x[3 * i + 2] - x[3 * j + 2];
    const f = c.kernels.gradient(Math.sqrt(dx * dx + dy * dy + dz * dz), c.kernel);
    rate +=
      m * f * ((vi[0] - clampedVelocity(ctx, v, 3 * j)) * dx + (vi[1] - clampedVelocity(ctx, v, 3 * j + 1)) * dy + (vi[2] - clampedVelocity(ctx, v, 3 * j + 2)) * dz);
  }
  // The x = min wall moves with the piston: the ghosts' x gradient is attributed to the nearer x wall.
  const piston = pistonWall(ctx.p, ctx.state.time);
  const wallU = x[3 * i] - piston.x < ctx.p.domain.max[0] - x[3 * i] ? piston.u : 0;
  const g = ctx.ghost;
  rate += m * ((vi[0] - wallU) * g[3 * i] + vi[1] * g[3 * i + 1] + vi[2] * g[3 * i + 2]);
  return rate;
}

/** Δv of the stiffnesses s, added to v. */
function applyStiffness(ctx: SolveContext, v: Float64Array, s: Float64Array): void {
  const { position: x, count } = ctx.state;
  const { neighbors, c, ghost } = ctx;
  const m = c.particleMass;
  const dv = new Float64Array(3 * count);
  for (let i = 0; i < count; i++) {
    let ax = 0, ay = 0, az = 0;
    for (let k = neighbors.offsets[i]; k < neighbors.offsets[i + 1]; k++) {
      const j = neighbors.indices[k];
      const dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1], dz = x[3 * i + 2] - x[3 * j + 2];
      const f = (s[i] + s[j]) * c.kernels.gradient(Math.sqrt(dx * dx + dy * dy + dz * dz), c.kernel);
      ax += f * dx; ay += f * dy; az += f * dz;
    }
    dv[3 * i] = -m * (ax + s[i] * ghost[3 * i]);
    dv[3 * i + 1] = -m * (ay + s[i] * ghost[3 * i + 1]);
    dv[3 * i + 2] = -m * (az + s[i] * ghost[3 * i + 2]);
  }
  for (let k = 0; k < 3 * count; k++) v[k] += dv[k];
}

/**
 * One solve on v (modified), which the caller has warm-started with `accumulated`: corrections
 * until the mean error is at most the tolerance after the minimum number of corrections, or the
 * maximum is reached. `accumulated` gets every correction's s added (it holds the warm start on
 * entry).
 */
function solve(ctx: SolveContext, kind: 'divergence' | 'density', v: Float64Array, accumulated: Float64Array): SolveRecord {
  const { count } = ctx.state;
  const { p, dt, density, factor } = ctx;
  const settings = dfsphSettings(p);
  const rho0 = p.restDensity;
  const tolerance = kind === 'density' ? settings.densityTolerance : settings.divergenceTolerance;
  const minIterations = kind === 'density' ? MIN_DENSITY_ITERATIONS : MIN_DIVERGENCE_ITERATIONS;
  const s = new Float64Array(count);
  for (let iteration = 0; ; iteration++) {
    let errorSum = 0;
    const omega = densityCorrectionWeight(iteration);
    for (let i = 0; i < count; i++) {
      const rate = densityRate(ctx, v, i);
      if (kind === 'density') {
        // s still holds the last correction (zero before the first, whose ω is 1).
        const excess = density[i] + dt * rate - decompressionTarget(density[i], rho0, dt);
        const held = Math.max(accumulated[i] + omega * JACOBI_RELAXATION * (excess / dt) * factor[i] + (omega - 1) * s[i], 0);
        s[i] = held - accumulated[i];
        errorSum += (accumulated[i] > 0 ? Math.abs(excess) : Math.max(excess, 0)) / rho0;
      } else {
        // A particle far denser than ρ0 is the density solve's to expand (DIVERGENCE_DENSE_RATIO).
        if (density[i] > DIVERGENCE_DENSE_RATIO * rho0) { s[i] = 0; continue; }
        const r = density[i] < SURFACE_DENSITY_RATIO * rho0 ? Math.max(rate, 0) : rate;
        s[i] = JACOBI_RELAXATION * r * factor[i];
        errorSum += (Math.abs(r) * dt) / rho0;
      }
    }
    const error = errorSum / count;
    if ((error <= tolerance && iteration >= minIterations) || iteration >= settings.maxIterations) return { iterations: iteration, error };
    applyStiffness(ctx, v, s);
    for (let i = 0; i < count; i++) accumulated[i] += s[i];
  }
}

/** One DFSPH step of p.timeStep. Mutates `state` (positions, velocities, time, warm start). */
export function dfsphStep(state: DfsphState, p: SphParameters, c: DerivedConstants = deriveConstants(p)): DfsphStepRecord {
  const { count } = state;
  const dt = p.timeStep;
  const neighbors = findNeighbors(state.position, state.count, c.grid, p.smoothingRadius);
  const density = computeDensity(state, neighbors, c, p);
  const { factor, ghost } = computeFactor(state, neighbors, p, c);
  const ctx: SolveContext = { state, neighbors, density, factor, ghost, p, c, dt };
  const inside = (i: number) => (density[i] >= SURFACE_DENSITY_RATIO * p.restDensity ? 1 : 0);
  const divergenceStiffness = state.divergenceStiffness.map((s, i) => inside(i) * WARM_START_FRACTION.divergence * s);
  const densityStiffness = state.densityStiffness.map((s, i) => inside(i) * WARM_START_FRACTION.density * s * dt);

  const v = state.velocity;
  // The divergence solve's warm start (on the GPU in the factor pass, whose loop has the pairs).
  applyStiffness(ctx, v, divergenceStiffness);
  const divergence = solve(ctx, 'divergence', v, divergenceStiffness);
  const divergenceFreeVelocity = Float64Array.from(v);

  const forces = computeAccelerations(state, density, new Float64Array(count), neighbors, p, c);
  const nonPressureAcceleration = new Float64Array(3 * count);
  for (let k = 0; k < 3 * count; k++) {
    nonPressureAcceleration[k] = pairTermTotal(forces.pairTerms, k) + p.gravity[k % 3];
    v[k] += dt * nonPressureAcceleration[k];
  }
  // The density solve's warm start (its own pass on the GPU: it needs v*).
  applyStiffness(ctx, v, densityStiffness);
  const densityRecord = solve(ctx, 'density', v, densityStiffness);
  const predictedDensity = density.map((rho, i) => rho + dt * densityRate(ctx, v, i));

  // The velocity the walls leave, the one the solves predicted with, moves the particles and is
  // kept (no restitution: it would turn the push into a wall the solve gives a particle resting on
  // it, which the clamp takes back in the prediction, into a velocity no solve saw).
  const moved = Float64Array.from(v, (_, k) => clampedVelocity(ctx, v, k));
  v.set(moved);
  for (let k = 0; k < 3 * count; k++) state.position[k] += dt * v[k];
  state.time += dt;
  const wallContacts = applyWalls(state, p);
  state.divergenceStiffness.set(divergenceStiffness);
  state.densityStiffness.set(densityStiffness.map((s) => s / dt));
  return { density, predictedDensity, factor, divergenceSolve: divergence, densitySolve: densityRecord, divergenceFreeVelocity, nonPressureAcceleration, wallContacts };
}

/** Dρ_i/Dt of the state as it is, per particle (the rate both solves predict the density with). */
export function densityRates(state: ParticleState, p: SphParameters, c: DerivedConstants = deriveConstants(p)): { density: Float64Array; rate: Float64Array } {
  const neighbors = findNeighbors(state.position, state.count, c.grid, p.smoothingRadius);
  const density = computeDensity(state, neighbors, c, p);
  const { factor, ghost } = computeFactor(state, neighbors, p, c);
  const ctx: SolveContext = { state: createDfsphState(state), neighbors, density, factor, ghost, p, c, dt: p.timeStep };
  return { density, rate: density.map((_, i) => densityRate(ctx, state.velocity, i)) };
}

/** The divergence solve's error measure of the state as it is: mean |Dρ/Dt| dt/ρ0 (compression only at a free surface). */
export function meanDivergenceError(state: ParticleState, p: SphParameters, c: DerivedConstants = deriveConstants(p)): number {
  const { density, rate } = densityRates(state, p, c);
  let sum = 0;
  for (let i = 0; i < state.count; i++) {
    const r = density[i] < SURFACE_DENSITY_RATIO * p.restDensity ? Math.max(rate[i], 0) : rate[i];
    sum += (Math.abs(r) * p.timeStep) / p.restDensity;
  }
  return sum / state.count;
}
