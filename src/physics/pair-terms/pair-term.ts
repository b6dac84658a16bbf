import type { KernelCoefficients } from '../kernels.ts';
import type { DerivedConstants, FluidParameters } from '../fluid-parameters.ts';
import type { Solver } from '../solvers.ts';

/**
 * A pairwise force term: an acceleration a_i = s_i Σ_j f(i, j) summed over the neighbours within h,
 * beside the solver's pressure (viscosity, artificial viscosity, …). Each term is one descriptor
 * (here) and one WGSL file (shaders/pair-terms/<id>.wgsl); everything else reads the list in
 * ./index.ts: the parameter schema (its control), the step's features and override constants (it
 * is compiled out where it is off), the uniforms (its coefficients), the force pass and the inspector
 * (its sum and its arrow), and the float64 reference (its formula).
 *
 * The WGSL file defines, with `Id` the descriptor's id:
 *   fn <id>Pair(me: Particle, pair: Pair) -> vec3f          f(i, j), added for every neighbour
 *   fn <id>Acceleration(me: Particle, sum: vec3f) -> vec3f   s_i Σ_j f(i, j) [m/s²]
 * reading its coefficients as `pairTerms.<name>` (the names of `uniforms`); Particle and
 * Pair are declared in shaders/force-terms.wgsl. f must vanish at r = 0: where a neighbour list
 * overflowed, the loop visits the particle itself too.
 */
// A descriptor is typed with its id and key spelled out (PairTerm<'viscosity', 'viscosity'>). Its
// functions take FluidParameters, the parameters without the terms' own coefficients: SphParameters
// is built from this list, so a descriptor that read it would import its own consumer.
export interface PairTerm<Id extends string = string, Key extends string = string> {
  /** The SphParameters field holding the term's coefficient, and its name in features, WGSL and the inspector. */
  readonly id: Id;
  /** Its name in the inspector and in messages. */
  readonly label: string;
  /** Its arrow's colour in the inspector (linear RGB, 0–1). */
  readonly color: readonly [number, number, number];
  /** The control that sets the coefficient (src/params/schema.ts adds it to the fluid group). */
  readonly param: PairTermParam<Key>;
  /** The solvers that add it (the others leave it out and hide its control). */
  readonly solvers: readonly Solver[];
  /** The values the WGSL reads as pairTerms.<name> (f32), each from the term's coefficient and the parameters. */
  readonly uniforms: Readonly<Record<string, (coefficient: number, p: FluidParameters, c: DerivedConstants) => number>>;
  /** The float64 form of the same sum, for src/reference/sph.ts. */
  reference(coefficient: number, p: FluidParameters, c: DerivedConstants): ReferencePairTerm;
}

export interface PairTermParam<Key extends string = string> {
  /** The URL parameter, attribute and API key. */
  readonly key: Key;
  readonly unit: string;
  readonly default: number;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly label: string;
  readonly help: string;
}

/** What the float64 reference needs of a pair i, j within h (one object, reused for every pair). */
export interface ReferencePair {
  i: number;
  j: number;
  /** x_i − x_j [m] and its length r. */
  dx: number;
  dy: number;
  dz: number;
  r: number;
}

/** The particle state a pair term reads in the reference: xyz per particle, and the densities. */
export interface ReferenceState {
  readonly velocity: Float64Array;
  readonly density: Float64Array;
  readonly mass: number;
  readonly kernel: KernelCoefficients;
}

export interface ReferencePairTerm {
  /** Adds f(i, j) to sum[0..2]. */
  addPair(pair: ReferencePair, state: ReferenceState, sum: Float64Array): void;
  /** s_i, which turns particle i's sum into its acceleration. */
  scale(i: number, state: ReferenceState): number;
}

/** The term's override constant in WGSL: its id in capitals, artificialViscosity → ARTIFICIAL_VISCOSITY. */
export function pairTermFlag(id: string): string {
  return id.replace(/([a-z0-9])([A-Z])/g, '$1_$2').toUpperCase();
}
