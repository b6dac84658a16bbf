import type { GpuProfiler } from '../../gpu/profiler.ts';
import { ComputeKernel } from '../kernel.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/**
 * How the bitonic path finds each voxel's first sorted slot: 'slot-step', one thread per sorted slot
 * writing the voxels its key steps past (measured faster), or 'binary-search', one thread per voxel
 * searching the sorted keys, as the slides' stage 1.2 does.
 */
export type IndexMethod = 'slot-step' | 'binary-search';

/** 1.2 Grid index (bitonic path): each voxel's first sorted slot (shaders/grid-index.wgsl). */
export class GridIndexPass implements SimStage {
  readonly label = 'grid-index';
  private resources?: SimResources;
  private readonly kernels = new Map<IndexMethod, ComputeKernel>();
  private method: IndexMethod = 'slot-step';

  private constructor(private readonly device: GPUDevice) {}

  static async create(device: GPUDevice, method: IndexMethod = 'slot-step'): Promise<GridIndexPass> {
    const pass = new GridIndexPass(device);
    await pass.setMethod(method);
    return pass;
  }

  /** Builds the method's kernel on first use. */
  async setMethod(method: IndexMethod): Promise<void> {
    if (!this.kernels.has(method)) {
      const kernel = await ComputeKernel.create(this.device, {
        label: `grid-index (${method})`,
        shader: 'grid-index',
        entryPoint: method === 'slot-step' ? 'slotStep' : 'binarySearch',
      });
      if (this.resources) this.bindKernel(kernel, this.resources);
      this.kernels.set(method, kernel);
    }
    this.method = method;
  }

  bind(r: SimResources): void {
    this.resources = r;
    for (const kernel of this.kernels.values()) this.bindKernel(kernel, r);
  }

  private bindKernel(kernel: ComputeKernel, r: SimResources): void {
    kernel.bind({ params: r.params, sortedKeys: r.particles.sortedKeys, cellStart: r.grid.cellStart });
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    const threads = this.method === 'slot-step' ? r.particles.count + 1 : r.grid.cellCount + 1;
    computePass(encoder, this.label, profiler, (pass) => this.kernels.get(this.method)!.dispatch(pass, threads));
  }
}
