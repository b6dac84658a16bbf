import { ARTIFICIAL_VISCOSITY } from './artificial-viscosity.ts';
import type { PairTerm } from './pair-term.ts';
import { SURFACE_TENSION } from './surface-tension.ts';
import { VISCOSITY } from './viscosity.ts';

/**
 * The pairwise force terms, in the order the step sums them and the inspector lists them. A new
 * term is a descriptor (./pair-term.ts says what it holds), its WGSL file, and its line here and in
 * src/sim/pair-terms.ts (which pairs each id with its WGSL).
 */
export const PAIR_TERMS = [VISCOSITY, ARTIFICIAL_VISCOSITY, SURFACE_TENSION] as const;

export type PairTermDescriptor = (typeof PAIR_TERMS)[number];
export type PairTermId = PairTermDescriptor['id'];
export type PairTermKey = PairTermDescriptor['param']['key'];

/** One coefficient per term, by id: the part of SphParameters the terms own (a term left out is off). */
export type PairTermCoefficients = { readonly [T in PairTermDescriptor as T['id']]?: number };
/** One control value per term, by its key: the part of the schema's values the terms own. */
export type PairTermValues = { [T in PairTermDescriptor as T['param']['key']]: number };

/** The terms a step's acceleration is made of, in the order the inspector reads and lists them. */
export const ACCELERATION_TERMS = ['pressure', ...PAIR_TERMS.map((t) => t.id), 'gravity', 'push'] as const;
export type AccelerationTerm = 'pressure' | PairTermId | 'gravity' | 'push';

/** The term a control key sets, if it is one of theirs. */
export function pairTermOfKey(key: string): PairTerm | undefined {
  return PAIR_TERMS.find((t) => t.param.key === key);
}

export type { PairTerm, ReferencePair, ReferencePairTerm, ReferenceState } from './pair-term.ts';
export { pairTermFlag } from './pair-term.ts';
