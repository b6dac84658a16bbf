import { cachedPipelineLayout } from '../../gpu/pipeline-cache.ts';
import { createComputePipeline } from '../../gpu/compute.ts';
import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { GBuffer } from '../gbuffer.ts';
import { renderShaderSource } from '../shaders.ts';
import { depthFilterGroup, depthFilterLayout } from './depth-filter.ts';
import { FLOW_TILES_OFFSET, GBUFFER_TILES_OFFSET } from './fluid-rect.ts';
import type { RenderPass } from '../frame.ts';

/**
 * The curvature flow's coarser grid (shaders/flow-resample.wgsl): the raw depth down to the flow's
 * grid before its steps (into flowB's corner), and the result back up to the G-buffer, edge-aware,
 * after them. Encoded only when the flow runs on a coarser grid than the G-buffer.
 */
export class FlowResamplePass {
  private groups: { down: GPUBindGroup; upFromA: GPUBindGroup; upFromB: GPUBindGroup } | undefined;

  private constructor(
    private readonly device: GPUDevice,
    private readonly layout: GPUBindGroupLayout,
    private readonly down: GPUComputePipeline,
    private readonly up: GPUComputePipeline,
  ) {}

  static async create(device: GPUDevice): Promise<FlowResamplePass> {
    const layout = depthFilterLayout(device, 'flow-resample', true);
    const pipelineLayout = cachedPipelineLayout(device, { label: 'flow-resample', bindGroupLayouts: [layout] });
    const code = renderShaderSource('flow-resample');
    const [down, up] = await Promise.all(
      ['downsample', 'upsample'].map((entryPoint) => createComputePipeline(device, { label: 'flow-resample', code, entryPoint, layout: pipelineLayout })),
    );
    return new FlowResamplePass(device, layout, down, up);
  }

  /** Rebuilds the bind groups for a new G-buffer. */
  bind(g: GBuffer, uniforms: GPUBuffer, rect: GPUBuffer): void {
    const group = (from: GPUTexture, to: GPUTexture) => depthFilterGroup(this.device, this.layout, 'flow-resample', { uniforms, rect, from, to, rawDepth: g.rawDepth });
    this.groups = { down: group(g.rawDepth, g.flowB), upFromA: group(g.flowA, g.flowB), upFromB: group(g.flowB, g.flowA) };
  }

  /** The raw depth onto the flow's grid, in flowB (where CurvatureFlowPass starts on a coarse grid). */
  readonly downsample: RenderPass = {
    label: 'flow-downsample',
    encode: ({ encoder, tiles, profiler }) => this.dispatch(encoder, 'flow-downsample', this.down, this.groups?.down, tiles, FLOW_TILES_OFFSET, profiler),
  };

  /** The flow's result back onto the G-buffer, into the other flow texture, which the frame then shades. */
  readonly upsample: RenderPass = {
    label: 'flow-upsample',
    encode: (frame) => {
      const g = frame.gbuffer;
      const fromA = frame.smoothDepth === g.flowA;
      this.dispatch(frame.encoder, 'flow-upsample', this.up, fromA ? this.groups?.upFromA : this.groups?.upFromB, frame.tiles, GBUFFER_TILES_OFFSET, frame.profiler);
      frame.smoothDepth = fromA ? g.flowB : g.flowA;
    },
  };

  private dispatch(encoder: GPUCommandEncoder, label: string, pipeline: GPUComputePipeline, group: GPUBindGroup | undefined, tiles: GPUBuffer, offset: number, profiler?: GpuProfiler): void {
    if (!group) throw new Error('FlowResamplePass.bind() must be called before encoding');
    const pass = encoder.beginComputePass({ label, timestampWrites: profiler?.passTimestamps(label) });
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, group);
    pass.dispatchWorkgroupsIndirect(tiles, offset);
    pass.end();
  }
}
