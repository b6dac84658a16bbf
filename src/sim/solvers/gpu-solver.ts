import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import type { DerivedConstants, SphParameters } from '../../physics/parameters.ts';
import type { Solver } from '../../physics/solvers.ts';
import type { SolverPressure } from '../../render/types.ts';
import type { StepFeatures } from '../features.ts';
import type { SimStage } from '../stage.ts';
import type { StepStateReadback } from '../step-state.ts';
import type { ParticleBuffers } from '../resources.ts';

/** What a solver's GPU side is built from: the device, the simulation's buffer registry, the grid's resolution. */
export interface SolverContext {
  readonly device: GPUDevice;
  readonly buffers: BufferRegistry;
  /** Voxels per smoothing radius of the GPU grid (the neighbour loops' shape). */
  readonly cellsPerH: 1 | 2 | 3;
}

/**
 * A pressure solver's passes around the shared front half of a step (grid insert, sort, reorder,
 * density and neighbour list): `before` runs ahead of it (PBF's prediction, whose positions the
 * grid is then built from), `after` follows the density pass. The timestep pass closes every step.
 */
export interface SolverStages {
  readonly before: readonly SimStage[];
  readonly after: readonly SimStage[];
}

/**
 * One solver's GPU state for one particle count: its buffers, its passes' per-step settings (the
 * iterations each encodes) and its uniforms. The Simulation holds one at a time and knows nothing
 * of its insides: it asks for the passes, binds `buffers` as SimResources.solver, writes the
 * parameters through it, and hands it every readback of the step state.
 */
export interface GpuSolver {
  readonly id: Solver;
  /** What its passes bind besides the shared buffers (SimResources.solver); undefined for none. */
  readonly buffers: object | undefined;
  /** Builds its passes for the features (once for each sort path the simulation builds). */
  createStages(features: StepFeatures): Promise<SolverStages>;
  /** Writes its uniforms and its passes' iteration counts for these parameters. */
  write(params: SphParameters, constants: DerivedConstants): void;
  /** A readback of the step state (statistics, snapshots, state reads): its iteration budget follows it. */
  observe(step: StepStateReadback): void;
  /** New particles of `count` (its buffers are remade when the count changed): what it carried between steps starts again. */
  restart(count: number): void;
  /**
   * The buffer the bodies' forces read each fluid particle's pressure coefficient from, in sorted
   * order (shaders/body-forces.wgsl, coefficientOf: p/(2ρ) in w of the packed velocities for
   * WCSPH, the accumulated stiffness for DFSPH, the multipliers' pressure for PBF).
   */
  bodyPressure(particles: ParticleBuffers): GPUBuffer;
  /** What the pressure colour reads, where the solver holds a pressure of its own. */
  readonly pressure: SolverPressure | undefined;
  destroy(): void;
}

/** A solver's plug-in: its id, and how its GPU state is made (src/sim/solvers/index.ts lists them). */
export interface GpuSolverPlugin {
  readonly id: Solver;
  create(context: SolverContext, count: number, params: SphParameters): GpuSolver;
}
