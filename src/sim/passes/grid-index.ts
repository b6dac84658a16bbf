import type { GpuProfiler } from '../../gpu/profiler.ts';
import { ComputeKernel } from '../kernel.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/** 1.2 Grid index (bitonic path): each voxel's first sorted slot, written by the slot where the sorted keys step past it. */
export class GridIndexPass implements SimStage {
  readonly label = 'grid-index';
  private resources?: SimResources;

  private constructor(private readonly kernel: ComputeKernel) {}

  static async create(device: GPUDevice): Promise<GridIndexPass> {
    return new GridIndexPass(
      await ComputeKernel.create(device, {
        label: 'grid-index',
        shader: 'grid-index',
        bindings: ['uniform', 'read-only-storage', 'storage'],
      }),
    );
  }

  bind(r: SimResources): void {
    this.resources = r;
    this.kernel.bind([r.params, r.particles.sortedKeys, r.grid.cellStart]);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    computePass(encoder, this.label, profiler, (pass) => this.kernel.dispatch(pass, r.particles.count + 1));
  }
}
