import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import type { GpuProfiler } from '../../gpu/profiler.ts';
import { stagedBytes } from '../../gpu/readback.ts';
import { ComputeKernel } from '../kernel.ts';
import { computePass, type SimResources } from '../stage.ts';
import { STEP_STATE } from '../uniforms.ts';
import { decodeStepState, type StepStateReadback } from '../step-state.ts';

const CHUNK = 256;

/** What the GPU reduces from the particle state (shaders/stats.wgsl). */
export interface FluidStats {
  readonly maxSpeed: number;
  /** max(ρ/ρ0 − 1) over the particles (how compressed the most compressed one is). */
  readonly maxCompression: number;
  /** mean |ρ/ρ0 − 1|. */
  readonly meanDeviation: number;
  /** Particles with a NaN or infinity in their state. */
  readonly nonFinite: number;
  /** The GPU-side step state at the same moment (dt, time, counters). */
  readonly step: StepStateReadback;
}

/**
 * Reduces the current state to FluidStats on the GPU and reads it back asynchronously: encode()
 * after a frame's steps, then collect() after submit resolves once the GPU is done. While the
 * previous readback is in flight, encode() does nothing, so the frame never waits.
 */
export class StatsPass {
  readonly label = 'stats';
  private resources?: SimResources;
  private partials?: GPUBuffer;
  private readonly result: GPUBuffer;
  private readonly readback: GPUBuffer;
  private pending = false;
  private encoded = false;

  private constructor(
    private readonly registry: BufferRegistry,
    private readonly partial: ComputeKernel,
    private readonly final: ComputeKernel,
  ) {
    this.result = registry.create({ label: 'fluid stats', size: 16, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
    this.readback = registry.create({ label: 'fluid stats readback', size: 16 + STEP_STATE.size, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
  }

  static async create(device: GPUDevice, registry: BufferRegistry): Promise<StatsPass> {
    const options = {
      shader: 'stats',
      constants: { CHUNK },
    } as const;
    const [partial, final] = await Promise.all([
      ComputeKernel.create(device, { ...options, label: 'stats partial', entryPoint: 'reducePartials' }),
      ComputeKernel.create(device, { ...options, label: 'stats final', entryPoint: 'reduceFinal' }),
    ]);
    return new StatsPass(registry, partial, final);
  }

  bind(r: SimResources): void {
    this.resources = r;
    this.registry.destroy(this.partials);
    this.partials = this.registry.create({ label: 'stats partials', size: Math.ceil(r.particles.count / CHUNK) * 16, usage: GPUBufferUsage.STORAGE });
    const buffers = { params: r.params, positions: r.particles.current.positions, velocities: r.particles.current.velocities, density: r.particles.density, partials: this.partials, stats: this.result };
    this.partial.bind(buffers);
    this.final.bind(buffers);
  }

  /** Encodes the reduction and its copy, unless the last readback is still pending; says whether it did. */
  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): boolean {
    this.encoded = false;
    if (this.pending || !this.resources) return false;
    const count = this.resources.particles.count;
    computePass(encoder, this.label, profiler, (pass) => {
      this.partial.dispatch(pass, Math.ceil(count / CHUNK));
      this.final.dispatch(pass, 1);
    });
    encoder.copyBufferToBuffer(this.result, 0, this.readback, 0, 16);
    encoder.copyBufferToBuffer(this.resources.stepState, 0, this.readback, 16, STEP_STATE.size);
    this.encoded = true;
    return true;
  }

  /** After submit: the stats of this frame, or null if this frame did not encode them. */
  async collect(): Promise<FluidStats | null> {
    if (!this.encoded) return null;
    this.encoded = false;
    this.pending = true;
    try {
      const bytes = await stagedBytes(this.readback);
      const f = new Float32Array(bytes, 0, 4);
      const u = new Uint32Array(bytes, 0, 4);
      return { maxSpeed: f[0], maxCompression: f[1], meanDeviation: f[2], nonFinite: u[3], step: decodeStepState(bytes.slice(16)) };
    } finally {
      this.pending = false;
    }
  }
}
