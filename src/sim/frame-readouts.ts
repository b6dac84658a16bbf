import type { BufferRegistry } from '../gpu/buffer-registry.ts';
import type { GpuProfiler } from '../gpu/profiler.ts';
import { stagedBytes } from '../gpu/readback.ts';
import { StatsPass, type FluidStats } from './passes/stats.ts';
import type { ParticleBuffers } from './resources.ts';
import type { SimResources } from './stage.ts';
import { decodeStepState, type StepStateReadback } from './step-state.ts';

/** Positions (xyzw), densities and the step state, read back without stalling (live validation). */
export interface ParticleSnapshot {
  readonly count: number;
  readonly positions: Float32Array;
  readonly velocities: Float32Array;
  readonly density: Float32Array;
  readonly step: StepStateReadback;
}

/** What the readouts copy from: the simulation's current buffers. */
export interface ReadoutSources {
  readonly particles: ParticleBuffers;
  readonly stepState: GPUBuffer;
  /** What the statistics pass binds. */
  readonly resources: SimResources;
  /** Hands each step state read back to the simulation (the solver's budget follows it). */
  observe(step: StepStateReadback): StepStateReadback;
}

/**
 * What a frame reads back without waiting for the GPU: the statistics reduction (built only for
 * simulations whose statistics are shown) and the particle snapshot (live validation). Each is
 * encoded after the frame's steps and read once the GPU is done; while one is still being read,
 * the next frame encodes none.
 */
export class FrameReadouts {
  private statsPass?: StatsPass;
  private snapshotStaging?: GPUBuffer;
  private snapshotBusy = false;

  constructor(
    private readonly device: GPUDevice,
    private readonly registry: BufferRegistry,
    private readonly sources: () => ReadoutSources,
  ) {}

  /** Builds the statistics reduction (only simulations whose statistics are shown need it). */
  async enableStats(): Promise<void> {
    if (this.statsPass) return;
    this.statsPass = await StatsPass.create(this.device, this.registry);
    this.statsPass.bind(this.sources().resources);
  }

  bind(resources: SimResources): void {
    this.statsPass?.bind(resources);
  }

  /** Encodes the statistics of the current state; false while the last readback is pending or stats are off. */
  encodeStats(encoder: GPUCommandEncoder, profiler?: GpuProfiler): boolean {
    return this.statsPass?.encode(encoder, profiler) ?? false;
  }

  /** After submit: the statistics encoded in this frame, or null. */
  async collectStats(): Promise<FluidStats | null> {
    const stats = this.statsPass ? await this.statsPass.collect() : null;
    if (stats) this.sources().observe(stats.step);
    return stats;
  }

  /**
   * Encodes a copy of positions, velocities, density and the step state into a staging buffer:
   * call after the steps, submit, then await the returned function. Null while the previous
   * snapshot is still being read.
   */
  encodeSnapshot(encoder: GPUCommandEncoder): (() => Promise<ParticleSnapshot>) | null {
    if (this.snapshotBusy) return null;
    const { particles: p, stepState, observe } = this.sources();
    const sources = [p.current.positions, p.current.velocities, p.density, stepState];
    const total = sources.reduce((s, b) => s + b.size, 0);
    if (!this.snapshotStaging || this.snapshotStaging.size !== total) {
      this.registry.destroy(this.snapshotStaging);
      this.snapshotStaging = this.registry.create({ label: 'snapshot', size: total, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
    }
    const staging = this.snapshotStaging;
    let offset = 0;
    for (const b of sources) {
      encoder.copyBufferToBuffer(b, 0, staging, offset, b.size);
      offset += b.size;
    }
    this.snapshotBusy = true;
    const count = p.count;
    return async () => {
      try {
        const bytes = await stagedBytes(staging);
        return {
          count,
          positions: new Float32Array(bytes, 0, 4 * count),
          velocities: new Float32Array(bytes, 16 * count, 4 * count),
          density: new Float32Array(bytes, 32 * count, count),
          step: observe(decodeStepState(bytes.slice(36 * count))),
        };
      } finally {
        this.snapshotBusy = false;
      }
    };
  }

  /** A new particle count: the snapshot's staging buffer no longer fits (one being read is left to finish). */
  resized(): void {
    if (this.snapshotBusy) return;
    this.registry.destroy(this.snapshotStaging);
    this.snapshotStaging = undefined;
  }
}
