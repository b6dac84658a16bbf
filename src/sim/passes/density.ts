import type { GpuProfiler } from '../../gpu/profiler.ts';
import { ComputeKernel } from '../kernel.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/** 2.0 Density by poly6 over the 27 voxels around each particle. */
export class DensityPass implements SimStage {
  readonly label = 'density';
  private resources?: SimResources;

  private constructor(private readonly kernel: ComputeKernel) {}

  static async create(device: GPUDevice): Promise<DensityPass> {
    return new DensityPass(
      await ComputeKernel.create(device, {
        label: 'density',
        shader: 'density',
        bindings: ['uniform', 'read-only-storage', 'read-only-storage', 'storage'],
      }),
    );
  }

  bind(r: SimResources): void {
    this.resources = r;
    this.kernel.bind([r.params, r.particles.sorted.positions, r.grid.cellStart, r.particles.density]);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    computePass(encoder, this.label, profiler, (pass) => this.kernel.dispatch(pass, r.particles.count));
  }
}
