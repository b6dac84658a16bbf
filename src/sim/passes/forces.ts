import type { GpuProfiler } from '../../gpu/profiler.ts';
import { ComputeKernel } from '../kernel.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/** Terms of the force pass that a scene may leave out; each combination is its own pipeline. */
export interface ForceFeatures {
  readonly viscosity: boolean;
  readonly interaction: boolean;
  readonly piston: boolean;
}

const key = (f: ForceFeatures) => `${+f.viscosity}${+f.interaction}${+f.piston}`;

/**
 * 3.0 Forces (pressure, viscosity, gravity, the user's push), then integration and walls, in one
 * pass as in the slides' "force update": the new state is written to `current` in sorted order, so
 * no separate acceleration buffer or integration pass is needed. The sorted ids are then copied to
 * `current` as well, which keeps the ids out of the (binding-limited) force shader.
 */
export class ForcesPass implements SimStage {
  readonly label = 'forces';
  private readonly kernels = new Map<string, ComputeKernel>();
  private resources?: SimResources;
  private features: ForceFeatures = { viscosity: true, interaction: false, piston: false };

  private constructor(private readonly device: GPUDevice) {}

  static async create(device: GPUDevice, features: ForceFeatures): Promise<ForcesPass> {
    const pass = new ForcesPass(device);
    await pass.setFeatures(features);
    return pass;
  }

  /** Switches to the pipeline for `features`, compiling it on first use. */
  async setFeatures(features: ForceFeatures): Promise<void> {
    const k = key(features);
    if (!this.kernels.has(k)) {
      const kernel = await ComputeKernel.create(this.device, {
        label: 'forces',
        shader: 'forces',
        bindings: ['uniform', 'read-only-storage', 'read-only-storage', 'read-only-storage', 'read-only-storage', 'storage', 'storage', 'read-only-storage'],
        constants: { VISCOSITY: +features.viscosity, INTERACTION: +features.interaction, PISTON: +features.piston },
      });
      this.kernels.set(k, kernel);
      if (this.resources) this.bindKernel(kernel, this.resources);
    }
    this.features = features;
  }

  get currentFeatures(): ForceFeatures {
    return this.features;
  }

  bind(r: SimResources): void {
    this.resources = r;
    for (const kernel of this.kernels.values()) this.bindKernel(kernel, r);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    const kernel = this.kernels.get(key(this.features))!;
    computePass(encoder, this.label, profiler, (pass) => kernel.dispatch(pass, r.particles.count));
    encoder.copyBufferToBuffer(r.particles.sorted.ids, 0, r.particles.current.ids, 0, r.particles.count * 4);
  }

  private bindKernel(kernel: ComputeKernel, r: SimResources): void {
    const { sorted, current, density } = r.particles;
    kernel.bind([r.params, sorted.positions, sorted.velocities, density, r.grid.cellStart, current.positions, current.velocities, r.stepState]);
  }
}
