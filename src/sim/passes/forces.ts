import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { StepFeatures } from '../features.ts';
import { KernelVariants } from '../variants.ts';
import { pairTermFlags } from '../pair-terms.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/** The override constants of shaders/force-terms.wgsl (and each pair term's): which terms the features compile in. */
export type ForceTermFlags = { INTERACTION: boolean; PISTON: boolean; GHOST_WALLS: boolean; PRESSURE: boolean; BODIES: boolean } & Record<string, boolean>;
type ForceFlags = ForceTermFlags & { INTEGRATE: boolean };

/** The force terms a step with these features computes (the force pass's and the inspector's). */
export function forceTermFlags(f: StepFeatures): ForceTermFlags {
  return {
    ...pairTermFlags(f.pairTerms),
    INTERACTION: f.interaction,
    PISTON: f.piston,
    GHOST_WALLS: f.ghostWalls,
    PRESSURE: f.solver === 'wcsph',
    BODIES: f.bodies,
  };
}

/**
 * 3.0 Forces (pressure, the pair terms, gravity, ghost walls, the user's push), then integration and
 * walls, in one pass as in the slides' "force update": the new state is written to `current` in
 * sorted order, so no separate acceleration buffer or integration pass is needed. The sorted ids
 * are then copied to `current` as well, which keeps the ids out of the (binding-limited) shader.
 * With DFSPH it computes the non-pressure terms only and writes the predicted velocity v* to
 * `current` (the density solve then corrects it in place).
 */
export class ForcesPass implements SimStage {
  readonly label: string;
  private resources?: SimResources;
  private readonly kernels: KernelVariants<ForceFlags>;

  private constructor(device: GPUDevice, searchRadius: number, features: StepFeatures) {
    this.label = features.solver === 'wcsph' ? 'forces' : 'non-pressure forces';
    this.kernels = new KernelVariants(device, {
      label: 'forces',
      shader: 'forces',
      constants: { SEARCH_RADIUS: searchRadius },
    });
  }

  /** searchRadius: voxels searched on each side (the grid's voxels per h). */
  static async create(device: GPUDevice, features: StepFeatures, searchRadius: number): Promise<ForcesPass> {
    const pass = new ForcesPass(device, searchRadius, features);
    await pass.setFeatures(features);
    return pass;
  }

  setFeatures(f: StepFeatures): Promise<void> {
    return this.kernels.select({ ...forceTermFlags(f), INTEGRATE: f.solver === 'wcsph' });
  }

  bind(r: SimResources): void {
    this.resources = r;
    const { current, packedPositions, packedVelocities, neighbourList } = r.particles;
    this.kernels.bind({ params: r.params, pairTerms: r.pairTerms, packedPositions, packedVelocities, cellStart: r.grid.cellStart, positionsOut: current.positions, velocitiesOut: current.velocities, state: r.stepState, neighbourList });
    this.kernels.bindWalls(r.walls);
    this.kernels.bindBodies(r.bodies?.group);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    computePass(encoder, this.label, profiler, (pass) => this.kernels.dispatch(pass, r.particles.count));
    encoder.copyBufferToBuffer(r.particles.sorted.ids, 0, r.particles.current.ids, 0, r.particles.count * 4);
  }
}
