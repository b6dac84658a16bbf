import type { Box } from './vec.ts';
import { mulberry32 } from './random.ts';

/**
 * Fills boxes with particles on a cubic lattice of spacing s, the first layer s/2 inside each face
 * (so a block of width a holds a/s particles and touches its walls the way the fluid would), plus a
 * seeded uniform jitter of ±jitter·s per axis to break the lattice's symmetry.
 *
 * Returns float32 positions (xyz per particle): the CPU reference starts from exactly the values the
 * GPU is given, so the two differ only by arithmetic, never by the initial state.
 */
export function fillBoxes(blocks: readonly Box[], spacing: number, seed: number, jitter = 0.05): Float32Array {
  if (!(spacing > 0)) throw new RangeError(`particle spacing must be positive, got ${spacing}`);
  const random = mulberry32(seed);
  const out: number[] = [];
  for (const block of blocks) {
    const counts = [0, 1, 2].map((a) => Math.max(0, Math.floor((block.max[a] - block.min[a]) / spacing + 1e-6)));
    for (let k = 0; k < counts[2]; k++)
      for (let j = 0; j < counts[1]; j++)
        for (let i = 0; i < counts[0]; i++) {
          const lattice = [i, j, k];
          for (let a = 0; a < 3; a++) {
            const x = block.min[a] + (lattice[a] + 0.5) * spacing + (random() * 2 - 1) * jitter * spacing;
            out.push(x);
          }
        }
  }
  return new Float32Array(out);
}

/** How many particles fillBoxes will make (without making them). */
export function countFill(blocks: readonly Box[], spacing: number): number {
  let n = 0;
  for (const block of blocks) {
    let c = 1;
    for (let a = 0; a < 3; a++) c *= Math.max(0, Math.floor((block.max[a] - block.min[a]) / spacing + 1e-6));
    n += c;
  }
  return n;
}
