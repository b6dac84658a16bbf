import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import type { GpuProfiler } from '../../gpu/profiler.ts';
import { SCAN_CHUNK } from '../constants.ts';
import { ComputeKernel } from '../kernel.ts';
import { SCAN_LEVEL } from '../uniforms.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/**
 * Exclusive prefix sum of the voxel counts, in place in cellStart: afterwards cellStart[c] is the
 * first sorted slot of voxel c and cellStart[cellCount] = N. A hierarchy of serial chunk scans
 * (shaders/prefix-sum.wgsl): the grid insert has counted level 0's chunk totals (level 1), so
 * levels 1… are scanned upwards and their totals added back down, then level 0 is scanned from its
 * chunks' offsets.
 */
export class PrefixSumPass implements SimStage {
  readonly label = 'prefix-sum';
  private levelUniforms: GPUBuffer[] = [];
  private sizes: readonly number[] = [];

  private constructor(
    private readonly registry: BufferRegistry,
    private readonly scan: ComputeKernel,
    private readonly addBack: ComputeKernel,
    private readonly scanFromOffsets: ComputeKernel,
  ) {}

  static async create(device: GPUDevice, registry: BufferRegistry): Promise<PrefixSumPass> {
    const options = { shader: 'prefix-sum', constants: { CHUNK: SCAN_CHUNK } } as const;
    const [scan, addBack, scanFromOffsets] = await Promise.all([
      ComputeKernel.create(device, { ...options, label: 'prefix-sum scan', entryPoint: 'scanChunks' }),
      ComputeKernel.create(device, { ...options, label: 'prefix-sum add', entryPoint: 'addChunkOffsets' }),
      ComputeKernel.create(device, { ...options, label: 'prefix-sum scan from offsets', entryPoint: 'scanChunksFromOffsets' }),
    ]);
    return new PrefixSumPass(registry, scan, addBack, scanFromOffsets);
  }

  bind(r: SimResources): void {
    for (const b of this.levelUniforms) this.registry.destroy(b);
    this.sizes = r.grid.scanSizes;
    this.levelUniforms = this.sizes.map((count, l) =>
      this.registry.createWithData(`scan level ${l}`, SCAN_LEVEL.pack({ count }), GPUBufferUsage.UNIFORM),
    );
    const groups = this.sizes.map((_, l) => ({ level: this.levelUniforms[l], data: l === 0 ? r.grid.cellStart : r.grid.scanTotals[l - 1], chunkTotals: r.grid.scanTotals[l] }));
    this.scan.bind(...groups);
    this.addBack.bind(...groups);
    this.scanFromOffsets.bind(...groups);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    computePass(encoder, this.label, profiler, (pass) => {
      const levels = this.sizes.length;
      const chunks = (l: number) => Math.ceil(this.sizes[l] / SCAN_CHUNK);
      for (let l = 1; l < levels; l++) this.scan.dispatch(pass, chunks(l), l);
      for (let l = levels - 2; l >= 1; l--) this.addBack.dispatch(pass, this.sizes[l], l);
      this.scanFromOffsets.dispatch(pass, chunks(0), 0);
    });
  }

  destroy(): void {
    for (const b of this.levelUniforms) this.registry.destroy(b);
    this.levelUniforms = [];
  }
}
