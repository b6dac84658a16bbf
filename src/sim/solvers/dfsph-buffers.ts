import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import { VEC4_BYTES } from '../constants.ts';
import { DFSPH_PARAMS } from '../uniforms.ts';
import type { SimResources } from '../stage.ts';

const STORAGE = GPUBufferUsage.STORAGE;

/** Bytes of one SolveControl (shaders/dfsph-common.wgsl): the indirect arguments and the iteration. */
export const SOLVE_CONTROL_BYTES = 16;

/**
 * What only DFSPH uses (built for DFSPH scenes only): per particle in sorted order the factor
 * (G, α'), the iteration's stiffness and the stiffness accumulated this step; per particle in the
 * previous step's order the warm start; the error pass's per-particle errors; the two solves' loop
 * control (also their indirect dispatch arguments); the uniforms.
 */
export class DfsphBuffers {
  readonly factors: GPUBuffer;
  readonly stiffness: GPUBuffer;
  readonly accumulated: GPUBuffer;
  readonly warmStart: GPUBuffer;
  readonly errors: GPUBuffer;
  /** array<SolveControl, 2>: divergence at offset 0, density at SOLVE_CONTROL_BYTES. */
  readonly control: GPUBuffer;
  readonly params: GPUBuffer;

  constructor(
    private readonly registry: BufferRegistry,
    readonly count: number,
  ) {
    this.factors = registry.create({ label: 'dfsph factors', size: count * VEC4_BYTES, usage: STORAGE | GPUBufferUsage.COPY_SRC });
    this.stiffness = registry.create({ label: 'dfsph stiffness', size: count * 4, usage: STORAGE });
    this.accumulated = registry.create({ label: 'dfsph accumulated stiffness', size: count * 8, usage: STORAGE });
    // Also a vertex buffer: the pressure colour reads the density solve's stiffness from it.
    this.warmStart = registry.create({ label: 'dfsph warm start', size: count * 8, usage: STORAGE | GPUBufferUsage.COPY_DST | GPUBufferUsage.COPY_SRC | GPUBufferUsage.VERTEX });
    this.errors = registry.create({ label: 'dfsph errors', size: count * 4, usage: STORAGE });
    this.control = registry.create({ label: 'dfsph solve control', size: 2 * SOLVE_CONTROL_BYTES, usage: STORAGE | GPUBufferUsage.INDIRECT });
    this.params = registry.create({ label: 'dfsph params', size: DFSPH_PARAMS.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
  }

  destroy(): void {
    for (const b of [this.factors, this.stiffness, this.accumulated, this.warmStart, this.errors, this.control, this.params]) this.registry.destroy(b);
  }
}

/** The DFSPH buffers of `r`, for a DFSPH pass (which the simulation binds only with them). */
export function dfsphOf(r: SimResources): DfsphBuffers {
  if (!(r.solver instanceof DfsphBuffers)) throw new Error('a DFSPH pass was bound without the DFSPH buffers');
  return r.solver;
}
