import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import type { GpuProfiler } from '../../gpu/profiler.ts';
import { SCAN_CHUNK } from '../constants.ts';
import { ComputeKernel } from '../kernel.ts';
import { SCAN_LEVEL } from '../uniforms.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/**
 * Exclusive prefix sum of the voxel counts, in place in cellStart: afterwards cellStart[c] is the
 * first sorted slot of voxel c and cellStart[cellCount] = N. A hierarchy of serial chunk scans
 * (shaders/prefix-sum.wgsl): scan every level upwards, then add the totals back downwards.
 */
export class PrefixSumPass implements SimStage {
  readonly label = 'prefix-sum';
  private levelUniforms: GPUBuffer[] = [];
  private sizes: readonly number[] = [];

  private constructor(
    private readonly registry: BufferRegistry,
    private readonly scan: ComputeKernel,
    private readonly addBack: ComputeKernel,
  ) {}

  static async create(device: GPUDevice, registry: BufferRegistry): Promise<PrefixSumPass> {
    const options = { shader: 'prefix-sum', bindings: ['uniform', 'storage', 'storage'], constants: { CHUNK: SCAN_CHUNK } } as const;
    const [scan, addBack] = await Promise.all([
      ComputeKernel.create(device, { ...options, label: 'prefix-sum scan', entryPoint: 'scanChunks' }),
      ComputeKernel.create(device, { ...options, label: 'prefix-sum add', entryPoint: 'addChunkOffsets' }),
    ]);
    return new PrefixSumPass(registry, scan, addBack);
  }

  bind(r: SimResources): void {
    for (const b of this.levelUniforms) this.registry.destroy(b);
    this.sizes = r.grid.scanSizes;
    this.levelUniforms = this.sizes.map((count, l) =>
      this.registry.createWithData(`scan level ${l}`, SCAN_LEVEL.pack({ count, _pad0: 0, _pad1: 0, _pad2: 0 }), GPUBufferUsage.UNIFORM),
    );
    const groups = this.sizes.map((_, l) => [
      this.levelUniforms[l],
      l === 0 ? r.grid.cellStart : r.grid.scanTotals[l - 1],
      r.grid.scanTotals[l],
    ]);
    this.scan.bind(...groups);
    this.addBack.bind(...groups);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    computePass(encoder, this.label, profiler, (pass) => {
      const levels = this.sizes.length;
      for (let l = 0; l < levels; l++) this.scan.dispatch(pass, Math.ceil(this.sizes[l] / SCAN_CHUNK), l);
      for (let l = levels - 2; l >= 0; l--) this.addBack.dispatch(pass, this.sizes[l], l);
    });
  }

  destroy(): void {
    for (const b of this.levelUniforms) this.registry.destroy(b);
    this.levelUniforms = [];
  }
}
