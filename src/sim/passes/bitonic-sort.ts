import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import type { GpuProfiler } from '../../gpu/profiler.ts';
import { ComputeKernel } from '../kernel.ts';
import { BITONIC_STAGE } from '../uniforms.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/** The (j, k) of every compare-exchange stage of a bitonic sort of n = 2^m elements, in order. */
export function bitonicStages(n: number): { j: number; k: number }[] {
  const stages: { j: number; k: number }[] = [];
  for (let k = 2; k <= n; k *= 2) for (let j = k / 2; j >= 1; j /= 2) stages.push({ j, k });
  return stages;
}

/**
 * 1.0 + 1.1 on the bitonic path: write padded (voxel, index) pairs, then sort them with a bitonic
 * merge sort, one dispatch per stage, each stage's (j, k) at its own dynamic offset.
 */
export class BitonicSortPass implements SimStage {
  readonly label = 'bitonic-sort';
  private resources?: SimResources;
  private stageUniforms?: GPUBuffer;
  private stageCount = 0;
  private readonly stride: number;

  private constructor(
    device: GPUDevice,
    private readonly registry: BufferRegistry,
    private readonly writeKeys: ComputeKernel,
    private readonly sortStage: ComputeKernel,
  ) {
    this.stride = Math.max(device.limits.minUniformBufferOffsetAlignment, BITONIC_STAGE.size);
  }

  static async create(device: GPUDevice, registry: BufferRegistry): Promise<BitonicSortPass> {
    const [writeKeys, sortStage] = await Promise.all([
      ComputeKernel.create(device, {
        label: 'bitonic-keys',
        shader: 'bitonic-keys',
      }),
      ComputeKernel.create(device, {
        label: 'bitonic-sort',
        shader: 'bitonic-sort',
        // One window of the stage uniforms per stage, chosen by the dispatch's offset.
        dynamicOffsets: ['stage'],
      }),
    ]);
    return new BitonicSortPass(device, registry, writeKeys, sortStage);
  }

  bind(r: SimResources): void {
    this.resources = r;
    const p = r.particles;
    const stages = bitonicStages(p.paddedCount);
    this.stageCount = stages.length;
    const data = new Uint8Array(Math.max(1, stages.length) * this.stride);
    stages.forEach(({ j, k }, s) => data.set(new Uint8Array(BITONIC_STAGE.pack({ j, k })), s * this.stride));
    this.registry.destroy(this.stageUniforms);
    this.stageUniforms = this.registry.createWithData('bitonic stages', data, GPUBufferUsage.UNIFORM);
    this.writeKeys.bind({ params: r.params, positions: p.current.positions, keys: p.sortedKeys, values: p.sortedSource });
    this.sortStage.bind({ stage: { buffer: this.stageUniforms, size: BITONIC_STAGE.size }, keys: p.sortedKeys, values: p.sortedSource });
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const p = this.resources!.particles;
    computePass(encoder, this.label, profiler, (pass) => {
      this.writeKeys.dispatch(pass, p.paddedCount);
      for (let s = 0; s < this.stageCount; s++) this.sortStage.dispatch(pass, p.paddedCount / 2, 0, s * this.stride);
    });
  }

  destroy(): void {
    this.registry.destroy(this.stageUniforms);
    this.stageUniforms = undefined;
  }
}
