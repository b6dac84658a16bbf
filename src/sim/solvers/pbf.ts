import { pbfSettings, type DerivedConstants, type SphParameters } from '../../physics/parameters.ts';
import type { SolverPressure } from '../../render/types.ts';
import type { StepFeatures } from '../features.ts';
import { PbfPredictPass } from '../passes/pbf-predict.ts';
import { PbfSolvePass } from '../passes/pbf-solve.ts';
import { PbfVelocityPass } from '../passes/pbf-velocity.ts';
import { PbfVorticityPass } from '../passes/pbf-vorticity.ts';
import { packPbfParams } from '../uniforms.ts';
import type { GpuSolver, GpuSolverPlugin, SolverContext, SolverStages } from './gpu-solver.ts';
import { PbfBuffers } from './pbf-buffers.ts';

/**
 * Position-based fluids (Macklin & Müller 2013): the prediction runs before the shared front half
 * (whose grid and neighbour list are then the predicted positions'), then
 *   constraint (λ, Δp) × iterations → velocity update (XSPH) → vorticity confinement (when ε > 0).
 * Its buffers (src/sim/solvers/pbf-buffers.ts), its fixed iteration count (PbfSettings.iterations)
 * and its uniforms (PbfParams). Its float64 twin is src/reference/pbf.ts (pbfStep).
 */
class PbfGpuSolver implements GpuSolver {
  readonly id = 'pbf';
  private state: PbfBuffers;
  private readonly iterated: (PbfSolvePass | PbfVelocityPass)[] = [];
  private iterations: number;

  constructor(
    private readonly context: SolverContext,
    count: number,
    params: SphParameters,
  ) {
    this.state = new PbfBuffers(context.buffers, count);
    this.iterations = pbfSettings(params).iterations;
  }

  get buffers(): PbfBuffers {
    return this.state;
  }

  bodyPressure(): GPUBuffer {
    return this.state.multipliers;
  }

  /** The step's pressure p = −ρ0 Σλ/dt² in the multipliers' w (the pressure colour). */
  get pressure(): SolverPressure {
    return { buffer: this.state.multipliers, layout: 'pressure' };
  }

  async createStages(f: StepFeatures): Promise<SolverStages> {
    const { device: d, cellsPerH } = this.context;
    const [predict, solve, velocity, vorticity] = await Promise.all([
      PbfPredictPass.create(d, f),
      PbfSolvePass.create(d, f, cellsPerH),
      PbfVelocityPass.create(d, f, cellsPerH),
      PbfVorticityPass.create(d, f, cellsPerH),
    ]);
    this.iterated.push(solve, velocity);
    this.applyIterations();
    return { before: [predict], after: [solve, velocity, vorticity] };
  }

  write(params: SphParameters, constants: DerivedConstants): void {
    this.iterations = pbfSettings(params).iterations;
    this.applyIterations();
    this.context.device.queue.writeBuffer(this.state.params, 0, packPbfParams(params, constants));
  }

  observe(): void {}

  restart(count: number): void {
    if (count === this.state.count) return;
    this.state.destroy();
    this.state = new PbfBuffers(this.context.buffers, count);
  }

  destroy(): void {
    this.state.destroy();
    this.iterated.length = 0;
  }

  private applyIterations(): void {
    for (const pass of this.iterated) pass.iterations = this.iterations;
  }
}

export const PBF_SOLVER: GpuSolverPlugin = {
  id: 'pbf',
  create: (context, count, params) => new PbfGpuSolver(context, count, params),
};
