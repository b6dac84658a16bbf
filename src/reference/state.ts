/** The float64 particle state the reference steps advance (every solver's twin). */
export interface ParticleState {
  readonly count: number;
  /** xyz per particle [m]. */
  readonly position: Float64Array;
  /** xyz per particle [m/s]. */
  readonly velocity: Float64Array;
  /** Simulated time [s] (moves the piston, if any). */
  time: number;
}

export function createState(positions: ArrayLike<number>, velocities?: ArrayLike<number>): ParticleState {
  const count = positions.length / 3;
  if (!Number.isInteger(count)) throw new RangeError('positions must hold xyz triples');
  const velocity = new Float64Array(positions.length);
  if (velocities) velocity.set(velocities);
  return { count, position: Float64Array.from(positions), velocity, time: 0 };
}
