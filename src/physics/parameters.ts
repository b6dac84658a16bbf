import { boxSize } from './vec.ts';
import { CUBIC_KERNELS, kernelCoefficients, MULLER_KERNELS, type KernelPair } from './kernels.ts';
import { gridForDomain } from './grid.ts';
import { wallTable } from './walls.ts';
import { DFSPH_DEFAULTS, type DfsphSettings } from './dfsph.ts';
import { SOLVERS, type Solver } from './solvers.ts';
import { PBF_DEFAULTS, type PbfSettings } from './pbf.ts';
import type { DerivedConstants, FluidParameters } from './fluid-parameters.ts';
import { PAIR_TERMS, type PairTerm, type PairTermCoefficients } from './pair-terms/index.ts';

export type { DerivedConstants, FluidParameters };

/**
 * The physical parameters of one SPH run, in SI units. This is what the CPU reference and the GPU
 * step both consume; the UI/URL schema (src/params) maps user-facing controls onto it. The pairwise
 * force terms' coefficients (viscosity μ, artificial viscosity α, …) are fields named by their
 * descriptors in ./pair-terms; the rest is ./fluid-parameters.ts.
 */
export interface SphParameters extends FluidParameters, PairTermCoefficients {}

export function solverOf(p: SphParameters): Solver {
  return p.solver ?? 'wcsph';
}

/** The kernels the solver sums density with and differentiates (src/physics/kernels.ts). */
export function solverKernels(p: SphParameters): KernelPair {
  return solverOf(p) === 'dfsph' ? CUBIC_KERNELS : MULLER_KERNELS;
}

export function dfsphSettings(p: SphParameters): DfsphSettings {
  return p.dfsph ?? DFSPH_DEFAULTS;
}

export function pbfSettings(p: SphParameters): PbfSettings {
  return p.pbf ?? PBF_DEFAULTS;
}

/** Whether the solver adds the pair term (PBF, for one, smooths velocities with XSPH instead of μ). */
export function pairTermApplies(term: PairTerm, p: SphParameters): boolean {
  return term.solvers.includes(solverOf(p));
}

/** Whether the step computes the pair term: its solver adds it and its coefficient is not zero. */
export function pairTermActive(term: PairTerm, p: SphParameters): boolean {
  return pairTermApplies(term, p) && pairTermCoefficient(term, p) !== 0;
}

/** The term's coefficient: the SphParameters field its id names (0, off, where the parameters leave it out). */
export function pairTermCoefficient(term: PairTerm, p: SphParameters): number {
  const value = (p as unknown as Readonly<Record<string, number | undefined>>)[term.id];
  return value ?? 0;
}

/**
 * How far from a tank wall the walls keep particle centres: half a spacing. A particle stands for
 * the fluid within s/2 of its centre (the fill puts the first layer there); were centres allowed
 * onto the faces, the fluid would spread into that margin on every wall — 30 % more floor area in
 * a tank six particles deep, and a free surface 25 % lower than the water put in. DFSPH's solves
 * see this clamp: their density rate is that of the velocities the walls leave (src/reference/dfsph.ts).
 */
export function wallInset(p: SphParameters): number {
  return p.particleSpacing / 2;
}

/** Position [m] and velocity [m/s] of the piston wall at time t (min-x wall when there is no piston). */
export function pistonWall(p: SphParameters, t: number): { x: number; u: number } {
  if (!p.piston) return { x: p.domain.min[0], u: 0 };
  const { amplitude: A, period: T } = p.piston;
  const w = (2 * Math.PI) / T;
  return { x: p.domain.min[0] + (A * (1 - Math.cos(w * t))) / 2, u: ((A * w) / 2) * Math.sin(w * t) };
}

/**
 * Particle mass for lattice spacing s: m = ρ0 / Σ_j W(|x_j|) (the solver's density kernel), the sum over the points x_j of an
 * infinite cubic lattice of spacing s (the particle itself included). A particle inside a freshly
 * filled block then sums to exactly ρ0, so the fluid starts at rest pressure instead of with the
 * few-percent density error of the naïve m = ρ0 s³ (the SPH sum is not the integral at h ≈ 2s).
 */
export function particleMass(spacing: number, h: number, restDensity: number, kernels: KernelPair = MULLER_KERNELS): number {
  const c = kernelCoefficients(h);
  const n = Math.ceil(h / spacing);
  let sum = 0;
  for (let i = -n; i <= n; i++)
    for (let j = -n; j <= n; j++)
      for (let k = -n; k <= n; k++) sum += kernels.density((i * i + j * j + k * k) * spacing * spacing, c);
  return restDensity / sum;
}

export function deriveConstants(p: SphParameters): DerivedConstants {
  validateParameters(p);
  const kernels = solverKernels(p);
  return {
    kernel: kernelCoefficients(p.smoothingRadius),
    kernels,
    particleMass: particleMass(p.particleSpacing, p.smoothingRadius, p.restDensity, kernels),
    grid: gridForDomain(p.domain, p.smoothingRadius),
    walls: p.wallModel === 'ghost' ? wallTable(p.particleSpacing, p.smoothingRadius, kernels, solverOf(p) === 'dfsph' ? 'face' : 'lattice') : undefined,
  };
}

/** Rejects parameters no SPH step can use, naming the parameter. (Ranges for users live in src/params.) */
export function validateParameters(p: SphParameters): void {
  const positive: (keyof SphParameters)[] = ['smoothingRadius', 'particleSpacing', 'restDensity', 'timeStep'];
  for (const key of positive) {
    const v = p[key] as number;
    if (!(v > 0) || !Number.isFinite(v)) throw new RangeError(`${key} must be a positive finite number, got ${v}`);
  }
  if (!(p.stiffness >= 0) || !Number.isFinite(p.stiffness)) throw new RangeError(`stiffness must be a finite number ≥ 0, got ${p.stiffness}`);
  for (const term of PAIR_TERMS) {
    const v = pairTermCoefficient(term, p);
    if (!(v >= term.param.min) || !Number.isFinite(v)) throw new RangeError(`${term.id} must be a finite number ≥ ${term.param.min}, got ${v}`);
  }
  if (!Number.isFinite(p.restPressure)) throw new RangeError(`restPressure must be finite, got ${p.restPressure}`);
  if (p.timeStepping !== 'fixed' && p.timeStepping !== 'adaptive') throw new RangeError(`timeStepping must be 'fixed' or 'adaptive', got ${String(p.timeStepping)}`);
  if (p.solver !== undefined && !SOLVERS.includes(p.solver)) throw new RangeError(`solver must be one of ${SOLVERS.join(', ')}, got ${String(p.solver)}`);
  if (p.dfsph) {
    const { densityTolerance: eta, divergenceTolerance: etaV, maxIterations } = p.dfsph;
    if (!(eta >= 0 && eta < 1) || !(etaV >= 0 && etaV < 1)) throw new RangeError(`DFSPH tolerances must be in [0, 1), got ${eta} and ${etaV}`);
    if (!Number.isInteger(maxIterations) || maxIterations < 2) throw new RangeError(`DFSPH maxIterations must be a whole number ≥ 2, got ${maxIterations}`);
  }
  if (p.pbf) {
    const { iterations, relaxation, artificialPressure, xsph, vorticity } = p.pbf;
    if (!Number.isInteger(iterations) || iterations < 1) throw new RangeError(`PBF iterations must be a whole number ≥ 1, got ${iterations}`);
    if (!(relaxation > 0) || !Number.isFinite(relaxation)) throw new RangeError(`PBF relaxation ε must be a positive finite number, got ${relaxation}`);
    if (!(artificialPressure >= 0) || !Number.isFinite(artificialPressure)) throw new RangeError(`PBF artificial pressure k must be a finite number ≥ 0, got ${artificialPressure}`);
    if (!(xsph >= 0 && xsph <= 1)) throw new RangeError(`PBF XSPH c must be in [0, 1], got ${xsph}`);
    if (!(vorticity >= 0) || !Number.isFinite(vorticity)) throw new RangeError(`PBF vorticity ε must be a finite number ≥ 0, got ${vorticity}`);
  }
  if (p.wallModel !== 'reflect' && p.wallModel !== 'ghost') throw new RangeError(`wallModel must be 'reflect' or 'ghost', got ${String(p.wallModel)}`);
  if (!(p.wallRestitution >= 0 && p.wallRestitution <= 1))
    throw new RangeError(`wallRestitution must be in [0, 1], got ${p.wallRestitution}`);
  if (!p.gravity.every(Number.isFinite)) throw new RangeError(`gravity must be finite, got ${p.gravity.join(', ')}`);
  const size = boxSize(p.domain);
  if (!size.every((s) => s > 0)) throw new RangeError(`domain must have positive size, got ${size.join(' × ')} m`);
  if (p.piston && !(p.piston.amplitude >= 0 && p.piston.amplitude < size[0] && p.piston.period > 0))
    throw new RangeError(`piston amplitude must be in [0, domain length) and its period positive, got ${p.piston.amplitude} m, ${p.piston.period} s`);
}
