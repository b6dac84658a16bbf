import type { ParamValues } from '../params/schema.ts';
import type { SortMethod } from '../sim/simulation.ts';
import type { Solver } from '../physics/solvers.ts';

/** The settings of the accuracy/cost sweep (no GPU code: the Node side plans, the page runs). */
export type ValidationCase = 'dam-break' | 'hydrostatic';

export interface RunSetting {
  readonly case: ValidationCase;
  readonly particles: number;
  readonly k: number;
  /** A fixed dt [s], or 'adaptive' (at most maxDt). */
  readonly dt: number | 'adaptive';
  readonly maxDt?: number;
  readonly sort: SortMethod;
  /** Further parameter values for this run (studies of one effect). */
  readonly overrides?: Partial<ParamValues>;
}

/** A run's pressure solver: WCSPH (the sweep's stiffness and time-step axes are its) unless the setting names another, whatever the scene's default. */
export function solverOfSetting(setting: RunSetting): Solver {
  return setting.overrides?.solver ?? 'wcsph';
}

/** The settings of a sweep: every case × resolution × stiffness × time step, plus both sorts where the cost differs. */
export interface SweepPlan {
  readonly cases: readonly ValidationCase[];
  readonly particles: readonly number[];
  readonly stiffness: readonly number[];
  readonly timeSteps: readonly (number | 'adaptive')[];
  /** Also run the bitonic sort at these particle counts (adaptive, first stiffness): same error, other cost. */
  readonly bitonicAt: readonly number[];
  /** The convergence reference: the finest run (dam break) at this count, adaptive with dt ≤ maxDt. */
  readonly reference?: { readonly particles: number; readonly maxDt: number };
  /** DFSPH runs: every case × these counts × these tolerances [%], adaptive (dt ≤ maxDt). */
  readonly dfsph?: { readonly particles: readonly number[]; readonly tolerances: readonly { eta: number; etav: number }[]; readonly maxDt: number };
  /** PBF runs: every case × these counts × iterations × largest dt, adaptive (its CFL and force guards). */
  readonly pbf?: { readonly particles: readonly number[]; readonly iterations: readonly number[]; readonly maxDts: readonly number[] };
}

export function planSettings(plan: SweepPlan): RunSetting[] {
  const out: RunSetting[] = [];
  for (const c of plan.cases)
    for (const k of plan.stiffness)
      for (const dt of plan.timeSteps) for (const particles of plan.particles) out.push({ case: c, particles, k, dt, sort: 'counting' });
  for (const c of plan.cases) for (const particles of plan.bitonicAt) out.push({ case: c, particles, k: plan.stiffness[plan.stiffness.length - 1], dt: 'adaptive', sort: 'bitonic' });
  const d = plan.dfsph;
  if (d)
    for (const c of plan.cases)
      for (const { eta, etav } of d.tolerances)
        for (const particles of d.particles)
          out.push({ case: c, particles, k: plan.stiffness[plan.stiffness.length - 1], dt: 'adaptive', maxDt: d.maxDt, sort: 'counting', overrides: { solver: 'dfsph', eta, etav } });
  const b = plan.pbf;
  if (b)
    for (const c of plan.cases)
      for (const pbfiter of b.iterations)
        for (const maxDt of b.maxDts)
          for (const particles of b.particles)
            out.push({ case: c, particles, k: plan.stiffness[plan.stiffness.length - 1], dt: 'adaptive', maxDt, sort: 'counting', overrides: { solver: 'pbf', pbfiter } });
  return out;
}
