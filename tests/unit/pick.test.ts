import { describe, expect, it } from 'vitest';
import { vec3 } from 'gl-matrix';
import { pickParticle } from '../../src/app/pick.ts';

/** Particles xyzw at the given centres, with ids 100, 101, … (the order of a sorted buffer is not the ids'). */
function particles(centres: number[][]): { positions: Float32Array; ids: Uint32Array } {
  return { positions: Float32Array.from(centres.flatMap((c) => [...c, 0])), ids: Uint32Array.from(centres.map((_, k) => 100 + k)) };
}

describe('picking a particle under the pointer', () => {
  const ray = { origin: vec3.fromValues(0, 0, 0), direction: vec3.fromValues(0, 0, -1) };

  it('picks the sphere the ray enters first, not the one nearest the ray', () => {
    // 102 lies on the ray but behind; 101 is in front, off the ray by 0.8 radii.
    const { positions, ids } = particles([[5, 5, -1], [0.8, 0, -2], [0, 0, -3]]);
    expect(pickParticle(ray, positions, ids, 1)).toBe(101);
  });

  it('beside every sphere, picks the nearest within the slack, else nothing', () => {
    const { positions, ids } = particles([[2.5, 0, -2], [4, 0, -1]]);
    expect(pickParticle(ray, positions, ids, 1)).toBe(100);
    expect(pickParticle(ray, positions, ids, 1, 2)).toBeNull();
  });

  it('ignores particles behind the eye', () => {
    const { positions, ids } = particles([[0, 0, 2]]);
    expect(pickParticle(ray, positions, ids, 1)).toBeNull();
  });
});
