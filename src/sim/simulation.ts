import { BufferRegistry } from '../gpu/buffer-registry.ts';
import type { GpuProfiler } from '../gpu/profiler.ts';
import { deriveConstants, type DerivedConstants, type SphParameters } from '../physics/parameters.ts';
import { checkCapacity } from './capacity.ts';
import { CELLS_PER_H } from './constants.ts';
import { gridForDomain, type GridSpec } from '../physics/grid.ts';
import { NO_INTERACTION, SIM_PARAMS, STEP_STATE, WALL_TABLE, neighbourCapacity, neighbourStride, packDfsphParams, packPbfParams, packSimParams, packWallTable, type Interaction } from './uniforms.ts';
import { decodeStepState, type StepStateReadback } from './step-state.ts';
import { PAIR_TERM_PARAMS, packPairTermParams } from './pair-terms.ts';
import { everyFeature, stepFeatures, type StepFeatures } from './features.ts';
import { initialTimeStep } from '../physics/timestep.ts';
import { GridBuffers, ParticleBuffers } from './resources.ts';
import type { SimResources, SimStage } from './stage.ts';
import { GridInsertPass } from './passes/grid-insert.ts';
import { PrefixSumPass } from './passes/prefix-sum.ts';
import { CountingScatterPass } from './passes/counting-scatter.ts';
import { BitonicSortPass } from './passes/bitonic-sort.ts';
import { GridIndexPass, type IndexMethod } from './passes/grid-index.ts';
export type { IndexMethod };
import { ReorderPass } from './passes/reorder.ts';
import { DensityPass } from './passes/density.ts';
import { ForcesPass } from './passes/forces.ts';
import { TimestepPass } from './passes/timestep.ts';
import { StatsPass, type FluidStats } from './passes/stats.ts';
import { InspectPass, type Inspection } from './passes/inspect.ts';
export type { Inspection };
import { DfsphFactorPass } from './passes/dfsph-factor.ts';
import { DfsphSolvePass } from './passes/dfsph-solve.ts';
import { DfsphIntegratePass } from './passes/dfsph-integrate.ts';
import { DfsphBuffers } from './dfsph-buffers.ts';
import { PbfBuffers } from './pbf-buffers.ts';
import { PbfPredictPass } from './passes/pbf-predict.ts';
import { PbfSolvePass } from './passes/pbf-solve.ts';
import { PbfVelocityPass } from './passes/pbf-velocity.ts';
import { PbfVorticityPass } from './passes/pbf-vorticity.ts';
import { DfsphBudget } from './dfsph-budget.ts';
import { WORKGROUP_SIZE } from './constants.ts';
import { dfsphSettings, pbfSettings, solverOf } from '../physics/parameters.ts';
import type { ParticleSource } from '../render/types.ts';

export type { StepStateReadback };

/** How the (voxel, particle) pairs are sorted: both give the same permutation. */
export type SortMethod = 'counting' | 'bitonic';

export interface SimulationSetup {
  readonly params: SphParameters;
  /** xyz per particle [m]. */
  readonly positions: Float32Array;
  /** xyz per particle [m/s]; zero when omitted. */
  readonly velocities?: Float32Array;
  readonly sort?: SortMethod;
  /** How the bitonic path finds each voxel's first slot (default 'slot-step'; src/sim/passes/grid-index.ts). */
  readonly index?: IndexMethod;
  /** Compile the user's push into the step (setInteraction then moves it). */
  readonly interaction?: boolean;
  /** Voxels per smoothing radius of the GPU grid (1, 2 or 3; default CELLS_PER_H). */
  readonly cellsPerH?: 1 | 2 | 3;
  /**
   * Leave out what the parameters do not use (default true). False compiles every term in and
   * runs it at zero strength — for measuring what the pruning saves, and for testing that leaving
   * a term out changes nothing but the cost.
   */
  readonly prune?: boolean;
  /**
   * Let the density pass hand the force pass a neighbour list (default true). False gives the list
   * no room, so every particle's force loop walks the grid as before the list existed — for
   * measuring what the list saves (npm run bench -- --no-list).
   */
  readonly neighbourList?: boolean;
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
  readonly step: StepStateReadback;
}

/** The grid's voxel offsets and geometry, with the positions in their order (Simulation.voxelOffsets). */
export interface VoxelOffsets {
  readonly cellStart: GPUBuffer;
  readonly origin: readonly [number, number, number];
  readonly cellSize: number;
  readonly dims: readonly [number, number, number];
  readonly cellCount: number;
  readonly positions?: GPUBuffer;
}

/** Positions (xyzw), densities and the step state, read back without stalling (live validation). */
export interface ParticleSnapshot {
  readonly count: number;
  readonly positions: Float32Array;
  readonly velocities: Float32Array;
  readonly density: Float32Array;
  readonly step: StepStateReadback;
}

export interface GridReadback {
  readonly sortedKeys: Uint32Array;
  readonly sortedSource: Uint32Array;
  readonly cellStart: Uint32Array;
}

type StageSet = { passes: SimStage[]; destroy(): void };

/** A pass whose shader variant follows the features (terms compiled in or out). */
type FeaturedStage = SimStage & { setFeatures(f: StepFeatures): Promise<void> };

function isFeatured(stage: SimStage): stage is FeaturedStage {
  return typeof (stage as Partial<FeaturedStage>).setFeatures === 'function';
}

/** A wall table of zeros, with a valid range (ghost walls compiled in at zero strength). */
function zeroWallTable(): ArrayBuffer {
  const table = new Float32Array(WALL_TABLE.size / 4);
  table[0] = 0;
  table[1] = 1;
  return table.buffer;
}


/**
 * The SPH simulation on the GPU: owns the particle buffers and the passes of one step, and encodes
 * steps into a command encoder. DOM-free: it needs only a GPUDevice, so the same code runs in a
 * page, under Node (Dawn) and in tests.
 *
 * One step (all compute passes, no CPU work or readback): the shared front half
 *   counting path: grid-insert → prefix-sum → counting-scatter → reorder → density
 *   bitonic path:  bitonic-sort (keys + stages) → grid-index → reorder → density
 * then the solver's passes
 *   WCSPH: forces (pressure, viscosity, gravity, integration, walls)
 *   DFSPH: dfsph factor → divergence solve → non-pressure forces (v*) → density solve → dfsph integrate
 *   PBF:   (pbf predict before the front half, which then runs on the predicted positions)
 *          → pbf constraint (λ, Δp) × iterations → pbf velocity (XSPH) → pbf vorticity (when ε > 0)
 * then timestep (the clock, and with adaptive stepping the next dt from GPU max-reductions).
 */
export class Simulation {
  readonly buffers: BufferRegistry;
  private readonly paramsBuffer: GPUBuffer;
  private readonly pairTermsBuffer: GPUBuffer;
  private readonly stepState: GPUBuffer;
  private wallsBuffer?: GPUBuffer;
  /** DFSPH's buffers, while the solver is DFSPH. */
  private dfsph?: DfsphBuffers;
  /** PBF's buffers, while the solver is PBF. */
  private pbf?: PbfBuffers;
  /** DFSPH's encoded iterations per solve, following what the GPU reports. */
  private budget: DfsphBudget;
  private interaction: Interaction = NO_INTERACTION;
  private interactionCompiled: boolean;
  private readonly prune: boolean;
  private readonly cellsPerH: 1 | 2 | 3;
  private readonly neighbourList: boolean;
  private gpuGrid: GridSpec;
  private timestep?: TimestepPass;
  private statsPass?: StatsPass;
  /** The inspector's pass, while a particle is inspected. */
  private inspector?: InspectPass;
  private inspectedId: number | null = null;
  /** GPU copies of the state (for the stability guard to restore), by slot. */
  private checkpoints = new Map<number, GPUBuffer[]>();
  private snapshotStaging?: GPUBuffer;
  /** The wall table was created or dropped: the passes' bind groups must follow. */
  private rebindWalls = false;
  private snapshotBusy = false;
  /** The passes of each sort method built so far, for the current solver. */
  private readonly stageSets = new Map<SortMethod, StageSet>();
  private particles: ParticleBuffers;
  private grid: GridBuffers;
  private params: SphParameters;
  private constants: DerivedConstants;
  private sort: SortMethod;
  private index: IndexMethod;
  /** The bitonic path's index pass, once built. */
  private gridIndex?: GridIndexPass;
  private stepCount = 0;
  /** The next pass encodeNextPass runs (0: none of the step yet). */
  private passCursor = 0;

  private constructor(
    private readonly device: GPUDevice,
    setup: SimulationSetup,
  ) {
    this.buffers = new BufferRegistry(device);
    this.params = setup.params;
    this.constants = deriveConstants(setup.params);
    this.sort = setup.sort ?? 'counting';
    this.index = setup.index ?? 'slot-step';
    this.interactionCompiled = setup.interaction ?? false;
    this.prune = setup.prune ?? true;
    this.cellsPerH = setup.cellsPerH ?? CELLS_PER_H;
    this.neighbourList = setup.neighbourList ?? true;
    this.gpuGrid = gridForDomain(setup.params.domain, setup.params.smoothingRadius / this.cellsPerH);
    this.budget = new DfsphBudget(dfsphSettings(setup.params).maxIterations);
    const count = setup.positions.length / 3;
    checkCapacity(device.limits, count, this.gpuGrid.cellCount, this.listStride(setup.params));
    this.paramsBuffer = this.buffers.create({ label: 'sim params', size: SIM_PARAMS.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.pairTermsBuffer = this.buffers.create({ label: 'pair-term params', size: PAIR_TERM_PARAMS.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.stepState = this.buffers.create({ label: 'step state', size: STEP_STATE.size, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST | GPUBufferUsage.COPY_SRC });

    this.particles = new ParticleBuffers(this.buffers, count, this.listStride(setup.params));
    this.grid = new GridBuffers(this.buffers, this.gpuGrid.cellCount);
    this.followSolver();
    this.uploadParticles(setup.positions, setup.velocities);
    this.writeParams();
  }

  static async create(device: GPUDevice, setup: SimulationSetup): Promise<Simulation> {
    const sim = new Simulation(device, setup);
    sim.timestep = await TimestepPass.create(device, sim.buffers, sim.features);
    sim.timestep.bind(sim.resources);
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

  /** The GPU's voxel grid (voxels of h / cellsPerH; the reference's, derived.grid, has voxels of h). */
  get gridSpec(): GridSpec {
    return this.gpuGrid;
  }

  get sortMethod(): SortMethod {
    return this.sort;
  }

  /** Steps encoded since creation or the last setParticles. */
  get steps(): number {
    return this.stepCount;
  }

  /**
   * The buffers the renderer reads (never writes; src/render/types.ts): current positions,
   * velocities, density, the last step's neighbour lists in the same sorted order, the inspection
   * while a particle is inspected, and an incompressible solver's pressure.
   */
  get state(): ParticleSource {
    // Between the reorder and the solver's last pass, the step's state is the sorted copy: the
    // passes in between read and write it in the sorted order, and `current` is still the last step's.
    const labels = this.midStepLabels;
    const reordered = labels !== null && this.passCursor > labels.indexOf('reorder') && this.passCursor < labels.length - 1;
    const state = reordered ? this.particles.sorted : this.particles.current;
    return {
      positions: state.positions,
      velocities: state.velocities,
      density: this.particles.density,
      neighbourList: this.particles.neighbourList,
      neighbourStride: this.particles.neighbourStride,
      count: this.particles.count,
      solverPressure: this.dfsph ? { buffer: this.dfsph.warmStart, layout: 'stiffness' } : this.pbf ? { buffer: this.pbf.multipliers, layout: 'pressure' } : undefined,
      // Mid-step the inspection (of the last step, in its order) does not match the buffers.
      inspection: this.inspector && this.passCursor === 0 ? { buffer: this.inspector.buffer, neighbours: this.inspector.neighbours, capacity: this.inspector.capacity } : undefined,
    };
  }

  /** Names of the passes a frame's last step encodes, in order (the others: without the inspector's). */
  get passLabels(): string[] {
    const labels = this.passes.map((p) => p.label);
    if (this.inspector) labels.splice(labels.length - 1, 0, this.inspector.label);
    return labels;
  }

  /** The terms and passes the step is built with. */
  get features(): StepFeatures {
    const derived = stepFeatures(this.params, this.interactionCompiled);
    if (this.prune) return derived;
    return everyFeature(derived);
  }

  /**
   * Encodes one step. With a recording profiler, each pass is timed under its label. `last` marks
   * a frame's last step: the inspector, if a particle is inspected, reads it before the clock moves.
   */
  encodeStep(encoder: GPUCommandEncoder, profiler?: GpuProfiler, last = false): void {
    const passes = this.passes;
    // A step begun pass by pass is finished: its remaining passes are this step.
    for (const pass of passes.slice(this.passCursor, -1)) pass.encode(encoder, profiler);
    this.passCursor = 0;
    if (last) this.inspector?.encode(encoder);
    passes[passes.length - 1].encode(encoder, profiler);
    this.stepCount++;
  }

  /**
   * Encodes the next pass of the step (the slides' pipeline, one stage at a time); after the last
   * one, the timestep pass, the step is complete and counted. Returns the pass's label. Running
   * every pass of a step this way gives exactly the state one encodeStep gives.
   */
  encodeNextPass(encoder: GPUCommandEncoder, profiler?: GpuProfiler): string {
    const passes = this.passes;
    const pass = passes[this.passCursor];
    pass.encode(encoder, profiler);
    this.passCursor = (this.passCursor + 1) % passes.length;
    if (this.passCursor === 0) this.stepCount++;
    return pass.label;
  }

  /**
   * The step's pass labels while a step is begun pass by pass, else null: outside one nothing
   * depends on them (and the frame loop may ask while a rebuild has no passes yet).
   */
  private get midStepLabels(): string[] | null {
    return this.passCursor === 0 ? null : this.passes.map((p) => p.label);
  }

  /** Runs the rest of a step begun pass by pass (before anything that rebuilds the passes). */
  private finishStep(): void {
    if (this.passCursor === 0) return;
    const encoder = this.device.createCommandEncoder({ label: 'finish the step' });
    while (this.passCursor !== 0) this.encodeNextPass(encoder);
    this.device.queue.submit([encoder.finish()]);
  }

  /** The passes of the step begun pass by pass that have run (0: at a step's boundary). */
  get passesDone(): number {
    return this.passCursor;
  }

  /**
   * Whether a step can be encoded now: false while a change of solver or sort is building the new
   * passes (setParameters and setSortMethod await their pipelines), when there are none to run.
   */
  get stepsReady(): boolean {
    return this.stageSets.has(this.sort) && this.timestep !== undefined;
  }

  private get passes(): SimStage[] {
    const set = this.stageSets.get(this.sort);
    if (!set || !this.timestep) throw new Error(`the ${this.sort} sort's passes are not built: await setSortMethod() first`);
    return [...set.passes, this.timestep];
  }

  /** Encodes and submits `count` steps. */
  step(count = 1, profiler?: GpuProfiler): void {
    const encoder = this.device.createCommandEncoder({ label: 'sph steps' });
    for (let s = 0; s < count; s++) this.encodeStep(encoder, profiler, s === count - 1);
    profiler?.resolve(encoder);
    this.device.queue.submit([encoder.finish()]);
  }

  /**
   * New parameters. Constants are re-derived; the grid buffers are rebuilt (and the old ones
   * destroyed) only when the voxel count changes, a force-pass variant is compiled only when a term
   * is switched on or off (e.g. viscosity 0 ↔ > 0), everything else is one uniform write.
   */
  async setParameters(params: SphParameters): Promise<void> {
    this.finishStep();
    const constants = deriveConstants(params);
    const grid = gridForDomain(params.domain, params.smoothingRadius / this.cellsPerH);
    checkCapacity(this.device.limits, this.particles.count, grid.cellCount, this.listStride(params));
    const solverChanged = solverOf(params) !== solverOf(this.params);
    if (dfsphSettings(params).maxIterations !== dfsphSettings(this.params).maxIterations) this.budget.setMaximum(dfsphSettings(params).maxIterations);
    this.params = params;
    this.constants = constants;
    this.gpuGrid = grid;
    let rebind = this.particles.setNeighbourStride(this.listStride(params));
    if (solverChanged) {
      // Another solver's passes and buffers: drop this one's, build the other's.
      this.followSolver();
      for (const set of this.stageSets.values()) set.destroy();
      this.stageSets.clear();
      rebind = true;
    }
    if (grid.cellCount !== this.grid.cellCount) {
      this.grid.destroy();
      this.grid = new GridBuffers(this.buffers, grid.cellCount);
      rebind = true;
    }
    if (rebind) this.rebind();
    this.writeParams();
    this.writeTimeStep();
    await this.stagesFor(this.sort);
    await this.prepareFeatures();
    // A new list capacity: the inspector's neighbour buffer follows it.
    if (this.inspectedId !== null && this.inspector?.capacity !== neighbourCapacity(this.particles.neighbourStride)) await this.setInspected(this.inspectedId);
  }

  /** Compiles the user's push into the step (or out of it). */
  async setInteractionEnabled(enabled: boolean): Promise<void> {
    this.interactionCompiled = enabled;
    if (!enabled) this.interaction = NO_INTERACTION;
    this.writeParams();
    await this.prepareFeatures();
  }

  /** Where and how the user pushes (takes effect from the next step; ignored unless enabled). */
  setInteraction(interaction: Interaction | null): void {
    this.interaction = interaction ?? NO_INTERACTION;
    this.writeParams();
  }

  async setSortMethod(sort: SortMethod): Promise<void> {
    this.finishStep();
    await this.stagesFor(sort);
    this.sort = sort;
  }

  /** How the bitonic path indexes the voxels from the next step on (the counting path has no index pass). */
  async setIndexMethod(index: IndexMethod): Promise<void> {
    await this.gridIndex?.setMethod(index);
    this.index = index;
  }

  /** Replaces all particles. Buffers are rebuilt (old ones destroyed) when the count changes. */
  setParticles(positions: Float32Array, velocities?: Float32Array): void {
    const count = positions.length / 3;
    this.dropCheckpoints();
    if (count !== this.particles.count && !this.snapshotBusy) {
      this.buffers.destroy(this.snapshotStaging);
      this.snapshotStaging = undefined;
    }
    if (count !== this.particles.count) {
      checkCapacity(this.device.limits, count, this.gpuGrid.cellCount, this.listStride(this.params));
      this.particles.destroy();
      this.particles = new ParticleBuffers(this.buffers, count, this.listStride(this.params));
      this.followSolver(true);
      this.rebind();
      this.writeParams();
    }
    this.uploadParticles(positions, velocities);
    this.stepCount = 0;
    this.passCursor = 0;
    // The inspected particle is found again after the first step (or dropped if it is gone).
    if (this.inspectedId !== null) {
      if (this.inspectedId < count) this.inspector?.select(this.inspectedId);
      else this.dropInspector();
    }
  }

  /**
   * Inspects particle `id` (its index in the initial fill, which follows it through every sort),
   * or stops inspecting (null): the inspect pass exists only in between. Its values come from
   * the last step of each frame (encodeStep's `last`), or from encodeInspection after a pick.
   */
  async setInspected(id: number | null): Promise<void> {
    if (id === null) {
      this.dropInspector();
      return;
    }
    const count = this.particles.count;
    if (!Number.isInteger(id) || id < 0 || id >= count)
      throw new RangeError(`there is no particle ${id} to inspect: the ids run from 0 to ${(count - 1).toLocaleString('en')}`);
    const capacity = neighbourCapacity(this.particles.neighbourStride);
    if (this.inspector?.capacity !== capacity) {
      const pass = await InspectPass.create(this.device, this.buffers, this.features, capacity, this.cellsPerH);
      this.inspector?.destroy();
      this.inspector = pass;
      pass.bind(this.resources);
    }
    this.inspector.select(id);
    this.inspectedId = id;
  }

  /**
   * The grid's voxel offsets (cellCount + 1 u32, each voxel's first sorted slot) and where its
   * voxels lie, for the occupied-voxel and density-slice views, with the positions in the offsets'
   * order (undefined where none are: in a step begun pass by pass, between its offsets and the
   * reorder); all undefined in such a step until its offsets are complete (before them the buffer
   * holds the counts, or the last step's offsets).
   */
  get voxelOffsets(): VoxelOffsets | undefined {
    const labels = this.midStepLabels;
    const cursor = this.passCursor;
    if (labels && cursor < Math.max(labels.indexOf('prefix-sum'), labels.indexOf('grid-index')) + 1) return undefined;
    const g = this.gpuGrid;
    const positions = !labels ? this.particles.current.positions : cursor > labels.indexOf('reorder') ? this.state.positions : undefined;
    return { cellStart: this.grid.cellStart, origin: g.origin, cellSize: g.cellSize, dims: g.dims, cellCount: g.cellCount, positions };
  }

  /** The particle inspected now, or null. */
  get inspected(): number | null {
    return this.inspectedId;
  }

  /**
   * Encodes the inspect pass on its own (after a pick while no step runs): the last step's values,
   * from what that step read. Nothing before the first step (the sorted buffers hold no step yet).
   */
  encodeInspection(encoder: GPUCommandEncoder): void {
    if (this.stepCount > 0) this.inspector?.encode(encoder);
  }

  /** The inspection's readback (see InspectPass.encodeReadback); null when nothing is inspected or one is pending. */
  encodeInspectionReadback(encoder: GPUCommandEncoder): (() => Promise<Inspection | null>) | null {
    return this.inspector?.encodeReadback(encoder) ?? null;
  }

  private dropInspector(): void {
    this.inspector?.destroy();
    this.inspector = undefined;
    this.inspectedId = null;
  }

  /** Builds the statistics reduction (only simulations whose stats are shown need it). */
  async enableStats(): Promise<void> {
    if (this.statsPass) return;
    this.statsPass = await StatsPass.create(this.device, this.buffers);
    this.statsPass.bind(this.resources);
  }

  /** Encodes the statistics of the current state; false while the last readback is pending or stats are off. */
  encodeStats(encoder: GPUCommandEncoder, profiler?: GpuProfiler): boolean {
    return this.statsPass?.encode(encoder, profiler) ?? false;
  }

  /**
   * Encodes a copy of positions, density and the step state into a staging buffer, for a readback
   * that does not stall the frame: call after the steps, submit, then await the returned
   * function. Null while the previous snapshot is still being read.
   */
  encodeSnapshot(encoder: GPUCommandEncoder): (() => Promise<ParticleSnapshot>) | null {
    if (this.snapshotBusy) return null;
    const p = this.particles;
    const sources = [p.current.positions, p.current.velocities, p.density, this.stepState];
    const total = sources.reduce((s, b) => s + b.size, 0);
    if (!this.snapshotStaging || this.snapshotStaging.size !== total) {
      this.buffers.destroy(this.snapshotStaging);
      this.snapshotStaging = this.buffers.create({ label: 'snapshot', size: total, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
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
        await staging.mapAsync(GPUMapMode.READ);
        const bytes = staging.getMappedRange().slice(0);
        staging.unmap();
        return {
          count,
          positions: new Float32Array(bytes, 0, 4 * count),
          velocities: new Float32Array(bytes, 16 * count, 4 * count),
          density: new Float32Array(bytes, 32 * count, count),
          step: this.observe(decodeStepState(bytes.slice(36 * count))),
        };
      } finally {
        this.snapshotBusy = false;
      }
    };
  }

  /** Encodes a GPU copy of the whole state (particles and step state) into checkpoint `slot`. */
  encodeCheckpoint(encoder: GPUCommandEncoder, slot: number): void {
    const sources = this.checkpointSources();
    let copies = this.checkpoints.get(slot);
    if (!copies) {
      copies = sources.map((b, i) => this.buffers.create({ label: `checkpoint ${slot}.${i}`, size: b.size, usage: GPUBufferUsage.COPY_SRC | GPUBufferUsage.COPY_DST }));
      this.checkpoints.set(slot, copies);
    }
    sources.forEach((b, i) => encoder.copyBufferToBuffer(b, 0, copies![i], 0, b.size));
  }

  /** Puts the state of checkpoint `slot` back (false when there is none). */
  restoreCheckpoint(slot: number): boolean {
    const copies = this.checkpoints.get(slot);
    if (!copies) return false;
    const encoder = this.device.createCommandEncoder({ label: 'restore checkpoint' });
    this.checkpointSources().forEach((b, i) => encoder.copyBufferToBuffer(copies[i], 0, b, 0, b.size));
    this.device.queue.submit([encoder.finish()]);
    this.writeTimeStep();
    return true;
  }

  private checkpointSources(): GPUBuffer[] {
    const p = this.particles;
    return [p.current.positions, p.current.velocities, p.current.ids, p.density, this.stepState];
  }

  private dropCheckpoints(): void {
    for (const copies of this.checkpoints.values()) for (const b of copies) this.buffers.destroy(b);
    this.checkpoints.clear();
  }

  /** After submit: the statistics encoded in this frame, or null. */
  async collectStats(): Promise<FluidStats | null> {
    const stats = this.statsPass ? await this.statsPass.collect() : null;
    if (stats) this.observe(stats.step);
    return stats;
  }

  /** Names every buffer the simulation holds and its size (for memory accounting). */
  get liveBuffers(): { count: number; bytes: number } {
    return { count: this.buffers.liveCount, bytes: this.buffers.liveBytes };
  }

  async readState(): Promise<ParticleReadback> {
    const p = this.particles;
    const [positions, velocities, ids, density, step] = await this.readBuffers([
      p.current.positions,
      p.current.velocities,
      p.current.ids,
      p.density,
      this.stepState,
    ]);
    return {
      count: p.count,
      positions: new Float32Array(positions),
      velocities: new Float32Array(velocities),
      ids: new Uint32Array(ids),
      density: new Float32Array(density),
      step: this.observe(decodeStepState(step)),
    };
  }

  /** DFSPH's factor α' of each particle in the last step, in `current`'s order (tests and analysis). */
  /**
   * DFSPH's pressure per particle [Pa], in readState()'s order: what the last density solve held,
   * p_i = ρ_i² S_i/dt (its correction Δv_i = −Σ_j m (S_i + S_j) ∇W_ij is that of the pressure
   * acceleration −Σ_j m (p_i/ρ_i² + p_j/ρ_j²) ∇W_ij over one step; the warm-start buffer keeps S/dt).
   */
  async readDfsphPressure(): Promise<Float32Array> {
    if (!this.dfsph) throw new Error('readDfsphPressure: the solver is not DFSPH');
    const [density, warmStart] = await this.readBuffers([this.particles.density, this.dfsph.warmStart]);
    const rho = new Float32Array(density);
    const stiffness = new Float32Array(warmStart);
    return rho.map((r, i) => r * r * stiffness[2 * i + 1]).slice(0, this.particles.count);
  }

  /**
   * PBF's last step per particle, in readState()'s order: the last iteration's multiplier λ_i and
   * the density ρ_i it was computed from, and the step's pressure p_i = −ρ0 Σ_k λ_i/dt² [Pa]
   * (src/reference/pbf.ts).
   */
  async readPbfMultipliers(): Promise<{ lambda: Float32Array; density: Float32Array; pressure: Float32Array }> {
    if (!this.pbf) throw new Error('readPbfMultipliers: the solver is not PBF');
    const [bytes] = await this.readBuffers([this.pbf.multipliers]);
    const values = new Float32Array(bytes);
    const component = (c: number) => new Float32Array(this.particles.count).map((_, i) => values[4 * i + c]);
    return { lambda: component(0), density: component(1), pressure: component(3) };
  }

  async readDfsphFactors(): Promise<Float32Array> {
    if (!this.dfsph) throw new Error('readDfsphFactors: the solver is not DFSPH');
    const [factors] = await this.readBuffers([this.dfsph.factors]);
    return new Float32Array(factors).filter((_, k) => k % 4 === 3);
  }

  /** Just the GPU-side step state (dt, time, counters). */
  async readStepState(): Promise<StepStateReadback> {
    const [bytes] = await this.readBuffers([this.stepState]);
    return this.observe(decodeStepState(bytes));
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
    this.dropInspector();
    this.timestep?.destroy();
    for (const set of this.stageSets.values()) set.destroy();
    this.stageSets.clear();
    this.buffers.destroyAll();
  }

  private get resources(): SimResources {
    return { params: this.paramsBuffer, pairTerms: this.pairTermsBuffer, stepState: this.stepState, walls: this.wallsBuffer, particles: this.particles, grid: this.grid, dfsph: this.dfsph, pbf: this.pbf };
  }

  /** Selects (compiling on first use) the variants of every pass for the current features. */
  private async prepareFeatures(): Promise<void> {
    if (this.rebindWalls) {
      this.rebindWalls = false;
      this.rebind();
    }
    const f = this.features;
    const passes = [...this.stageSets.values()].flatMap((set) => set.passes);
    this.applyBudget();
    await Promise.all([...passes.filter(isFeatured).map((p) => p.setFeatures(f)), this.timestep?.setFeatures(f), this.inspector?.setFeatures(f)]);
  }

  private async stagesFor(sort: SortMethod): Promise<StageSet> {
    const existing = this.stageSets.get(sort);
    if (existing) return existing;
    const d = this.device;
    const [reorder, density, solver] = await Promise.all([ReorderPass.create(d), DensityPass.create(d, this.features, this.cellsPerH), this.solverStages()]);
    let set: StageSet;
    if (sort === 'counting') {
      const [insert, scan, scatter] = await Promise.all([GridInsertPass.create(d), PrefixSumPass.create(d, this.buffers), CountingScatterPass.create(d)]);
      set = { passes: [...solver.before, insert, scan, scatter, reorder, density, ...solver.after], destroy: () => scan.destroy() };
    } else {
      const [bitonic, index] = await Promise.all([BitonicSortPass.create(d, this.buffers), GridIndexPass.create(d, this.index)]);
      this.gridIndex = index;
      set = { passes: [...solver.before, bitonic, index, reorder, density, ...solver.after], destroy: () => bitonic.destroy() };
    }
    for (const pass of set.passes) pass.bind(this.resources);
    this.stageSets.set(sort, set);
    this.applyBudget();
    return set;
  }

  /** The pressure solver's passes: before the shared front half (PBF's prediction) and after its density pass. */
  private async solverStages(): Promise<{ before: SimStage[]; after: SimStage[] }> {
    const d = this.device;
    const f = this.features;
    switch (f.solver) {
      case 'wcsph':
        return { before: [], after: [await ForcesPass.create(d, f, this.cellsPerH)] };
      case 'dfsph':
        return {
          before: [],
          after: await Promise.all([
            DfsphFactorPass.create(d, f, this.cellsPerH),
            DfsphSolvePass.create(d, 'divergence', f, this.cellsPerH),
            ForcesPass.create(d, f, this.cellsPerH),
            DfsphSolvePass.create(d, 'density', f, this.cellsPerH),
            DfsphIntegratePass.create(d, f),
          ]),
        };
      case 'pbf': {
        const [predict, solve, velocity, vorticity] = await Promise.all([
          PbfPredictPass.create(d, f),
          PbfSolvePass.create(d, f, this.cellsPerH),
          PbfVelocityPass.create(d, f, this.cellsPerH),
          PbfVorticityPass.create(d, f, this.cellsPerH),
        ]);
        return { before: [predict], after: [solve, velocity, vorticity] };
      }
    }
  }

  /**
   * DFSPH's buffers exist exactly while the solver is DFSPH (remade, warm start zeroed, when
   * `resize` says the particle count changed); the caller rebinds.
   */
  private followSolver(resize = false): void {
    const solver = solverOf(this.params);
    if (this.dfsph && (solver !== 'dfsph' || resize)) {
      this.dfsph.destroy();
      this.dfsph = undefined;
    }
    if (solver === 'dfsph' && !this.dfsph) this.dfsph = new DfsphBuffers(this.buffers, this.particles.count);
    if (this.pbf && (solver !== 'pbf' || resize)) {
      this.pbf.destroy();
      this.pbf = undefined;
    }
    if (solver === 'pbf' && !this.pbf) this.pbf = new PbfBuffers(this.buffers, this.particles.count);
  }

  /** The encoded iterations, into the solve passes (and the uniforms DFSPH's checks read). */
  private applyBudget(): void {
    const [divergence, density] = this.budget.limits;
    const pbf = pbfSettings(this.params).iterations;
    for (const set of this.stageSets.values())
      for (const pass of set.passes) {
        if (pass instanceof DfsphSolvePass) pass.iterations = pass.solve === 'density' ? density : divergence;
        if (pass instanceof PbfSolvePass || pass instanceof PbfVelocityPass) pass.iterations = pbf;
      }
    this.writeParams();
  }

  /** Every readback of the step state lets the DFSPH budget follow the solves (no readback of its own). */
  private observe(step: StepStateReadback): StepStateReadback {
    if (this.dfsph && this.budget.observe(step)) this.applyBudget();
    return step;
  }

  private rebind(): void {
    const r = this.resources;
    for (const set of this.stageSets.values()) for (const pass of set.passes) pass.bind(r);
    this.timestep?.bind(r);
    this.statsPass?.bind(r);
    this.inspector?.bind(r);
  }

  /** u32s per particle of the neighbour list: a count, the slots, one spare; no slots without the list. */
  private listStride(params: SphParameters): number {
    return this.neighbourList ? neighbourStride(params) : 2;
  }

  private writeParams(): void {
    this.device.queue.writeBuffer(this.paramsBuffer, 0, packSimParams(this.params, this.constants, this.gpuGrid, this.particles.count, this.interaction, this.particles.neighbourStride));
    this.device.queue.writeBuffer(this.pairTermsBuffer, 0, packPairTermParams(this.params, this.constants));
    if (this.dfsph) {
      const limits = this.device.limits;
      this.device.queue.writeBuffer(this.dfsph.params, 0, packDfsphParams(this.params, this.particles.count, WORKGROUP_SIZE, limits.maxComputeWorkgroupsPerDimension, this.budget.limits));
    }
    if (this.pbf) this.device.queue.writeBuffer(this.pbf.params, 0, packPbfParams(this.params, this.constants));
    // The wall table exists only while ghost walls are compiled in (a reflecting-walls scene has
    // none); unpruned reflecting walls get an all-zero table (ghost walls of zero strength).
    if (this.features.ghostWalls) {
      if (!this.wallsBuffer) {
        this.wallsBuffer = this.buffers.create({ label: 'wall table', size: WALL_TABLE.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
        this.rebindWalls = true;
      }
      this.device.queue.writeBuffer(this.wallsBuffer, 0, this.constants.walls ? packWallTable(this.constants.walls) : zeroWallTable());
    } else if (this.wallsBuffer) {
      this.buffers.destroy(this.wallsBuffer);
      this.wallsBuffer = undefined;
      this.rebindWalls = true;
    }
  }

  /**
   * The dt field of the GPU step state: the fixed dt, or with adaptive stepping a safe first dt
   * (nothing moves yet: sound, viscosity and gravity limits) from which the GPU takes over.
   */
  private writeTimeStep(): void {
    const dt = this.params.timeStepping === 'fixed' ? this.params.timeStep : initialTimeStep(this.params);
    this.device.queue.writeBuffer(this.stepState, STEP_STATE.field('dt').offset, new Float32Array([dt]));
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
    // Before the first step no density has been summed: ρ0 reads as "no deviation" (the density
    // colour, the spray's isolation test), where zeros would read as every particle alone.
    q.writeBuffer(this.particles.density, 0, new Float32Array(n).fill(this.params.restDensity));
    if (this.dfsph) q.writeBuffer(this.dfsph.warmStart, 0, new Float32Array(2 * n));
    q.writeBuffer(this.stepState, 0, new ArrayBuffer(STEP_STATE.size));
    // The step state's solve counters start again from zero: so does what the budget learnt.
    this.budget.reset();
    if (this.dfsph) this.applyBudget();
    this.writeTimeStep();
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
