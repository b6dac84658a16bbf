import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { StepFeatures } from '../features.ts';
import { KernelVariants } from '../variants.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';
import { CFL_FACTOR, DFSPH_FORCE_FACTOR, FORCE_FACTOR, MIN_TIME_STEP, VISCOUS_FACTOR } from '../../physics/timestep.ts';
import { PBF_CFL_FACTOR, PBF_FORCE_FACTOR } from '../../physics/pbf.ts';

const CHUNK = 256;
type TimestepFlags = { ADAPTIVE: boolean; PISTON: boolean; DFSPH: boolean; PBF: boolean };

/**
 * End of the step (shaders/timestep.wgsl): advances the GPU clock and, with adaptive stepping,
 * reduces max |v| and max |a| over the particles and writes the next dt — all on the GPU.
 */
export class TimestepPass implements SimStage {
  readonly label = 'timestep';
  private resources?: SimResources;
  private partials?: GPUBuffer;
  private adaptive = false;
  private readonly reduce: KernelVariants<TimestepFlags>;
  private readonly advance: KernelVariants<TimestepFlags>;

  private constructor(
    device: GPUDevice,
    private readonly registry: BufferRegistry,
  ) {
    const options = { shader: 'timestep', constants: { CHUNK, CFL_FACTOR, PBF_CFL_FACTOR, VISCOUS_FACTOR, FORCE_FACTOR, DFSPH_FORCE_FACTOR, PBF_FORCE_FACTOR, MIN_DT: MIN_TIME_STEP } } as const;
    this.reduce = new KernelVariants(device, { ...options, label: 'timestep reduce', entryPoint: 'reducePartials' });
    this.advance = new KernelVariants(device, { ...options, label: 'timestep advance', entryPoint: 'advance' });
  }

  static async create(device: GPUDevice, registry: BufferRegistry, features: StepFeatures): Promise<TimestepPass> {
    const pass = new TimestepPass(device, registry);
    await pass.setFeatures(features);
    return pass;
  }

  async setFeatures(f: StepFeatures): Promise<void> {
    const flags = { ADAPTIVE: f.adaptive, PISTON: f.piston, DFSPH: f.solver === 'dfsph', PBF: f.solver === 'pbf' };
    await Promise.all([this.reduce.select(flags), this.advance.select(flags)]);
    this.adaptive = f.adaptive;
  }

  bind(r: SimResources): void {
    this.resources = r;
    this.registry.destroy(this.partials);
    this.partials = this.registry.create({ label: 'timestep partials', size: Math.ceil(r.particles.count / CHUNK) * 16, usage: GPUBufferUsage.STORAGE });
    const buffers = { params: r.params, velocities: r.particles.current.velocities, positions: r.particles.current.positions, partials: this.partials, state: r.stepState };
    this.reduce.bind(buffers);
    this.advance.bind(buffers);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const count = this.resources!.particles.count;
    computePass(encoder, this.label, profiler, (pass) => {
      if (this.adaptive) this.reduce.dispatch(pass, Math.ceil(count / CHUNK));
      this.advance.dispatch(pass, 1);
    });
  }

  destroy(): void {
    this.registry.destroy(this.partials);
    this.partials = undefined;
  }
}
