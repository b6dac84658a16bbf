/** A solver's per-particle pressure buffer and how it holds the pressure (ParticleSource.solverPressure). */
export interface SolverPressure {
  readonly buffer: GPUBuffer;
  readonly layout: 'stiffness' | 'pressure';
}

/** What the renderer reads from the simulation (and never writes). */
export interface ParticleSource {
  /** vec4f per particle, xyz [m]. */
  readonly positions: GPUBuffer;
  /** vec4f per particle, xyz [m/s]. */
  readonly velocities: GPUBuffer;
  /** f32 per particle [kg/m³]. */
  readonly density: GPUBuffer;
  /** The last step's neighbour lists in the same order: `neighbourStride` u32 per particle, the count first. */
  readonly neighbourList: GPUBuffer;
  readonly neighbourStride: number;
  readonly count: number;
  /** While a particle is inspected: the inspection (shaders/inspection.wgsl), its neighbours' (slot, id), how many it holds. */
  readonly inspection?: { readonly buffer: GPUBuffer; readonly neighbours: GPUBuffer; readonly capacity: number };
  /**
   * The pressure an incompressible solver held, per particle in the same order: 'stiffness' is
   * DFSPH's, vec2f (divergence, density) S/dt, p = ρ² · y; 'pressure' is PBF's, vec4f with p [Pa] in w.
   */
  readonly solverPressure?: SolverPressure;
}
