import { cachedBindGroupLayout, cachedPipelineLayout } from '../../gpu/pipeline-cache.ts';
import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import { createRenderPipeline } from '../../gpu/compute.ts';
import { renderShaderSource } from '../shaders.ts';
import { ALPHA_BLEND } from './environment.ts';
import { GRID_VIEW } from '../uniforms.ts';
import type { RenderFrame, RenderPass } from '../frame.ts';
import { bindGroupByName } from '../../gpu/wgsl-bindings.ts';

/** Particles in a voxel at the top of the overlay's colour map. */
export const GRID_FULL_COUNT = 4;

/**
 * The occupied voxels of the grid (shaders/grid.wgsl) over the finished image: one instanced wire
 * box per voxel, drawn where the voxel offsets give it particles. Built the first time it is asked for.
 */
export class GridPass implements RenderPass {
  private readonly view: GPUBuffer;
  private group?: { cellStart: GPUBuffer; group: GPUBindGroup };

  private constructor(
    private readonly device: GPUDevice,
    registry: BufferRegistry,
    private readonly dataLayout: GPUBindGroupLayout,
    private readonly pipeline: GPURenderPipeline,
  ) {
    this.view = registry.create({ label: 'grid view', size: GRID_VIEW.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
  }

  static async create(device: GPUDevice, registry: BufferRegistry, format: GPUTextureFormat, uniformLayout: GPUBindGroupLayout): Promise<GridPass> {
    const dataLayout = cachedBindGroupLayout(device, {
      label: 'grid overlay',
      entries: [
        { binding: 0, visibility: GPUShaderStage.VERTEX, buffer: { type: 'uniform' } },
        { binding: 1, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } },
      ],
    });
    const layout = cachedPipelineLayout(device, { label: 'grid overlay', bindGroupLayouts: [uniformLayout, dataLayout] });
    const pipeline = await createRenderPipeline(device, 'grid overlay', renderShaderSource('grid'), (module) => ({
      layout,
      vertex: { module, entryPoint: 'vsVoxel' },
      fragment: { module, entryPoint: 'fsVoxel', targets: [{ format, blend: ALPHA_BLEND }] },
      primitive: { topology: 'line-list' },
    }));
    return new GridPass(device, registry, dataLayout, pipeline);
  }

  readonly label = 'grid';

  /** Nothing while the frame's grid is incomplete (between a sort and its offsets). */
  encode({ encoder, output, uniformGroup: uniforms, inputs, profiler }: RenderFrame): void {
    const grid = inputs.grid;
    if (!grid) return;
    this.device.queue.writeBuffer(this.view, 0, GRID_VIEW.pack({ origin: grid.origin, cellSize: grid.cellSize, dims: grid.dims, fullCount: GRID_FULL_COUNT }));
    if (this.group?.cellStart !== grid.cellStart)
      this.group = {
        cellStart: grid.cellStart,
        group: bindGroupByName(this.device, { label: 'grid overlay', layout: this.dataLayout, code: renderShaderSource('grid'), group: 1 }, { grid: this.view, cellStart: grid.cellStart }),
      };
    const pass = encoder.beginRenderPass({
      label: 'grid',
      colorAttachments: [{ view: output, loadOp: 'load', storeOp: 'store' }],
      timestampWrites: profiler?.passTimestamps('grid'),
    });
    pass.setPipeline(this.pipeline);
    pass.setBindGroup(0, uniforms);
    pass.setBindGroup(1, this.group.group);
    pass.draw(24, grid.cellCount);
    pass.end();
  }
}
