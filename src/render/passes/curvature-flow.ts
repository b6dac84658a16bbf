import { cachedPipelineLayout } from '../../gpu/pipeline-cache.ts';
import { createComputePipeline } from '../../gpu/compute.ts';
import type { GBuffer } from '../gbuffer.ts';
import { renderShaderSource } from '../shaders.ts';
import { depthFilterGroup, depthFilterLayout } from './depth-filter.ts';
import { FLOW_TILES_OFFSET } from './fluid-rect.ts';
import type { RenderFrame, RenderPass } from '../frame.ts';

/**
 * Curvature-flow smoothing of the raw depth: `iterations` explicit steps over the fluid's screen
 * rectangle on the flow's grid (indirect dispatch), ping-ponging flowA and flowB; the raw depth is
 * kept for its debug view. On the G-buffer's own grid the first step reads the raw depth; on a
 * coarser grid it reads flowB, where FlowResamplePass put the downsampled depth. No dispatch at all
 * when iterations is 0.
 */
export class CurvatureFlowPass implements RenderPass {
  private groups: { rawToA: GPUBindGroup; aToB: GPUBindGroup; bToA: GPUBindGroup } | undefined;

  private constructor(
    private readonly device: GPUDevice,
    private readonly layout: GPUBindGroupLayout,
    private readonly pipeline: GPUComputePipeline,
  ) {}

  static async create(device: GPUDevice): Promise<CurvatureFlowPass> {
    const layout = depthFilterLayout(device, 'curvature-flow');
    const pipeline = await createComputePipeline(device, {
      label: 'curvature-flow',
      code: renderShaderSource('curvature-flow'),
      entryPoint: 'main',
      layout: cachedPipelineLayout(device, { label: 'curvature-flow', bindGroupLayouts: [layout] }),
    });
    return new CurvatureFlowPass(device, layout, pipeline);
  }

  /** Rebuilds the bind groups for a new G-buffer. */
  bind(g: GBuffer, uniforms: GPUBuffer, rect: GPUBuffer): void {
    const group = (from: GPUTexture, to: GPUTexture) => depthFilterGroup(this.device, this.layout, 'curvature-flow', { uniforms, rect, from, to });
    this.groups = { rawToA: group(g.rawDepth, g.flowA), aToB: group(g.flowA, g.flowB), bToA: group(g.flowB, g.flowA) };
  }

  /** The texture that holds the result of `iterations` steps (both grids: odd counts end in flowA). */
  static result(g: GBuffer, iterations: number): GPUTexture {
    return iterations === 0 ? g.rawDepth : iterations % 2 === 1 ? g.flowA : g.flowB;
  }

  readonly label = 'curvature-flow';

  /** The plan's steps; on a coarser grid than the G-buffer's they start from flowB (FlowResamplePass's downsample). */
  encode(frame: RenderFrame): void {
    const { encoder, plan, tiles, profiler } = frame;
    const { iterations } = plan;
    const coarse = plan.scale < 1;
    frame.smoothDepth = CurvatureFlowPass.result(frame.gbuffer, iterations);
    if (iterations <= 0 || !this.groups) return;
    const pass = encoder.beginComputePass({ label: 'curvature-flow', timestampWrites: profiler?.passTimestamps('curvature-flow') });
    pass.setPipeline(this.pipeline);
    for (let i = 0; i < iterations; i++) {
      pass.setBindGroup(0, i % 2 === 1 ? this.groups.aToB : i > 0 || coarse ? this.groups.bToA : this.groups.rawToA);
      pass.dispatchWorkgroupsIndirect(tiles, FLOW_TILES_OFFSET);
    }
    pass.end();
  }
}
