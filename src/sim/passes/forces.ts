import type { GpuProfiler } from '../../gpu/profiler.ts';
import { ComputeKernel } from '../kernel.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/**
 * 3.0 Forces (pressure, viscosity, gravity), then integration and walls, in one pass as in the
 * slides' "force update": the new state is written to `current` in sorted order, so no separate
 * acceleration buffer or integration pass is needed.
 */
export class ForcesPass implements SimStage {
  readonly label = 'forces';
  private resources?: SimResources;

  private constructor(private readonly kernel: ComputeKernel) {}

  static async create(device: GPUDevice): Promise<ForcesPass> {
    return new ForcesPass(
      await ComputeKernel.create(device, {
        label: 'forces',
        shader: 'forces',
        bindings: [
          'uniform',
          'read-only-storage',
          'read-only-storage',
          'read-only-storage',
          'read-only-storage',
          'read-only-storage',
          'storage',
          'storage',
          'storage',
        ],
      }),
    );
  }

  bind(r: SimResources): void {
    this.resources = r;
    const { sorted, current, density } = r.particles;
    this.kernel.bind([
      r.params,
      sorted.positions,
      sorted.velocities,
      density,
      r.grid.cellStart,
      sorted.ids,
      current.positions,
      current.velocities,
      current.ids,
    ]);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    computePass(encoder, this.label, profiler, (pass) => this.kernel.dispatch(pass, r.particles.count));
  }
}
