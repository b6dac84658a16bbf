import { BufferRegistry } from '../gpu/buffer-registry.ts';
import type { GpuProfiler } from '../gpu/profiler.ts';
import { deriveConstants, type DerivedConstants, type SphParameters } from '../physics/parameters.ts';
import { checkCapacity } from './capacity.ts';
import { SIM_PARAMS, packSimParams } from './uniforms.ts';
import { GridBuffers, ParticleBuffers } from './resources.ts';
import type { SimResources, SimStage } from './stage.ts';
import { GridInsertPass } from './passes/grid-insert.ts';
import { PrefixSumPass } from './passes/prefix-sum.ts';
import { CountingScatterPass } from './passes/counting-scatter.ts';
import { BitonicSortPass } from './passes/bitonic-sort.ts';
import { GridIndexPass } from './passes/grid-index.ts';
import { ReorderPass } from './passes/reorder.ts';
import { DensityPass } from './passes/density.ts';
import { ForcesPass } from './passes/forces.ts';

/** How the (voxel, particle) pairs are sorted: both give the same permutation. */
export type SortMethod = 'counting' | 'bitonic';
export const SORT_METHODS: readonly SortMethod[] = ['counting', 'bitonic'];

export interface SimulationSetup {
  readonly params: SphParameters;
  /** xyz per particle [m]. */
  readonly positions: Float32Array;
  /** xyz per particle [m/s]; zero when omitted. */
  readonly velocities?: Float32Array;
  readonly sort?: SortMethod;
}

/** The particle state read back to the CPU (tests, analysis); arrays in the GPU's current order. */
export interface ParticleReadback {
  readonly count: number;
  /** xyzw per particle. */
  readonly positions: Float32Array;
  /** xyzw per particle. */
  readonly velocities: Float32Array;
  readonly ids: Uint32Array;
  /** Density at the start of the last step. */
  readonly density: Float32Array;
}

export interface GridReadback {
  readonly sortedKeys: Uint32Array;
  readonly sortedSource: Uint32Array;
  readonly cellStart: Uint32Array;
}

type StageSet = { passes: SimStage[]; destroy(): void };

/**
 * The SPH simulation on the GPU: owns the particle buffers and the passes of one step, and encodes
 * steps into a command encoder. DOM-free: it needs only a GPUDevice, so the same code runs in a
 * page, under Node (Dawn) and in tests.
 *
 * One step (all compute passes, no CPU work or readback):
 *   counting path: grid-insert → prefix-sum → counting-scatter → reorder → density → forces
 *   bitonic path:  bitonic-sort (keys + stages) → grid-index → reorder → density → forces
 */
export class Simulation {
  readonly buffers: BufferRegistry;
  private readonly paramsBuffer: GPUBuffer;
  private readonly stageSets = new Map<SortMethod, StageSet>();
  private particles: ParticleBuffers;
  private grid: GridBuffers;
  private params: SphParameters;
  private constants: DerivedConstants;
  private sort: SortMethod;
  private stepCount = 0;

  private constructor(
    private readonly device: GPUDevice,
    setup: SimulationSetup,
  ) {
    this.buffers = new BufferRegistry(device);
    this.params = setup.params;
    this.constants = deriveConstants(setup.params);
    this.sort = setup.sort ?? 'counting';
    const count = setup.positions.length / 3;
    checkCapacity(device.limits, count, this.constants.grid.cellCount);
    this.paramsBuffer = this.buffers.create({ label: 'sim params', size: SIM_PARAMS.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.particles = new ParticleBuffers(this.buffers, count);
    this.grid = new GridBuffers(this.buffers, this.constants.grid.cellCount);
    this.uploadParticles(setup.positions, setup.velocities);
    this.writeParams();
  }

  static async create(device: GPUDevice, setup: SimulationSetup): Promise<Simulation> {
    const sim = new Simulation(device, setup);
    await sim.stagesFor(sim.sort);
    return sim;
  }

  get particleCount(): number {
    return this.particles.count;
  }

  get parameters(): SphParameters {
    return this.params;
  }

  get derived(): DerivedConstants {
    return this.constants;
  }

  get sortMethod(): SortMethod {
    return this.sort;
  }

  /** Steps encoded since creation or the last setParticles. */
  get steps(): number {
    return this.stepCount;
  }

  /** The buffers the renderer reads (never writes): current positions, velocities, density. */
  get state(): { readonly positions: GPUBuffer; readonly velocities: GPUBuffer; readonly density: GPUBuffer; readonly count: number } {
    return {
      positions: this.particles.current.positions,
      velocities: this.particles.current.velocities,
      density: this.particles.density,
      count: this.particles.count,
    };
  }

  /** Names of the passes one step encodes, in order. */
  get passLabels(): string[] {
    return this.stageSets.get(this.sort)?.passes.map((p) => p.label) ?? [];
  }

  /** Encodes one step. With a recording profiler, each pass is timed under its label. */
  encodeStep(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const set = this.stageSets.get(this.sort);
    if (!set) throw new Error(`the ${this.sort} sort's passes are not built: await setSortMethod() first`);
    for (const pass of set.passes) pass.encode(encoder, profiler);
    this.stepCount++;
  }

  /** Encodes and submits `count` steps. */
  step(count = 1, profiler?: GpuProfiler): void {
    const encoder = this.device.createCommandEncoder({ label: 'sph steps' });
    for (let s = 0; s < count; s++) this.encodeStep(encoder, profiler);
    profiler?.resolve(encoder);
    this.device.queue.submit([encoder.finish()]);
  }

  /**
   * New parameters. Constants are re-derived; the grid buffers are rebuilt (and the old ones
   * destroyed) only when the voxel count changes, everything else is one uniform write.
   */
  setParameters(params: SphParameters): void {
    const constants = deriveConstants(params);
    checkCapacity(this.device.limits, this.particles.count, constants.grid.cellCount);
    this.params = params;
    this.constants = constants;
    if (constants.grid.cellCount !== this.grid.cellCount) {
      this.grid.destroy();
      this.grid = new GridBuffers(this.buffers, constants.grid.cellCount);
      this.rebind();
    }
    this.writeParams();
  }

  async setSortMethod(sort: SortMethod): Promise<void> {
    await this.stagesFor(sort);
    this.sort = sort;
  }

  /** Replaces all particles. Buffers are rebuilt (old ones destroyed) when the count changes. */
  setParticles(positions: Float32Array, velocities?: Float32Array): void {
    const count = positions.length / 3;
    if (count !== this.particles.count) {
      checkCapacity(this.device.limits, count, this.constants.grid.cellCount);
      this.particles.destroy();
      this.particles = new ParticleBuffers(this.buffers, count);
      this.rebind();
      this.writeParams();
    }
    this.uploadParticles(positions, velocities);
    this.stepCount = 0;
  }

  async readState(): Promise<ParticleReadback> {
    const p = this.particles;
    const [positions, velocities, ids, density] = await this.readBuffers([
      p.current.positions,
      p.current.velocities,
      p.current.ids,
      p.density,
    ]);
    return {
      count: p.count,
      positions: new Float32Array(positions),
      velocities: new Float32Array(velocities),
      ids: new Uint32Array(ids),
      density: new Float32Array(density),
    };
  }

  /** The last step's sorted keys and indices (first N entries) and voxel starts. */
  async readGrid(): Promise<GridReadback> {
    const n = this.particles.count;
    const [keys, source, starts] = await this.readBuffers([this.particles.sortedKeys, this.particles.sortedSource, this.grid.cellStart]);
    return {
      sortedKeys: new Uint32Array(keys).slice(0, n),
      sortedSource: new Uint32Array(source).slice(0, n),
      cellStart: new Uint32Array(starts),
    };
  }

  destroy(): void {
    for (const set of this.stageSets.values()) set.destroy();
    this.stageSets.clear();
    this.buffers.destroyAll();
  }

  private get resources(): SimResources {
    return { params: this.paramsBuffer, particles: this.particles, grid: this.grid };
  }

  private async stagesFor(sort: SortMethod): Promise<StageSet> {
    const existing = this.stageSets.get(sort);
    if (existing) return existing;
    const d = this.device;
    const [reorder, density, forces] = await Promise.all([ReorderPass.create(d), DensityPass.create(d), ForcesPass.create(d)]);
    let set: StageSet;
    if (sort === 'counting') {
      const [insert, scan, scatter] = await Promise.all([GridInsertPass.create(d), PrefixSumPass.create(d, this.buffers), CountingScatterPass.create(d)]);
      set = { passes: [insert, scan, scatter, reorder, density, forces], destroy: () => scan.destroy() };
    } else {
      const [bitonic, index] = await Promise.all([BitonicSortPass.create(d, this.buffers), GridIndexPass.create(d)]);
      set = { passes: [bitonic, index, reorder, density, forces], destroy: () => bitonic.destroy() };
    }
    for (const pass of set.passes) pass.bind(this.resources);
    this.stageSets.set(sort, set);
    return set;
  }

  private rebind(): void {
    const r = this.resources;
    for (const set of this.stageSets.values()) for (const pass of set.passes) pass.bind(r);
  }

  private writeParams(): void {
    this.device.queue.writeBuffer(this.paramsBuffer, 0, packSimParams(this.params, this.constants, this.particles.count));
  }

  private uploadParticles(positions: Float32Array, velocities?: Float32Array): void {
    const n = this.particles.count;
    const pos4 = new Float32Array(4 * n);
    const vel4 = new Float32Array(4 * n);
    for (let i = 0; i < n; i++) {
      pos4.set(positions.subarray(3 * i, 3 * i + 3), 4 * i);
      if (velocities) vel4.set(velocities.subarray(3 * i, 3 * i + 3), 4 * i);
    }
    const ids = new Uint32Array(n).map((_, i) => i);
    const q = this.device.queue;
    q.writeBuffer(this.particles.current.positions, 0, pos4);
    q.writeBuffer(this.particles.current.velocities, 0, vel4);
    q.writeBuffer(this.particles.current.ids, 0, ids);
    q.writeBuffer(this.particles.density, 0, new Float32Array(n));
  }

  /** Copies buffers to one staging buffer and maps it (tests and analysis; never in the frame loop). */
  private async readBuffers(sources: GPUBuffer[]): Promise<ArrayBuffer[]> {
    const total = sources.reduce((s, b) => s + b.size, 0);
    const staging = this.device.createBuffer({ label: 'readback', size: total, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
    const encoder = this.device.createCommandEncoder({ label: 'readback' });
    let offset = 0;
    for (const b of sources) {
      encoder.copyBufferToBuffer(b, 0, staging, offset, b.size);
      offset += b.size;
    }
    this.device.queue.submit([encoder.finish()]);
    await staging.mapAsync(GPUMapMode.READ);
    const all = staging.getMappedRange().slice(0);
    staging.destroy();
    offset = 0;
    return sources.map((b) => {
      const part = all.slice(offset, offset + b.size);
      offset += b.size;
      return part;
    });
  }
}
