import type { GpuProfiler } from '../../gpu/profiler.ts';
import { ComputeKernel } from '../kernel.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/** Copies the current state into sorted order for the neighbour loops. */
export class ReorderPass implements SimStage {
  readonly label = 'reorder';
  private resources?: SimResources;

  private constructor(private readonly kernel: ComputeKernel) {}

  static async create(device: GPUDevice): Promise<ReorderPass> {
    return new ReorderPass(
      await ComputeKernel.create(device, {
        label: 'reorder',
        shader: 'reorder',
      }),
    );
  }

  bind(r: SimResources): void {
    this.resources = r;
    const { current, sorted, sortedSource } = r.particles;
    this.kernel.bind({ params: r.params, sortedSource, positionsIn: current.positions, velocitiesIn: current.velocities, idsIn: current.ids, positionsOut: sorted.positions, velocitiesOut: sorted.velocities, idsOut: sorted.ids });
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    computePass(encoder, this.label, profiler, (pass) => this.kernel.dispatch(pass, r.particles.count));
  }
}
