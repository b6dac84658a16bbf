import { cachedBindGroupLayout, cachedPipelineLayout } from '../../gpu/pipeline-cache.ts';
import { createRenderPipeline } from '../../gpu/compute.ts';
import { renderShaderSource } from '../shaders.ts';
import type { RenderFrame, RenderPass } from '../frame.ts';
import { bindGroupByName } from '../../gpu/wgsl-bindings.ts';

/** Format of the environment texture the water refracts. */
export const ENVIRONMENT_FORMAT: GPUTextureFormat = 'rgba8unorm';

/** Alpha blending over what is already drawn (the tank's glass, the spray, the overlays). */
export const ALPHA_BLEND: GPUBlendState = {
  color: { srcFactor: 'src-alpha', dstFactor: 'one-minus-src-alpha' },
  alpha: { srcFactor: 'one', dstFactor: 'one-minus-src-alpha' },
};

/**
 * The world behind the water (shaders/environment.wgsl), into its own texture at output
 * resolution: sky, tiled floor with the water's shadow (when the light-thickness map is drawn),
 * the tank's far walls as glass. Encoded in the final view only; the shading pass refracts it.
 */
export class EnvironmentPass implements RenderPass {
  private group?: GPUBindGroup;
  private groupTexture?: GPUTexture;

  private constructor(
    private readonly device: GPUDevice,
    private readonly layout: GPUBindGroupLayout,
    private readonly withShadow: GPURenderPipeline,
    private readonly withoutShadow: GPURenderPipeline,
    private readonly farGlass: GPURenderPipeline,
    private readonly sampler: GPUSampler,
  ) {}

  static async create(device: GPUDevice): Promise<EnvironmentPass> {
    const F = GPUShaderStage.FRAGMENT;
    const layout = cachedBindGroupLayout(device, {
      label: 'environment',
      entries: [
        { binding: 0, visibility: GPUShaderStage.VERTEX | F, buffer: { type: 'uniform' } },
        { binding: 1, visibility: F, texture: { sampleType: 'float' } },
        { binding: 2, visibility: F, sampler: { type: 'filtering' } },
      ],
    });
    const pipelineLayout = cachedPipelineLayout(device, { label: 'environment', bindGroupLayouts: [layout] });
    const code = renderShaderSource('environment');
    const world = (shadow: boolean) =>
      createRenderPipeline(device, `environment (shadow ${shadow ? 'on' : 'off'})`, code, (module) => ({
        layout: pipelineLayout,
        vertex: { module, entryPoint: 'vsViewRay' },
        fragment: { module, entryPoint: 'fsEnvironment', targets: [{ format: ENVIRONMENT_FORMAT }], constants: { SHADOW: shadow ? 1 : 0 } },
      }));
    const [withShadow, withoutShadow, farGlass] = await Promise.all([
      world(true),
      world(false),
      createRenderPipeline(device, 'glass (far walls)', code, (module) => ({
        layout: pipelineLayout,
        vertex: { module, entryPoint: 'vsBox' },
        fragment: { module, entryPoint: 'fsGlass', targets: [{ format: ENVIRONMENT_FORMAT, blend: ALPHA_BLEND }] },
        primitive: { topology: 'triangle-list', cullMode: 'front' },
      })),
    ]);
    const sampler = device.createSampler({ label: 'light thickness', magFilter: 'linear', minFilter: 'linear', addressModeU: 'clamp-to-edge', addressModeV: 'clamp-to-edge' });
    return new EnvironmentPass(device, layout, withShadow, withoutShadow, farGlass, sampler);
  }

  readonly label = 'environment';

  /** Into the frame's environment texture; the water's thickness along the light is read when the frame has a shadow. */
  encode({ encoder, environment: target, uniforms, lightThickness, features, settings, profiler }: RenderFrame): void {
    const shadow = features.shadow;
    if (!this.group || this.groupTexture !== lightThickness) {
      this.group = bindGroupByName(this.device, { label: 'environment', layout: this.layout, code: renderShaderSource('environment') }, { render: uniforms, lightThickness, environmentSampler: this.sampler });
      this.groupTexture = lightThickness;
    }
    const pass = encoder.beginRenderPass({
      label: 'environment',
      colorAttachments: [{ view: target.createView(), loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }],
      timestampWrites: profiler?.passTimestamps('environment'),
    });
    pass.setBindGroup(0, this.group);
    pass.setPipeline(shadow ? this.withShadow : this.withoutShadow);
    pass.draw(3);
    if (settings.showTank) {
      pass.setPipeline(this.farGlass);
      pass.draw(36);
    }
    pass.end();
  }
}
