import type { GpuProfiler } from '../../gpu/profiler.ts';
import { SCAN_CHUNK } from '../constants.ts';
import { ComputeKernel } from '../kernel.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/** 1.0 Grid insert (counting path): each particle's voxel and its rank among its voxel's particles; the particles per chunk of voxels. */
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
        constants: { CHUNK: SCAN_CHUNK },
      }),
    );
  }

  bind(r: SimResources): void {
    this.resources = r;
    this.kernel.bind({ params: r.params, positions: r.particles.current.positions, cellOfParticle: r.particles.cellOfParticle, rankInCell: r.particles.rankInCell, cellCounts: r.grid.cellStart, chunkCounts: r.grid.scanTotals[0] });
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    // The counters start at zero every step (cellStart holds the counts until the scan).
    encoder.clearBuffer(r.grid.cellStart);
    encoder.clearBuffer(r.grid.scanTotals[0]);
    computePass(encoder, this.label, profiler, (pass) => this.kernel.dispatch(pass, r.particles.count));
  }
}
