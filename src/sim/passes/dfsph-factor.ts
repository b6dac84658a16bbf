import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { StepFeatures } from '../features.ts';
import { KernelVariants } from '../variants.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';
import { dfsphOf } from '../solvers/dfsph-buffers.ts';

type FactorFlags = { GHOST_WALLS: boolean; PISTON: boolean; BODIES: boolean };

/**
 * DFSPH 2.1: the factor α' of both solves, the walls' gradient sum, both solves' warm start and the
 * divergence solve's applied to its velocities, and both solves' loops armed (shaders/dfsph-factor.wgsl).
 */
export class DfsphFactorPass implements SimStage {
  readonly label = 'dfsph factor';
  private resources?: SimResources;
  private readonly kernels: KernelVariants<FactorFlags>;

  private constructor(device: GPUDevice, searchRadius: number) {
    this.kernels = new KernelVariants(device, {
      label: 'dfsph factor',
      shader: 'dfsph-factor',
      constants: { SEARCH_RADIUS: searchRadius },
    });
  }

  static async create(device: GPUDevice, features: StepFeatures, searchRadius: number): Promise<DfsphFactorPass> {
    const pass = new DfsphFactorPass(device, searchRadius);
    await pass.setFeatures(features);
    return pass;
  }

  setFeatures(f: StepFeatures): Promise<void> {
    return this.kernels.select({ GHOST_WALLS: f.ghostWalls, PISTON: f.piston && f.ghostWalls, BODIES: f.bodies });
  }

  bind(r: SimResources): void {
    this.resources = r;
    const p = r.particles;
    const d = dfsphOf(r);
    this.kernels.bind({ params: r.params, packedPositions: p.packedPositions, cellStart: r.grid.cellStart, neighbourList: p.neighbourList, state: r.stepState, factors: d.factors, accumulated: d.accumulated, warmStart: d.warmStart, sortedSource: p.sortedSource, dfsph: d.params, velocities: p.packedVelocities, control: d.control });
    this.kernels.bindWalls(r.walls);
    this.kernels.bindBodies(r.bodies?.group);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    computePass(encoder, this.label, profiler, (pass) => this.kernels.dispatch(pass, r.particles.count));
  }
}
