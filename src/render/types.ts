/** What the renderer reads from the simulation (and never writes). */
export interface ParticleSource {
  /** vec4f per particle, xyz [m]. */
  readonly positions: GPUBuffer;
  /** vec4f per particle, xyz [m/s]. */
  readonly velocities: GPUBuffer;
  /** f32 per particle [kg/m³]. */
  readonly density: GPUBuffer;
  readonly count: number;
}
