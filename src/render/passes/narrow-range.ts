import { cachedPipelineLayout } from '../../gpu/pipeline-cache.ts';
import { createComputePipeline } from '../../gpu/compute.ts';
import type { GBuffer } from '../gbuffer.ts';
import { renderShaderSource } from '../shaders.ts';
import { depthFilterGroup, depthFilterLayout } from './depth-filter.ts';
import { GBUFFER_TILES_OFFSET } from './fluid-rect.ts';
import type { RenderFrame, RenderPass } from '../frame.ts';

/**
 * The narrow-range filter of the raw depth (shaders/narrow-range.wgsl): a horizontal pass into
 * flowA, a vertical one into flowB, over the fluid's screen rectangle (indirect dispatch).
 */
export class NarrowRangePass implements RenderPass {
  private groups: { horizontal: GPUBindGroup; vertical: GPUBindGroup } | undefined;

  private constructor(
    private readonly device: GPUDevice,
    private readonly layout: GPUBindGroupLayout,
    private readonly horizontal: GPUComputePipeline,
    private readonly vertical: GPUComputePipeline,
  ) {}

  static async create(device: GPUDevice): Promise<NarrowRangePass> {
    const layout = depthFilterLayout(device, 'narrow-range');
    const pipelineLayout = cachedPipelineLayout(device, { label: 'narrow-range', bindGroupLayouts: [layout] });
    const code = renderShaderSource('narrow-range');
    const [horizontal, vertical] = await Promise.all(
      [1, 0].map((h) => createComputePipeline(device, { label: 'narrow-range', code, entryPoint: 'main', layout: pipelineLayout, constants: { HORIZONTAL: h } })),
    );
    return new NarrowRangePass(device, layout, horizontal, vertical);
  }

  /** Rebuilds the bind groups for a new G-buffer. */
  bind(g: GBuffer, uniforms: GPUBuffer, rect: GPUBuffer): void {
    const group = (from: GPUTexture, to: GPUTexture) => depthFilterGroup(this.device, this.layout, 'narrow-range', { uniforms, rect, from, to });
    this.groups = { horizontal: group(g.rawDepth, g.flowA), vertical: group(g.flowA, g.flowB) };
  }

  readonly label = 'narrow-range';

  /** Filters the raw depth; the frame shades the result. */
  encode(frame: RenderFrame): void {
    const { encoder, tiles, profiler } = frame;
    if (!this.groups) throw new Error('NarrowRangePass.bind() must be called before encoding');
    const pass = encoder.beginComputePass({ label: 'narrow-range', timestampWrites: profiler?.passTimestamps('narrow-range') });
    pass.setPipeline(this.horizontal);
    pass.setBindGroup(0, this.groups.horizontal);
    pass.dispatchWorkgroupsIndirect(tiles, GBUFFER_TILES_OFFSET);
    pass.setPipeline(this.vertical);
    pass.setBindGroup(0, this.groups.vertical);
    pass.dispatchWorkgroupsIndirect(tiles, GBUFFER_TILES_OFFSET);
    pass.end();
    frame.smoothDepth = frame.gbuffer.flowB;
  }
}
