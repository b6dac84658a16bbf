import { cachedBindGroupLayout, cachedPipelineLayout } from '../../gpu/pipeline-cache.ts';
import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import { createRenderPipeline } from '../../gpu/compute.ts';
import { renderShaderSource } from '../shaders.ts';
import { ALPHA_BLEND } from './environment.ts';
import { DENSITY_SLICE } from '../uniforms.ts';
import type { RenderFrame, RenderPass } from '../frame.ts';
import { bindGroupByName } from '../../gpu/wgsl-bindings.ts';

/** ρ/ρ0 − 1 at the ends of the slice's colour map: the density colour mode's 5 %. */
export const SLICE_RANGE = 0.05;

/**
 * A density slice through the middle of the tank (shaders/density-slice.wgsl), over the finished
 * image: the SPH density evaluated at every pixel of the plane from the grid and the particles, on
 * the density colour map. Built the first time it is asked for.
 */
export class DensitySlicePass implements RenderPass {
  private readonly uniform: GPUBuffer;
  private group?: { key: readonly GPUBuffer[]; group: GPUBindGroup };

  private constructor(
    private readonly device: GPUDevice,
    registry: BufferRegistry,
    private readonly dataLayout: GPUBindGroupLayout,
    private readonly pipeline: GPURenderPipeline,
  ) {
    this.uniform = registry.create({ label: 'density slice', size: DENSITY_SLICE.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
  }

  static async create(device: GPUDevice, registry: BufferRegistry, format: GPUTextureFormat, uniformLayout: GPUBindGroupLayout): Promise<DensitySlicePass> {
    const dataLayout = cachedBindGroupLayout(device, {
      label: 'density slice',
      entries: [
        { binding: 0, visibility: GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
        { binding: 1, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'read-only-storage' } },
        { binding: 2, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'read-only-storage' } },
      ],
    });
    const layout = cachedPipelineLayout(device, { label: 'density slice', bindGroupLayouts: [uniformLayout, dataLayout] });
    const pipeline = await createRenderPipeline(device, 'density slice', renderShaderSource('density-slice'), (module) => ({
      layout,
      vertex: { module, entryPoint: 'vsSlice' },
      fragment: { module, entryPoint: 'fsSlice', targets: [{ format, blend: ALPHA_BLEND }] },
      primitive: { topology: 'triangle-strip' },
    }));
    return new DensitySlicePass(device, registry, dataLayout, pipeline);
  }

  readonly label = 'density slice';

  /** Nothing while the positions are not in the offsets' order. */
  encode({ encoder, output, uniformGroup: uniforms, inputs, profiler }: RenderFrame): void {
    const source = inputs.slice;
    if (!source) return;
    const { grid, domain } = source;
    this.device.queue.writeBuffer(
      this.uniform,
      0,
      DENSITY_SLICE.pack({
        origin: grid.origin,
        cellSize: grid.cellSize,
        dims: grid.dims,
        h: source.h,
        lo: [domain.min[0], domain.min[1]],
        hi: [domain.max[0], domain.max[1]],
        z: (domain.min[2] + domain.max[2]) / 2,
        kernelScale: source.kernelScale,
        cubic: source.cubic ? 1 : 0,
        reach: Math.ceil(source.h / grid.cellSize - 1e-6),
        range: SLICE_RANGE,
      }),
    );
    const key = [grid.cellStart, source.positions] as const;
    if (!this.group || this.group.key.some((b, k) => b !== key[k]))
      this.group = {
        key,
        group: bindGroupByName(this.device, { label: 'density slice', layout: this.dataLayout, code: renderShaderSource('density-slice'), group: 1 }, { slice: this.uniform, cellStart: grid.cellStart, positions: source.positions }),
      };
    const pass = encoder.beginRenderPass({
      label: 'density slice',
      colorAttachments: [{ view: output, loadOp: 'load', storeOp: 'store' }],
      timestampWrites: profiler?.passTimestamps('density slice'),
    });
    pass.setPipeline(this.pipeline);
    pass.setBindGroup(0, uniforms);
    pass.setBindGroup(1, this.group.group);
    pass.draw(4);
    pass.end();
  }
}
