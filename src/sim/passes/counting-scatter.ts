import type { GpuProfiler } from '../../gpu/profiler.ts';
import { ComputeKernel } from '../kernel.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/**
 * 1.1 Grid sort, counting path, second half: scatter each particle to its slot, then stabilise
 * each voxel's run to particle-index order, one thread per particle (see shaders/counting-scatter.wgsl).
 */
export class CountingScatterPass implements SimStage {
  readonly label = 'counting-scatter';
  private resources?: SimResources;

  private constructor(
    private readonly scatter: ComputeKernel,
    private readonly stabilise: ComputeKernel,
  ) {}

  static async create(device: GPUDevice): Promise<CountingScatterPass> {
    const options = {
      shader: 'counting-scatter',
    } as const;
    const [scatter, stabilise] = await Promise.all([
      ComputeKernel.create(device, { ...options, label: 'counting-scatter', entryPoint: 'scatter' }),
      ComputeKernel.create(device, { ...options, label: 'counting-stabilise', entryPoint: 'stabilise' }),
    ]);
    return new CountingScatterPass(scatter, stabilise);
  }

  bind(r: SimResources): void {
    this.resources = r;
    const p = r.particles;
    const buffers = { params: r.params, cellOfParticle: p.cellOfParticle, rankInCell: p.rankInCell, cellStart: r.grid.cellStart, sortedKeys: p.sortedKeys, sortedSource: p.sortedSource, scatteredSource: p.scatteredSource };
    this.scatter.bind(buffers);
    this.stabilise.bind(buffers);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    computePass(encoder, this.label, profiler, (pass) => {
      this.scatter.dispatch(pass, r.particles.count);
      this.stabilise.dispatch(pass, r.particles.count);
    });
  }
}
