import type { GpuProfiler } from '../../gpu/profiler.ts';
import { ComputeKernel } from '../kernel.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/** 1.0 Grid insert (counting path): each particle's voxel and its rank among its voxel's particles. */
export class GridInsertPass implements SimStage {
  readonly label = 'grid-insert';
  private resources?: SimResources;

  private constructor(private readonly kernel: ComputeKernel) {}

  static async create(device: GPUDevice): Promise<GridInsertPass> {
    return new GridInsertPass(
      await ComputeKernel.create(device, {
        label: 'grid-insert',
        shader: 'grid-insert',
        entryPoint: 'countCells',
        bindings: ['uniform', 'read-only-storage', 'storage', 'storage', 'storage'],
      }),
    );
  }

  bind(r: SimResources): void {
    this.resources = r;
    this.kernel.bind([r.params, r.particles.current.positions, r.particles.cellOfParticle, r.particles.rankInCell, r.grid.cellStart]);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    // The per-voxel counters start at zero every step (cellStart holds the counts until the scan).
    encoder.clearBuffer(r.grid.cellStart);
    computePass(encoder, this.label, profiler, (pass) => this.kernel.dispatch(pass, r.particles.count));
  }
}
