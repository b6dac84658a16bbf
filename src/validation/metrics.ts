import { deriveConstants, solverOf, type SphParameters } from '../physics/parameters.ts';
import { findNeighbors } from '../reference/neighbors.ts';
import { computeDensity } from '../reference/sph.ts';
import { forceSoundSpeed2 } from '../physics/timestep.ts';
import { GATE_RELEASE_SHIFT, MARTIN_MOYCE_A, SURGE_N2_2 } from './martin-moyce.ts';
import { equationOfState } from '../physics/state-equation.ts';

/**
 * Error measures of the validation cases (the report, bench.html and the live overlay all use
 * these definitions; the overlay's GPU reductions are tested against them).
 */

/** A particle state as read back: xyz(w) positions, velocities, densities. */
export interface ParticleSample {
  readonly count: number;
  /** Floats per particle in positions/velocities (4 for the GPU's vec4 buffers, 3 for xyz). */
  readonly stride: number;
  readonly positions: ArrayLike<number>;
  readonly velocities?: ArrayLike<number>;
  readonly density: ArrayLike<number>;
  /**
   * The pressure [Pa] the solver applied, where it is not the equation of state's (DFSPH:
   * readDfsphPressure in src/sim/probe.ts). Without it the pressure is p0 + k(ρ − ρ0).
   */
  readonly pressure?: ArrayLike<number>;
}

/**
 * The surge front: the largest x among particles whose SPH density is at least FRONT_DENSITY ×
 * ρ0. A particle in the body of the fluid, even on its surface, sums at least about half of a full
 * neighbourhood; a detached droplet, a single particle, only its own W(0) (0.2 ρ0 at h = 2s), so
 * spray ahead of the surge does not count as the front.
 */
export const FRONT_DENSITY = 0.4;

/**
 * The density the front criterion reads, the same whichever solver ran: Müller's poly6 sum at the
 * sample's positions (float64, with the ghost walls' density where the run has ghost walls; for a
 * WCSPH run, the density its step computed). The threshold is set by poly6 at h = 2s: a lone
 * particle reads 0.2 ρ0, the middle one of three in a row at the spacing 0.36 ρ0. The cubic spline
 * DFSPH sums with reads 0.32 ρ0 and 0.48 ρ0 there (a pair 0.40 ρ0): with its own density, droplets
 * of a few particles ahead of the surge would count as the front.
 */
export function frontDensity(s: { readonly count: number; readonly stride: number; readonly positions: ArrayLike<number> }, p: SphParameters, time = 0): Float64Array {
  const slides: SphParameters = { ...p, solver: 'wcsph' };
  const c = deriveConstants(slides);
  const position = new Float64Array(3 * s.count);
  for (let i = 0; i < s.count; i++) for (let k = 0; k < 3; k++) position[3 * i + k] = s.positions[s.stride * i + k];
  const state = { count: s.count, position, velocity: new Float64Array(3 * s.count), time };
  return computeDensity(state, findNeighbors(position, s.count, c.grid, p.smoothingRadius), c, slides);
}

export function surgeFront(s: ParticleSample, restDensity: number, threshold = FRONT_DENSITY): number {
  let front = -Infinity;
  for (let i = 0; i < s.count; i++) if (s.density[i] >= threshold * restDensity) front = Math.max(front, s.positions[s.stride * i]);
  return front;
}

/**
 * The surge front of a run's sample at `time`, by the one criterion for every solver: WCSPH's own
 * density is poly6's already; another solver's sample is read with frontDensity.
 */
export function runSurgeFront(s: ParticleSample, p: SphParameters, time: number): number {
  const density = solverOf(p) === 'wcsph' ? s.density : frontDensity(s, p, time);
  return surgeFront({ ...s, density }, p.restDensity);
}

/** T = t √(2g/a) and Z = x/a of the Martin & Moyce n² = 2 experiment. */
export function dimensionless(t: number, x: number, g: number, a = MARTIN_MOYCE_A): { T: number; Z: number } {
  return { T: t * Math.sqrt((2 * g) / a), Z: x / a };
}

export interface FrontComparison {
  /** RMS of Z_sim − Z_exp over the experimental points the run covers. */
  readonly rms: number;
  /** How many experimental points were compared. */
  readonly points: number;
  /** The shift added to the simulated T (the gate release). */
  readonly shift: number;
}

/**
 * Compares a simulated front curve (t [s], x [m]) with Martin & Moyce (n² = 2): the simulated
 * Z(T + shift) is interpolated linearly at each experimental T inside the simulated range.
 */
export function compareWithExperiment(
  curve: readonly { t: number; x: number }[],
  g: number,
  options: { shift?: number; data?: readonly (readonly [number, number])[]; a?: number } = {},
): FrontComparison {
  const shift = options.shift ?? GATE_RELEASE_SHIFT;
  const data = options.data ?? SURGE_N2_2;
  const simulated = curve.map(({ t, x }) => {
    const d = dimensionless(t, x, g, options.a);
    return { T: d.T + shift, Z: d.Z };
  });
  let sum = 0, points = 0;
  for (const [T, Z] of data) {
    const k = simulated.findIndex((p) => p.T >= T);
    if (k <= 0) continue;
    const p = simulated[k - 1], q = simulated[k];
    const z = p.Z + ((q.Z - p.Z) * (T - p.T)) / (q.T - p.T);
    sum += (z - Z) ** 2;
    points++;
  }
  return { rms: points > 0 ? Math.sqrt(sum / points) : NaN, points, shift };
}

/** Depth H of `particles` particles of mass m at rest in the tank of p (incompressible): N m / (ρ0 · floor area). */
export function stillDepth(p: SphParameters, particles: number, particleMass: number): number {
  const { min, max } = p.domain;
  return (particles * particleMass) / (p.restDensity * (max[0] - min[0]) * (max[2] - min[2]));
}

export interface HydrostaticError {
  /**
   * The pressure profile's error over depth: the particles of every sample binned by height (bins
   * h tall), each bin's mean force pressure (p − p0)/2 (see forceSoundSpeed2: Müller's symmetrised
   * force sees half the EOS pressure) against ρ0 g (H − ȳ) at its mean height, ‖·‖₂ over the bins
   * (weighted by their counts) relative to the reference's. Binning keeps the per-particle noise of
   * p = k(ρ − ρ0) (k times the density noise of a disordered particle set) out of the profile's
   * error; averaging samples over whole periods of the column's acoustic oscillation keeps its
   * ringing out.
   */
  readonly pressureL2: number;
  /** The same without binning: every particle's force pressure against the profile (noise included). */
  readonly pressureL2PerParticle: number;
  /**
   * The force pressure's gradient over depth, least squares over the bins whose mean height is
   * more than h below the surface and h above the floor, relative to ρ0 g: 1 for exact hydrostatics.
   * What is left of it is the discretisation's gradient error (the spiky kernel's discrete first
   * moment at h = 2s) plus the wall's.
   */
  readonly gradientRatio: number;
  /** max and mean |ρ − ρ0| / ρ0 over the particles below the top layer (whose deficit is the free surface's). */
  readonly densityMax: number;
  readonly densityMean: number;
  /** Mean speed [m/s] (residual motion), over the samples. */
  readonly meanSpeed: number;
  /** How many samples were averaged. */
  readonly samples: number;
}

/**
 * Hydrostatic tank: pressure from each particle's density by the equation of state (or the
 * solver's own, sample.pressure), against the
 * incompressible profile p = ρ0 g (H − y) for still water of depth H (from the mass: what an
 * incompressible fluid of this mass would do). The density error excludes the particles within h
 * of the free surface, whose SPH density is low for lack of neighbours, not for compression.
 * Several samples (the same particles at different times) are averaged bin by bin.
 */
export function hydrostaticError(samples: ParticleSample | readonly ParticleSample[], p: SphParameters, depth: number): HydrostaticError {
  const list = Array.isArray(samples) ? (samples as readonly ParticleSample[]) : [samples as ParticleSample];
  const g = Math.hypot(...p.gravity);
  const reference = (y: number) => p.restDensity * g * Math.max(depth - y, 0);
  // Müller's symmetrised force sees half the EOS pressure (forceSoundSpeed2); DFSPH's correction,
  // −Σ_j m (p_i/ρ_i² + p_j/ρ_j²) ∇W_ij, all of its own.
  const forcePressure = (s: ParticleSample, i: number) =>
    s.pressure ? s.pressure[i] : (equationOfState(s.density[i], p) - p.restPressure) / 2;
  const binHeight = p.smoothingRadius;
  const bins = new Map<number, { n: number; y: number; p: number }>();
  let errSq = 0, refSq = 0, devMax = 0, devSum = 0, devCount = 0, speed = 0, particles = 0;
  for (const s of list) {
    for (let i = 0; i < s.count; i++) {
      const y = s.positions[s.stride * i + 1] - p.domain.min[1];
      const rho = s.density[i];
      const pressure = forcePressure(s, i);
      errSq += (pressure - reference(y)) ** 2;
      refSq += reference(y) ** 2;
      const b = Math.floor(y / binHeight);
      const bin = bins.get(b) ?? { n: 0, y: 0, p: 0 };
      bin.n++;
      bin.y += y;
      bin.p += pressure;
      bins.set(b, bin);
      if (y < depth - p.smoothingRadius) {
        const dev = Math.abs(rho - p.restDensity) / p.restDensity;
        devMax = Math.max(devMax, dev);
        devSum += dev;
        devCount++;
      }
      if (s.velocities) {
        const v = s.velocities;
        speed += Math.hypot(v[s.stride * i], v[s.stride * i + 1], v[s.stride * i + 2]);
      }
    }
    particles += s.count;
  }
  let binErrSq = 0, binRefSq = 0;
  // Least-squares slope of the bin means against depth (H − ȳ), weighted by the bins' counts.
  let sw = 0, sd = 0, sp = 0, sdd = 0, sdp = 0;
  for (const bin of bins.values()) {
    const y = bin.y / bin.n, mean = bin.p / bin.n;
    const ref = reference(y);
    binErrSq += bin.n * (mean - ref) ** 2;
    binRefSq += bin.n * ref ** 2;
    if (y > binHeight && y < depth - binHeight) {
      const d = depth - y;
      sw += bin.n; sd += bin.n * d; sp += bin.n * mean; sdd += bin.n * d * d; sdp += bin.n * d * mean;
    }
  }
  const slope = (sw * sdp - sd * sp) / (sw * sdd - sd * sd);
  return {
    pressureL2: binRefSq > 0 ? Math.sqrt(binErrSq / binRefSq) : NaN,
    pressureL2PerParticle: refSq > 0 ? Math.sqrt(errSq / refSq) : NaN,
    gradientRatio: Number.isFinite(slope) && g > 0 ? slope / (p.restDensity * g) : NaN,
    densityMax: devMax,
    densityMean: devCount > 0 ? devSum / devCount : NaN,
    meanSpeed: particles > 0 ? speed / particles : 0,
    samples: list.length,
  };
}

/**
 * Period of the still column's slowest acoustic mode: closed floor, free top, a quarter wave over
 * the depth, T = 4H/c with the force's speed of sound c = √(k/2). The tank's measure averages over
 * whole periods of it.
 */
export function columnPeriod(depth: number, stiffness: number): number {
  return (4 * depth) / Math.sqrt(forceSoundSpeed2(stiffness));
}

/** RMS difference of two curves sampled at the same times (convergence against the finest run). */
export function curveDifference(a: readonly { t: number; x: number }[], b: readonly { t: number; x: number }[]): number {
  let sum = 0, n = 0;
  for (const p of a) {
    const k = b.findIndex((q) => q.t >= p.t);
    if (k <= 0) continue;
    const q0 = b[k - 1], q1 = b[k];
    const x = q0.x + ((q1.x - q0.x) * (p.t - q0.t)) / (q1.t - q0.t);
    sum += (p.x - x) ** 2;
    n++;
  }
  return n > 0 ? Math.sqrt(sum / n) : NaN;
}
