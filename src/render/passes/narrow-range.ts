import { createComputePipeline } from '../../gpu/compute.ts';
import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { GBuffer } from '../gbuffer.ts';
import { renderShaderSource } from '../shaders.ts';
import { GBUFFER_TILES_OFFSET } from './fluid-rect.ts';

/**
 * The narrow-range filter of the raw depth (shaders/narrow-range.wgsl): a horizontal pass into
 * flowA, a vertical one into flowB, over the fluid's screen rectangle (indirect dispatch).
 */
export class NarrowRangePass {
  private groups: { horizontal: GPUBindGroup; vertical: GPUBindGroup } | undefined;

  private constructor(
    private readonly device: GPUDevice,
    private readonly layout: GPUBindGroupLayout,
    private readonly horizontal: GPUComputePipeline,
    private readonly vertical: GPUComputePipeline,
  ) {}

  static async create(device: GPUDevice): Promise<NarrowRangePass> {
    const C = GPUShaderStage.COMPUTE;
    const layout = device.createBindGroupLayout({
      label: 'narrow-range',
      entries: [
        { binding: 0, visibility: C, buffer: { type: 'uniform' } },
        { binding: 1, visibility: C, texture: { sampleType: 'unfilterable-float' } },
        { binding: 2, visibility: C, storageTexture: { access: 'write-only', format: 'r32float' } },
        { binding: 3, visibility: C, buffer: { type: 'read-only-storage' } },
      ],
    });
    const pipelineLayout = device.createPipelineLayout({ label: 'narrow-range', bindGroupLayouts: [layout] });
    const code = renderShaderSource('narrow-range');
    const [horizontal, vertical] = await Promise.all(
      [1, 0].map((h) => createComputePipeline(device, { label: 'narrow-range', code, entryPoint: 'main', layout: pipelineLayout, constants: { HORIZONTAL: h } })),
    );
    return new NarrowRangePass(device, layout, horizontal, vertical);
  }

  /** Rebuilds the bind groups for a new G-buffer. */
  bind(g: GBuffer, uniforms: GPUBuffer, rect: GPUBuffer): void {
    const group = (from: GPUTexture, to: GPUTexture) =>
      this.device.createBindGroup({
        label: `narrow-range ${from.label} → ${to.label}`,
        layout: this.layout,
        entries: [
          { binding: 0, resource: { buffer: uniforms } },
          { binding: 1, resource: from.createView() },
          { binding: 2, resource: to.createView() },
          { binding: 3, resource: { buffer: rect } },
        ],
      });
    this.groups = { horizontal: group(g.rawDepth, g.flowA), vertical: group(g.flowA, g.flowB) };
  }

  /** Filters the raw depth; returns the texture that holds the result. */
  encode(encoder: GPUCommandEncoder, g: GBuffer, tiles: GPUBuffer, profiler?: GpuProfiler): GPUTexture {
    if (!this.groups) throw new Error('NarrowRangePass.bind() must be called before encoding');
    const pass = encoder.beginComputePass({ label: 'narrow-range', timestampWrites: profiler?.passTimestamps('narrow-range') });
    pass.setPipeline(this.horizontal);
    pass.setBindGroup(0, this.groups.horizontal);
    pass.dispatchWorkgroupsIndirect(tiles, GBUFFER_TILES_OFFSET);
    pass.setPipeline(this.vertical);
    pass.setBindGroup(0, this.groups.vertical);
    pass.dispatchWorkgroupsIndirect(tiles, GBUFFER_TILES_OFFSET);
    pass.end();
    return g.flowB;
  }
}
