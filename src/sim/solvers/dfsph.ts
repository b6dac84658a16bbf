import { dfsphSettings, type SphParameters } from '../../physics/parameters.ts';
import type { SolverPressure } from '../../render/types.ts';
import { WORKGROUP_SIZE } from '../constants.ts';
import type { StepFeatures } from '../features.ts';
import { DfsphFactorPass } from '../passes/dfsph-factor.ts';
import { DfsphIntegratePass } from '../passes/dfsph-integrate.ts';
import { DfsphSolvePass } from '../passes/dfsph-solve.ts';
import { ForcesPass } from '../passes/forces.ts';
import type { StepStateReadback } from '../step-state.ts';
import { packDfsphParams } from '../uniforms.ts';
import { DfsphBuffers } from './dfsph-buffers.ts';
import { DfsphBudget } from './dfsph-budget.ts';
import type { GpuSolver, GpuSolverPlugin, SolverContext, SolverStages } from './gpu-solver.ts';

/**
 * Divergence-free SPH (Bender & Koschier 2015/2017) after the shared front half:
 *   factor α' (and the divergence solve's warm start) → divergence solve → non-pressure forces (v*)
 *   → density solve → integrate (x += v dt, the walls).
 * Its buffers (src/sim/solvers/dfsph-buffers.ts), the iterations each solve encodes, which follow
 * what the GPU reports (src/sim/solvers/dfsph-budget.ts), and its uniforms (DfsphParams). Its
 * float64 twin is src/reference/dfsph.ts (dfsphStep).
 */
class DfsphGpuSolver implements GpuSolver {
  readonly id = 'dfsph';
  private state: DfsphBuffers;
  private readonly budget: DfsphBudget;
  private readonly solves: DfsphSolvePass[] = [];
  private params: SphParameters;

  constructor(
    private readonly context: SolverContext,
    count: number,
    params: SphParameters,
  ) {
    this.state = new DfsphBuffers(context.buffers, count);
    this.budget = new DfsphBudget(dfsphSettings(params).maxIterations);
    this.params = params;
  }

  get buffers(): DfsphBuffers {
    return this.state;
  }

  bodyPressure(): GPUBuffer {
    return this.state.accumulated;
  }

  /** DFSPH's stiffness S/dt of each particle's last density solve, p = ρ² S/dt (the pressure colour). */
  get pressure(): SolverPressure {
    return { buffer: this.state.warmStart, layout: 'stiffness' };
  }

  async createStages(f: StepFeatures): Promise<SolverStages> {
    const { device: d, cellsPerH } = this.context;
    const after = await Promise.all([
      DfsphFactorPass.create(d, f, cellsPerH),
      DfsphSolvePass.create(d, 'divergence', f, cellsPerH),
      ForcesPass.create(d, f, cellsPerH),
      DfsphSolvePass.create(d, 'density', f, cellsPerH),
      DfsphIntegratePass.create(d, f),
    ]);
    this.solves.push(...after.filter((pass): pass is DfsphSolvePass => pass instanceof DfsphSolvePass));
    this.applyBudget();
    return { before: [], after };
  }

  write(params: SphParameters): void {
    const maximum = dfsphSettings(params).maxIterations;
    if (maximum !== dfsphSettings(this.params).maxIterations) this.budget.setMaximum(maximum);
    this.params = params;
    this.applyBudget();
  }

  observe(step: StepStateReadback): void {
    if (this.budget.observe(step)) this.applyBudget();
  }

  restart(count: number): void {
    if (count !== this.state.count) {
      this.state.destroy();
      this.state = new DfsphBuffers(this.context.buffers, count);
    }
    // Cleared on the GPU: a few million zeros written from the CPU would hold the main thread.
    const encoder = this.context.device.createCommandEncoder({ label: 'dfsph restart' });
    encoder.clearBuffer(this.state.warmStart);
    this.context.device.queue.submit([encoder.finish()]);
    // The step state's solve counters start again from zero: so does what the budget learnt.
    this.budget.reset();
    this.applyBudget();
  }

  destroy(): void {
    this.state.destroy();
    this.solves.length = 0;
  }

  /** The encoded iterations, into the solve passes and the uniforms the solves' checks read. */
  private applyBudget(): void {
    const [divergence, density] = this.budget.limits;
    for (const pass of this.solves) pass.iterations = pass.solve === 'density' ? density : divergence;
    const { device } = this.context;
    const packed = packDfsphParams(this.params, this.state.count, WORKGROUP_SIZE, device.limits.maxComputeWorkgroupsPerDimension, this.budget.limits);
    device.queue.writeBuffer(this.state.params, 0, packed);
  }
}

export const DFSPH_SOLVER: GpuSolverPlugin = {
  id: 'dfsph',
  create: (context, count, params) => new DfsphGpuSolver(context, count, params),
};
