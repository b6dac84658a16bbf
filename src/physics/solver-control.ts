/**
 * A control of one solver's own settings (DFSPH's tolerances, PBF's iterations, …), as the solver's
 * module states it: the parameter schema (src/params/schema.ts) adds it to the fluid group, shown
 * only while that solver runs (src/params/applicability.ts), as the pair terms' controls are.
 */
export interface SolverControl {
  readonly unit: string;
  readonly default: number;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly integer?: boolean;
  readonly label: string;
  readonly help: string;
}
