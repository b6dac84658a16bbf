import { bindBuffers, computeBindGroupLayout, createComputePipeline, dispatchThreads, type BindingKind } from '../gpu/compute.ts';
import { cachedPipeline } from '../gpu/pipeline-cache.ts';
import { WORKGROUP_SIZE } from './constants.ts';
import { simShaderSource, type SimShaderName } from './shaders.ts';

/**
 * One compute pipeline (a shader entry point with its own bind group layout) and the bind groups
 * made for it. The passes in src/sim/passes are built from these; nothing here is created per frame.
 */
export class ComputeKernel {
  private groups: GPUBindGroup[] = [];

  private constructor(
    private readonly device: GPUDevice,
    readonly label: string,
    private readonly pipeline: GPUComputePipeline,
    private readonly layout: GPUBindGroupLayout,
  ) {}

  static async create(
    device: GPUDevice,
    options: {
      label: string;
      shader: SimShaderName;
      entryPoint?: string;
      bindings: readonly BindingKind[];
      constants?: Record<string, number>;
    },
  ): Promise<ComputeKernel> {
    const constants = { WORKGROUP_SIZE, ...options.constants };
    const code = simShaderSource(options.shader);
    const entryPoint = options.entryPoint ?? 'main';
    const key = JSON.stringify([options.label, entryPoint, constants, options.bindings, code]);
    const { pipeline, layout } = await cachedPipeline(device, key, async () => {
      const layout = computeBindGroupLayout(device, options.label, options.bindings);
      const pipeline = await createComputePipeline(device, {
        label: options.label,
        code,
        entryPoint,
        layout: device.createPipelineLayout({ label: options.label, bindGroupLayouts: [layout] }),
        constants,
      });
      return { pipeline, layout };
    });
    return new ComputeKernel(device, options.label, pipeline, layout);
  }

  /** Replaces the kernel's bind groups (one per list of buffers), after buffers were (re)built. */
  bind(...bufferLists: (GPUBuffer | { buffer: GPUBuffer; size: number })[][]): void {
    this.groups = bufferLists.map((buffers, i) => bindBuffers(this.device, `${this.label} #${i}`, this.layout, buffers));
  }

  /** Dispatches `threads` threads with bind group `group` (and its dynamic offset, if it has one). */
  dispatch(pass: GPUComputePassEncoder, threads: number, group = 0, dynamicOffset?: number): void {
    if (threads <= 0) return;
    pass.setPipeline(this.pipeline);
    if (dynamicOffset === undefined) pass.setBindGroup(0, this.groups[group]);
    else pass.setBindGroup(0, this.groups[group], [dynamicOffset]);
    dispatchThreads(pass, threads, WORKGROUP_SIZE, this.device.limits.maxComputeWorkgroupsPerDimension);
  }
}
