import type { ParticleBuffers, GridBuffers } from './resources.ts';
import type { IndexMethod, SortMethod } from './step-passes.ts';
import type { SphParameters } from '../physics/parameters.ts';
import type { GridSource } from '../render/types.ts';
import type { BodyResources } from './boundaries/bodies.ts';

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

/**
 * How far Simulation.create has got: writing the particles, in slices that pause into the event
 * loop (src/physics/sliced.ts; the fraction written, heard only when it takes more than one slice),
 * then compiling the passes.
 */
export type CreateProgress = { readonly stage: 'uploading'; readonly fraction: number } | { readonly stage: 'compiling' };

/** The grid's voxel offsets and geometry, with the positions in their order (Simulation.voxelOffsets). */
export interface VoxelOffsets extends GridSource {
  readonly positions?: GPUBuffer;
}

/** The simulation's GPU state, for readbacks (src/sim/probe.ts) and tools; the passes bind the same buffers. */
export interface SimulationBuffers {
  readonly device: GPUDevice;
  readonly particles: ParticleBuffers;
  readonly grid: GridBuffers;
  /** StepState (shaders/common.wgsl). */
  readonly stepState: GPUBuffer;
  /** The running solver's own buffers (src/sim/solvers), if it has any. */
  readonly solver: object | undefined;
  /** The bodies' buffers, in a scene with bodies (src/sim/boundaries/bodies.ts). */
  readonly bodies: BodyResources | undefined;
}
