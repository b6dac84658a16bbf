import { poly6, spikyGradFactor } from '../physics/kernels.ts';
import { ghostTerms } from '../physics/walls.ts';
import { pbfConstants, ARTIFICIAL_PRESSURE_EXPONENT, type PbfConstants } from '../physics/pbf.ts';
import { decompressionTarget } from '../physics/decompression.ts';
import { deriveConstants, pbfSettings, pistonWall, wallInset, type DerivedConstants, type SphParameters } from '../physics/parameters.ts';
import { findNeighbors, type NeighborLists } from './neighbors.ts';
import { pushAcceleration, type Push } from './push.ts';
import { wallDistances, wallPlanes } from './sph.ts';
import type { ParticleState } from './state.ts';

/**
 * The float64 reference of the position-based fluids step (Macklin & Müller, "Position Based
 * Fluids", ACM TOG 32(4), 2013), pass for pass the GPU's (src/sim/passes/pbf-*.ts,
 * shaders/pbf-*.wgsl):
 *   predict → neighbours at the predicted positions → (λ → Δp) × iterations → velocity, XSPH.
 *
 * With m the particle mass, ρ0 the rest density, the ghost walls' density D_i and kernel-gradient
 * sum G_i = Σ_ghosts ∇W_ib (src/physics/walls.ts), poly6 W and the spiky gradient ∇W:
 *   predict     v*_i = v_i + dt (g + a_push),  x*_i = x_i + dt v*_i
 *   constraint  C_i = max(ρ_i − ρ_t,i, 0)/ρ0,  ρ_i = Σ_j m W_ij + m D_i   (self included),
 *               ρ_t,i = max(ρ0, ρ*_i − R dt ρ0): ρ0 unless the start is far denser (ρ*_i at the
 *               predicted positions, R = DECOMPRESSION_RATE, src/physics/decompression.ts)
 *   gradients   ∇_i C_i = (m/ρ0)(Σ_j ∇W_ij + G_i),  ∇_j C_i = −(m/ρ0) ∇W_ij
 *   multiplier  λ_i = −C_i / (|∇_i C_i|² + Σ_j |∇_j C_i|² + ε)                      (eq. 11)
 *   correction  Δp_i = (m/ρ0) [Σ_j (λ_i + λ_j + s_corr,ij) ∇W_ij + λ_i G_i]            (eq. 12, 14)
 *               s_corr,ij = −(k/D_rest) (W_ij / W(Δq))ⁿ                               (eq. 13)
 *               p_i ← p_i + Δp_i, then the walls: the centre is kept s/2 inside each face
 *   velocity    v_i = (p_i − x_i)/dt = v*_i + (p_i − x*_i)/dt
 *   XSPH        v_i ← v_i + c Σ_j (m/ρ_j)(v_j − v_i) W_ij                               (eq. 17)
 *   vorticity   ω_i = Σ_j (m/ρ_j) ∇W_ij × (v_j − v_i),  η_i = Σ_j (m/ρ_j)(|ω_j| − |ω_i|) ∇W_ij,
 *               v_i ← v_i + dt ε (η_i/|η_i| × ω_i)                                     (eq. 15–16; ε > 0 only)
 *   position    x_i ← p_i
 * The constraint is one-sided (C ≥ 0): a liquid is not pulled together by the air. The paper's
 * is two-sided, which draws a particle at a free surface (part of its support empty) into the
 * fluid; its artificial pressure s_corr then keeps such particles from clumping. Two-sided, the
 * dam break's thin front is held back (RMS Z 0.126 against 0.080 one-sided, 8,000 particles;
 * docs/solvers.md). One-sided there is no negative pressure and no tensile instability for
 * s_corr to counter: it only pushes particles apart, and a still column expanded by 2–3 % in
 * 0.3 s with it; so it is off by default (PBF_DEFAULTS). The multipliers of one iteration are all
 * computed from the same positions, and the corrections applied together (Jacobi, as on the GPU).
 * The neighbours are those within h at the predicted positions, kept through the iterations (as
 * in the paper); a pair that moves apart past h then contributes nothing. The ghosts are walls:
 * they take the particle's own λ, and only ∇_i C_i sees them. Walls are a position projection:
 * a particle put back onto the wall gets the wall's normal velocity (no restitution), because its
 * velocity is its displacement over the step.
 */

export interface PbfStepRecord {
  /** x*_i, xyz per particle. */
  readonly predicted: Float64Array;
  /** ρ_i at the predicted positions (what the density pass computes). */
  readonly predictedDensity: Float64Array;
  /** ρ_i of each iteration's multipliers; the last one's is the XSPH density. */
  readonly iterationDensity: Float64Array[];
  /** λ_i of each iteration. */
  readonly lambda: Float64Array[];
  /** The mean of C_i (the compression) over the particles, at each iteration's multipliers. */
  readonly meanConstraint: number[];
  /** The velocities before XSPH, xyz per particle. */
  readonly positionVelocity: Float64Array;
  /** The step's pressure p_i = −ρ0 Σ_k λ_i/dt² [Pa]: the corrections (m/ρ0) Σ_j (λ_i + λ_j) ∇W_ij are −dt² Σ_j m (p_i + p_j)/ρ0² ∇W_ij. */
  readonly pressure: Float64Array;
}

/** The artificial pressure s_corr of a pair at distance² r2 (zero with k = 0 and beyond h). */
function artificialPressure(r2: number, c: DerivedConstants, pbf: PbfConstants): number {
  if (pbf.artificialPressureScale === 0) return 0;
  const ratio = poly6(r2, c.kernel) * pbf.inverseKernelAtDeltaQ;
  return -pbf.artificialPressureScale * ratio ** ARTIFICIAL_PRESSURE_EXPONENT;
}

/** The box walls of PBF: each coordinate clamped to s/2 inside the faces (the x = min face is the piston, where it will be at `time`). */
export function projectOntoWalls(x: Float64Array, i: number, p: SphParameters, time: number): void {
  const inset = wallInset(p);
  const piston = pistonWall(p, time).x;
  for (let a = 0; a < 3; a++) {
    const low = (a === 0 ? piston : p.domain.min[a]) + inset;
    const high = p.domain.max[a] - inset;
    x[3 * i + a] = Math.min(Math.max(x[3 * i + a], low), high);
  }
}

/** ρ_i and λ_i at positions `x` (one iteration's multipliers). */
export function pbfMultipliers(
  x: Float64Array,
  count: number,
  neighbors: NeighborLists,
  p: SphParameters,
  c: DerivedConstants,
  pbf: PbfConstants,
  time: number,
  /** ρ_t,i; ρ0 for every particle where omitted. */
  target?: Float64Array,
): { density: Float64Array; lambda: Float64Array } {
  const m = c.particleMass;
  const scale = m / p.restDensity;
  const walls = c.walls ? wallPlanes(p, time) : [];
  const density = new Float64Array(count);
  const lambda = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    let sum = 0;
    let gx = 0, gy = 0, gz = 0, squares = 0;
    for (let s = neighbors.offsets[i]; s < neighbors.offsets[i + 1]; s++) {
      const j = neighbors.indices[s];
      const dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1], dz = x[3 * i + 2] - x[3 * j + 2];
      const r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= c.kernel.h2) continue;
      sum += poly6(r2, c.kernel);
      if (j === i || r2 === 0) continue;
      const f = scale * spikyGradFactor(Math.sqrt(r2), c.kernel);
      gx += f * dx; gy += f * dy; gz += f * dz;
      squares += f * f * r2;
    }
    if (walls.length > 0) {
      const ghost = ghostTerms(c.walls!, wallDistances(walls, x, i));
      sum += ghost.density;
      gx += scale * ghost.force[0]; gy += scale * ghost.force[1]; gz += scale * ghost.force[2];
    }
    const rho = m * sum;
    density[i] = rho;
    const constraint = Math.max(rho - (target ? target[i] : p.restDensity), 0) / p.restDensity;
    lambda[i] = -constraint / (gx * gx + gy * gy + gz * gz + squares + pbf.epsilon);
  }
  return { density, lambda };
}

/** One iteration's corrections: the positions after Δp and the walls (a new array; `x` is read only). */
export function pbfCorrect(
  x: Float64Array,
  count: number,
  lambda: Float64Array,
  neighbors: NeighborLists,
  p: SphParameters,
  c: DerivedConstants,
  pbf: PbfConstants,
  time: number,
  wallTime: number,
): Float64Array {
  const scale = c.particleMass / p.restDensity;
  const walls = c.walls ? wallPlanes(p, time) : [];
  const out = Float64Array.from(x);
  for (let i = 0; i < count; i++) {
    let dx0 = 0, dy0 = 0, dz0 = 0;
    for (let s = neighbors.offsets[i]; s < neighbors.offsets[i + 1]; s++) {
      const j = neighbors.indices[s];
      if (j === i) continue;
      const dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1], dz = x[3 * i + 2] - x[3 * j + 2];
      const r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= c.kernel.h2 || r2 === 0) continue;
      const f = (lambda[i] + lambda[j] + artificialPressure(r2, c, pbf)) * spikyGradFactor(Math.sqrt(r2), c.kernel);
      dx0 += f * dx; dy0 += f * dy; dz0 += f * dz;
    }
    if (walls.length > 0) {
      const g = ghostTerms(c.walls!, wallDistances(walls, x, i)).force;
      dx0 += lambda[i] * g[0]; dy0 += lambda[i] * g[1]; dz0 += lambda[i] * g[2];
    }
    out[3 * i] += scale * dx0;
    out[3 * i + 1] += scale * dy0;
    out[3 * i + 2] += scale * dz0;
    projectOntoWalls(out, i, p, wallTime);
  }
  return out;
}

/** One whole PBF step at dt = p.timeStep (the user's push, if any, with gravity). Mutates `state`. */
export function pbfStep(state: ParticleState, p: SphParameters, c: DerivedConstants = deriveConstants(p), push?: Push): PbfStepRecord {
  const settings = pbfSettings(p);
  const pbf = pbfConstants(settings, p.particleSpacing, p.smoothingRadius, c.particleMass, p.restDensity);
  const dt = p.timeStep;
  const n = state.count;
  const { position: x, velocity: v } = state;
  // Predict.
  const a = push ? pushAcceleration(state, push) : new Float64Array(3 * n);
  const predictedVelocity = new Float64Array(3 * n);
  const predicted = new Float64Array(3 * n);
  for (let k = 0; k < 3 * n; k++) {
    predictedVelocity[k] = v[k] + dt * (a[k] + p.gravity[k % 3]);
    predicted[k] = x[k] + dt * predictedVelocity[k];
  }
  // The neighbours, and the density pass's density, at the predicted positions (the walls where they are now).
  const neighbors = findNeighbors(predicted, n, c.grid, p.smoothingRadius);
  const predictedDensity = pbfMultipliers(predicted, n, neighbors, p, c, pbf, state.time).density;
  const target = predictedDensity.map((rho) => decompressionTarget(rho, p.restDensity, dt));
  // The constraint iterations; the walls' sums at the piston's position now, the projection at its end-of-step position.
  let positions: Float64Array = predicted;
  const iterationDensity: Float64Array[] = [];
  const lambdas: Float64Array[] = [];
  const meanConstraint: number[] = [];
  for (let iteration = 0; iteration < settings.iterations; iteration++) {
    const { density, lambda } = pbfMultipliers(positions, n, neighbors, p, c, pbf, state.time, target);
    iterationDensity.push(density);
    lambdas.push(lambda);
    meanConstraint.push(density.reduce((s, rho, i) => s + Math.max(rho - target[i], 0), 0) / n / p.restDensity);
    positions = pbfCorrect(positions, n, lambda, neighbors, p, c, pbf, state.time, state.time + dt);
  }
  // Velocities from the displacement, then XSPH with the last iteration's densities.
  const positionVelocity = new Float64Array(3 * n);
  for (let k = 0; k < 3 * n; k++) positionVelocity[k] = predictedVelocity[k] + (positions[k] - predicted[k]) / dt;
  const density = iterationDensity[iterationDensity.length - 1];
  const pressure = new Float64Array(n);
  for (const lambda of lambdas) for (let i = 0; i < n; i++) pressure[i] -= (p.restDensity * lambda[i]) / (dt * dt);
  for (let i = 0; i < n; i++) {
    let sx = 0, sy = 0, sz = 0;
    if (settings.xsph > 0) {
      for (let s = neighbors.offsets[i]; s < neighbors.offsets[i + 1]; s++) {
        const j = neighbors.indices[s];
        if (j === i) continue;
        const dx = positions[3 * i] - positions[3 * j], dy = positions[3 * i + 1] - positions[3 * j + 1], dz = positions[3 * i + 2] - positions[3 * j + 2];
        const r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= c.kernel.h2) continue;
        const w = (c.particleMass / density[j]) * poly6(r2, c.kernel);
        sx += w * (positionVelocity[3 * j] - positionVelocity[3 * i]);
        sy += w * (positionVelocity[3 * j + 1] - positionVelocity[3 * i + 1]);
        sz += w * (positionVelocity[3 * j + 2] - positionVelocity[3 * i + 2]);
      }
    }
    v[3 * i] = positionVelocity[3 * i] + settings.xsph * sx;
    v[3 * i + 1] = positionVelocity[3 * i + 1] + settings.xsph * sy;
    v[3 * i + 2] = positionVelocity[3 * i + 2] + settings.xsph * sz;
  }
  if (settings.vorticity > 0) confineVorticity(positions, v, density, neighbors, c, settings.vorticity * dt);
  x.set(positions);
  state.time += dt;
  return { predicted, predictedDensity, iterationDensity, lambda: lambdas, meanConstraint, positionVelocity, pressure };
}

/** The vorticity confinement of the step's final state, in place: v_i += scale (N_i × ω_i), scale = ε dt. */
function confineVorticity(x: Float64Array, v: Float64Array, density: Float64Array, neighbors: NeighborLists, c: DerivedConstants, scale: number): void {
  const n = density.length;
  const m = c.particleMass;
  // Σ_j (m/ρ_j) f(j) ∇W_ij over i's neighbours, f(j) given the pair's gradient.
  const pairSum = (i: number, term: (j: number, g: [number, number, number]) => [number, number, number]): [number, number, number] => {
    const out: [number, number, number] = [0, 0, 0];
    for (let s = neighbors.offsets[i]; s < neighbors.offsets[i + 1]; s++) {
      const j = neighbors.indices[s];
      if (j === i) continue;
      const d = [x[3 * i] - x[3 * j], x[3 * i + 1] - x[3 * j + 1], x[3 * i + 2] - x[3 * j + 2]];
      const r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (r2 >= c.kernel.h2 || r2 === 0) continue;
      const f = (m / density[j]) * spikyGradFactor(Math.sqrt(r2), c.kernel);
      const t = term(j, [f * d[0], f * d[1], f * d[2]]);
      out[0] += t[0]; out[1] += t[1]; out[2] += t[2];
    }
    return out;
  };
  const cross = (a: readonly number[], b: readonly number[]): [number, number, number] => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const omega: [number, number, number][] = [];
  for (let i = 0; i < n; i++) omega.push(pairSum(i, (j, g) => cross(g, [v[3 * j] - v[3 * i], v[3 * j + 1] - v[3 * i + 1], v[3 * j + 2] - v[3 * i + 2]])));
  const size = omega.map((w) => Math.hypot(...w));
  for (let i = 0; i < n; i++) {
    const eta = pairSum(i, (j, g) => [(size[j] - size[i]) * g[0], (size[j] - size[i]) * g[1], (size[j] - size[i]) * g[2]]);
    const length = Math.hypot(...eta);
    if (length === 0) continue;
    const a = cross([eta[0] / length, eta[1] / length, eta[2] / length], omega[i]);
    for (let k = 0; k < 3; k++) v[3 * i + k] += scale * a[k];
  }
}
