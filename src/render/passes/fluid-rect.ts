import { cachedPipelineLayout } from '../../gpu/pipeline-cache.ts';
import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import { computeBindGroupLayout, createComputePipeline } from '../../gpu/compute.ts';
import { renderShaderSource } from '../shaders.ts';
import type { RenderFrame, RenderPass } from '../frame.ts';
import { bindGroupByName } from '../../gpu/wgsl-bindings.ts';

const CHUNK = 64;
const WORKGROUP_SIZE = 64;
/** struct ScreenRect of render-common.wgsl: origin, size, depthRange, flowOrigin, flowSize (8 bytes each). */
const SCREEN_RECT_BYTES = 40;
/** One indirect dispatch's arguments (x, y, z). */
const DISPATCH_BYTES = 12;
/** Offsets into `tiles` of the 8×8 dispatches over the rectangle on the G-buffer and on the flow's grid. */
export const GBUFFER_TILES_OFFSET = 0;
export const FLOW_TILES_OFFSET = DISPATCH_BYTES;

/**
 * The fluid's screen rectangle, computed on the GPU each frame (shaders/fluid-rect.wgsl): the
 * curvature flow is dispatched indirectly over it and the shading quad covers only it.
 */
export class FluidRectPass implements RenderPass {
  readonly rect: GPUBuffer;
  readonly tiles: GPUBuffer;
  private readonly bounds: GPUBuffer;
  private group?: GPUBindGroup;
  private boundPositions?: GPUBuffer;
  private count = 0;

  private constructor(
    private readonly device: GPUDevice,
    registry: BufferRegistry,
    private readonly layout: GPUBindGroupLayout,
    private readonly reset: GPUComputePipeline,
    private readonly reduce: GPUComputePipeline,
    private readonly screen: GPUComputePipeline,
    private readonly uniforms: GPUBuffer,
  ) {
    const S = GPUBufferUsage.STORAGE;
    this.bounds = registry.create({ label: 'fluid bounds', size: 24, usage: S });
    this.rect = registry.create({ label: 'fluid rect', size: SCREEN_RECT_BYTES, usage: S | GPUBufferUsage.COPY_SRC });
    this.tiles = registry.create({ label: 'fluid tiles', size: 2 * DISPATCH_BYTES, usage: S | GPUBufferUsage.INDIRECT | GPUBufferUsage.COPY_SRC });
  }

  static async create(device: GPUDevice, registry: BufferRegistry, uniforms: GPUBuffer): Promise<FluidRectPass> {
    const layout = computeBindGroupLayout(device, 'fluid-rect', ['uniform', 'read-only-storage', 'storage', 'storage', 'storage']);
    const pipelineLayout = cachedPipelineLayout(device, { label: 'fluid-rect', bindGroupLayouts: [layout] });
    const code = renderShaderSource('fluid-rect');
    const make = (entryPoint: string) =>
      createComputePipeline(device, { label: 'fluid-rect', code, entryPoint, layout: pipelineLayout, constants: { CHUNK, WORKGROUP_SIZE } });
    const [reset, reduce, screen] = await Promise.all([make('resetBounds'), make('reduceBounds'), make('screenRect')]);
    return new FluidRectPass(device, registry, layout, reset, reduce, screen, uniforms);
  }

  readonly label = 'fluid-rect';

  encode({ encoder, inputs, profiler }: RenderFrame): void {
    const { positions, count } = inputs.particles;
    if (positions !== this.boundPositions) {
      this.group = bindGroupByName(this.device, { label: 'fluid-rect', layout: this.layout, code: renderShaderSource('fluid-rect') }, {
        render: this.uniforms,
        positions,
        bounds: this.bounds,
        rect: this.rect,
        tiles: this.tiles,
      });
      this.boundPositions = positions;
    }
    this.count = count;
    const pass = encoder.beginComputePass({ label: 'fluid-rect', timestampWrites: profiler?.passTimestamps('fluid-rect') });
    pass.setBindGroup(0, this.group!);
    pass.setPipeline(this.reset);
    pass.dispatchWorkgroups(1);
    pass.setPipeline(this.reduce);
    pass.dispatchWorkgroups(Math.ceil(Math.ceil(this.count / CHUNK) / WORKGROUP_SIZE));
    pass.setPipeline(this.screen);
    pass.dispatchWorkgroups(1);
    pass.end();
  }
}
