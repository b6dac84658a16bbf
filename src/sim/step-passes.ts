import type { BufferRegistry } from '../gpu/buffer-registry.ts';
import type { StepFeatures } from './features.ts';
import { BitonicSortPass } from './passes/bitonic-sort.ts';
import { CountingScatterPass } from './passes/counting-scatter.ts';
import { DensityPass } from './passes/density.ts';
import { GridIndexPass, type IndexMethod } from './passes/grid-index.ts';
import { GridInsertPass } from './passes/grid-insert.ts';
import { PrefixSumPass } from './passes/prefix-sum.ts';
import { ReorderPass } from './passes/reorder.ts';
import type { GpuSolver } from './solvers/index.ts';
import type { SimResources, SimStage } from './stage.ts';

/** How the (voxel, particle) pairs are sorted: both give the same permutation. */
export type SortMethod = 'counting' | 'bitonic';
export type { IndexMethod };

/** The passes of one step for one sort method, but for the timestep pass every step ends with. */
export interface StepPasses {
  readonly passes: readonly SimStage[];
  /** The bitonic path's index pass (the counting path has none). */
  readonly gridIndex?: GridIndexPass;
  destroy(): void;
}

/** A pass whose shader variant follows the features (terms compiled in or out). */
export type FeaturedStage = SimStage & { setFeatures(f: StepFeatures): Promise<void> };

export function isFeatured(stage: SimStage): stage is FeaturedStage {
  return typeof (stage as Partial<FeaturedStage>).setFeatures === 'function';
}

/**
 * Builds a step's passes: the solver's passes around the shared front half (Harada et al. 2007),
 *   counting path: grid-insert → prefix-sum → counting-scatter → reorder → density
 *   bitonic path:  bitonic-sort (keys + stages) → grid-index → reorder → density
 * (src/sim/solvers/gpu-solver.ts: SolverStages says where each solver's passes stand), then the
 * boundary sources' (src/sim/boundaries: the bodies' forces and step).
 */
export async function buildStepPasses(
  device: GPUDevice,
  registry: BufferRegistry,
  sort: SortMethod,
  index: IndexMethod,
  features: StepFeatures,
  cellsPerH: 1 | 2 | 3,
  solver: GpuSolver,
  boundaries: { createStages(features: StepFeatures): Promise<SimStage[]> },
): Promise<StepPasses> {
  const [reorder, density, solverStages, boundaryStages] = await Promise.all([ReorderPass.create(device), DensityPass.create(device, features, cellsPerH), solver.createStages(features), boundaries.createStages(features)]);
  // The boundary sources' passes (the bodies' forces and step) follow the solver's.
  const stages = { before: solverStages.before, after: [...solverStages.after, ...boundaryStages] };
  if (sort === 'counting') {
    const [insert, scan, scatter] = await Promise.all([GridInsertPass.create(device), PrefixSumPass.create(device, registry), CountingScatterPass.create(device)]);
    return { passes: [...stages.before, insert, scan, scatter, reorder, density, ...stages.after], destroy: () => scan.destroy() };
  }
  const [bitonic, gridIndex] = await Promise.all([BitonicSortPass.create(device, registry), GridIndexPass.create(device, index)]);
  return { passes: [...stages.before, bitonic, gridIndex, reorder, density, ...stages.after], gridIndex, destroy: () => bitonic.destroy() };
}

/**
 * The step's passes of each sort method built so far (switching the sort keeps both sets; a new
 * solver drops them all), bound and set to the features together.
 */
export class StepPassSets {
  private readonly sets = new Map<SortMethod, StepPasses>();

  get(sort: SortMethod): StepPasses | undefined {
    return this.sets.get(sort);
  }

  /** The set for `sort`, built (and bound to `resources`) on first use. */
  async build(sort: SortMethod, make: () => Promise<StepPasses>, resources: SimResources): Promise<StepPasses> {
    const existing = this.sets.get(sort);
    if (existing) return existing;
    const set = await make();
    for (const pass of set.passes) pass.bind(resources);
    this.sets.set(sort, set);
    return set;
  }

  bind(resources: SimResources): void {
    for (const set of this.sets.values()) for (const pass of set.passes) pass.bind(resources);
  }

  /** Selects (compiling on first use) every pass's variant for the features. */
  async setFeatures(features: StepFeatures): Promise<void> {
    const passes = [...this.sets.values()].flatMap((set) => set.passes);
    await Promise.all(passes.filter(isFeatured).map((p) => p.setFeatures(features)));
  }

  clear(): void {
    for (const set of this.sets.values()) set.destroy();
    this.sets.clear();
  }
}
