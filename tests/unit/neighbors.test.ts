import { describe, expect, it } from 'vitest';
import { bruteForceNeighbors, findNeighbors, type NeighborLists } from '../../src/reference/neighbors.ts';
import { gridForDomain } from '../../src/physics/grid.ts';
import { mulberry32 } from '../../src/physics/random.ts';

function sets(lists: NeighborLists, count: number): number[][] {
  const out: number[][] = [];
  for (let i = 0; i < count; i++) out.push(Array.from(lists.indices.subarray(lists.offsets[i], lists.offsets[i + 1])).sort((a, b) => a - b));
  return out;
}

describe('uniform-grid neighbour search', () => {
  it('returns exactly the brute-force neighbour sets for 2,000 particles, on cell faces and outside the domain too', () => {
    const h = 0.1;
    const domain = { min: [0, 0, 0], max: [1, 0.7, 0.5] } as const;
    const grid = gridForDomain(domain, h);
    const random = mulberry32(7);
    const count = 2000;
    const position = new Float64Array(3 * count);
    for (let i = 0; i < count; i++) {
      for (let a = 0; a < 3; a++) {
        const lo = domain.min[a], hi = domain.max[a];
        let x: number;
        if (i % 5 === 0) x = lo + Math.round(random() * ((hi - lo) / h)) * h; // exactly on a voxel face
        else if (i % 7 === 0) x = lo - 0.3 + random() * (hi - lo + 0.6); // up to 3 voxels outside
        else x = lo + random() * (hi - lo);
        position[3 * i + a] = x;
      }
    }
    // Pairs exactly at distance h along a face exercise the strict r < h criterion.
    position.set([0.3, 0.3, 0.2, 0.4, 0.3, 0.2], 0);
    const fromGrid = sets(findNeighbors(position, count, grid, h), count);
    const brute = sets(bruteForceNeighbors(position, count, h), count);
    expect(fromGrid).toEqual(brute);
    // The set is not trivial: particles have neighbours besides themselves.
    const mean = fromGrid.reduce((s, l) => s + l.length, 0) / count;
    expect(mean).toBeGreaterThan(3);
  });
});
