import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';
import type { SortCase, SortComparison } from './fixtures/sort-paths.ts';
import { SCAN_CHUNK } from '../../src/sim/constants.ts';

const FIXTURE = '/tests/browser/fixtures/sort-paths.ts';

describe('counting sort and bitonic sort (voxel index by slot stepping and by the slides\' binary search) give identical sorted keys, sources and voxel ranges', () => {
  const page = usePage();
  const cases: [SortCase, (r: SortComparison) => void][] = [
    ['random', (r) => expect(r.nonEmptyCells).toBeGreaterThan(100)],
    ['one-voxel', (r) => expect(r.nonEmptyCells).toBe(1)],
    ['on-faces', (r) => expect(r.nonEmptyCells).toBeGreaterThan(50)],
    ['non-power-of-two', (r) => expect(r.count).toBe(1000)],
    ['single', (r) => expect(r.nonEmptyCells).toBe(1)],
    ['small-grid', (r) => expect(r.cellCount + 1).toBeLessThanOrEqual(SCAN_CHUNK)],
  ];
  for (const [which, extra] of cases) {
    it(which, async () => {
      const r = await page().run<SortComparison>(FIXTURE, 'compareSortPaths', which);
      expect(r.firstDifference).toBeNull();
      expect(r.identical).toBe(true);
      if (r.matchesReference !== null) expect(r.matchesReference).toBe(true);
      extra(r);
    });
  }
});
