import { cachedBindGroupLayout, cachedPipelineLayout } from '../../gpu/pipeline-cache.ts';
import { createRenderPipeline } from '../../gpu/compute.ts';
import { bindGroupByName } from '../../gpu/wgsl-bindings.ts';
import { renderShaderSource } from '../shaders.ts';
import type { RenderFrame, RenderPass } from '../frame.ts';
import { ENVIRONMENT_FORMAT } from './environment.ts';

/**
 * The bodies in the water (shaders/bodies-render.wgsl), ray-traced from the simulation's body
 * table: `behind` into the environment texture after the environment pass (the water refracts
 * them), `over` onto the output after the shading pass where a body is nearer than the water.
 * Built the first time a scene with bodies is drawn, encoded in the final view only.
 */
export class BodiesPass {
  readonly behind: RenderPass;
  readonly over: RenderPass;
  private group?: GPUBindGroup;
  private key: readonly unknown[] = [];

  private constructor(
    private readonly device: GPUDevice,
    private readonly layout: GPUBindGroupLayout,
    behind: GPURenderPipeline,
    over: GPURenderPipeline,
  ) {
    this.behind = { label: 'bodies (behind)', encode: (frame) => this.draw(frame, behind, frame.environment.createView(), 'bodies (behind)') };
    this.over = { label: 'bodies (over)', encode: (frame) => this.draw(frame, over, frame.output, 'bodies (over)') };
  }

  static async create(device: GPUDevice, format: GPUTextureFormat): Promise<BodiesPass> {
    const F = GPUShaderStage.FRAGMENT;
    const layout = cachedBindGroupLayout(device, {
      label: 'bodies',
      entries: [
        { binding: 0, visibility: GPUShaderStage.VERTEX | F, buffer: { type: 'uniform' } },
        { binding: 1, visibility: F, buffer: { type: 'uniform' } },
        { binding: 2, visibility: F, texture: { sampleType: 'unfilterable-float' } },
      ],
    });
    const pipelineLayout = cachedPipelineLayout(device, { label: 'bodies', bindGroupLayouts: [layout] });
    const code = renderShaderSource('bodies-render');
    const pipeline = (entryPoint: string, target: GPUTextureFormat) =>
      createRenderPipeline(device, `bodies (${entryPoint})`, code, (module) => ({
        layout: pipelineLayout,
        vertex: { module, entryPoint: 'vsViewRay' },
        fragment: { module, entryPoint, targets: [{ format: target }] },
      }));
    const [behind, over] = await Promise.all([pipeline('fsBehind', ENVIRONMENT_FORMAT), pipeline('fsOver', format)]);
    return new BodiesPass(device, layout, behind, over);
  }

  private draw(frame: RenderFrame, pipeline: GPURenderPipeline, target: GPUTextureView, label: string): void {
    const table = frame.inputs.particles.bodies;
    if (!table) return;
    const key = [table, frame.uniforms, frame.smoothDepth];
    if (!this.group || key.some((k, i) => k !== this.key[i])) {
      this.group = bindGroupByName(this.device, { label: 'bodies', layout: this.layout, code: renderShaderSource('bodies-render') }, { render: frame.uniforms, bodyTable: table, smoothDepth: frame.smoothDepth });
      this.key = key;
    }
    const pass = frame.encoder.beginRenderPass({
      label,
      colorAttachments: [{ view: target, loadOp: 'load', storeOp: 'store' }],
      timestampWrites: frame.profiler?.passTimestamps(label),
    });
    pass.setBindGroup(0, this.group);
    pass.setPipeline(pipeline);
    pass.draw(3);
    pass.end();
  }
}
