import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';
import { floatsOf, imageOf } from './harness/render.ts';
import type { RenderRequest, RenderResult } from './fixtures/render.ts';
import type { RenderSettings } from '../../src/render/settings.ts';
import type { Image } from './harness/png.ts';

const FIXTURE = '/tests/browser/fixtures/render.ts';
const W = 240, H = 180;

/** How many distinct chromaticities (r, g)/(r + g + b), in steps of 0.04, the pixels show: lighting changes brightness, not these. */
function chromaticities(image: Image, pixels: readonly number[]): number {
  const seen = new Set<string>();
  for (const i of pixels) {
    const [r, g, b] = [image.data[4 * i], image.data[4 * i + 1], image.data[4 * i + 2]];
    const sum = r + g + b;
    if (sum < 60) continue; // too dark to have a colour
    seen.add(`${Math.round(r / sum / 0.04)},${Math.round(g / sum / 0.04)}`);
  }
  return seen.size;
}

describe('pipeline colour modes', () => {
  const page = usePage();
  const render = (request: RenderRequest, views: Partial<RenderSettings>[]) => page().run<RenderResult[]>(FIXTURE, 'renderViews', request, views);

  it('voxel, sorted and neighbours colour the spheres by the grid, the sort and the neighbour lists, unlike the uniform colour', async () => {
    const results = await render({ width: W, height: H, steps: 50, withDepth: true, settings: { view: 'spheres', showTank: false } }, [
      { colorMode: 'uniform' },
      { colorMode: 'voxel' },
      { colorMode: 'sorted' },
      { colorMode: 'neighbours' },
    ]);
    const [uniform, voxel, sorted, neighbours] = results.map(imageOf);
    // The fluid's pixels: those with a sphere's depth in the G-buffer (at the output's resolution).
    expect([results[0].gbufferWidth, results[0].gbufferHeight]).toEqual([W, H]);
    const depth = floatsOf(results[0].rawDepth!);
    const pixels = [...depth.keys()].filter((i) => depth[i] > 0);
    expect(pixels.length).toBeGreaterThan(1000);
    const counts = { uniform: chromaticities(uniform, pixels), voxel: chromaticities(voxel, pixels), sorted: chromaticities(sorted, pixels), neighbours: chromaticities(neighbours, pixels) };
    console.log('distinct chromaticities over the fluid:', JSON.stringify(counts));
    // Each voxel its own colour: far more colours than one water colour under the same lighting.
    expect(counts.voxel).toBeGreaterThan(Math.max(20, 4 * counts.uniform));
    // The sorted index runs through the whole colour map over the block.
    expect(counts.sorted).toBeGreaterThan(Math.max(8, 2 * counts.uniform));
    // Fewer neighbours at the surfaces and the corners than inside: several colours.
    expect(counts.neighbours).toBeGreaterThan(Math.max(4, 2 * counts.uniform));
    // Each changes most of the fluid's pixels.
    for (const other of [voxel, sorted, neighbours]) {
      const changed = pixels.filter((i) => Math.abs(other.data[4 * i] - uniform.data[4 * i]) + Math.abs(other.data[4 * i + 1] - uniform.data[4 * i + 1]) + Math.abs(other.data[4 * i + 2] - uniform.data[4 * i + 2]) > 30).length;
      expect(changed).toBeGreaterThan(0.5 * pixels.length);
    }
  });

  // The pool a/2 deep, settled (100 steps), seen from the side: the equation of state's pressure,
  // on the map from 0 to 2 ρ0 g (a/2) (Müller's symmetrised force holds the water up at twice the
  // hydrostatic pressure, docs/physics.md), rises from blue at the surface to red at the floor.
  it('pressure colours the pool by its depth: the bottom third of the water redder than the top third', async () => {
    const a = 0.05715;
    const [result] = await render({ width: W, height: H, steps: 100, scene: 'pool', withDepth: true, settings: { view: 'spheres', showTank: false } }, [
      { colorMode: 'pressure', colorRange: 2 * 1000 * 9.81 * (a / 2) },
    ]);
    const image = imageOf(result);
    const depth = floatsOf(result.rawDepth!);
    const rows = [...depth.keys()].filter((i) => depth[i] > 0).map((i) => Math.floor(i / W));
    const top = Math.min(...rows), bottom = Math.max(...rows);
    const redness = (from: number, to: number) => {
      let sum = 0, n = 0;
      for (const [i, d] of depth.entries()) {
        const y = Math.floor(i / W);
        if (d > 0 && y >= from && y < to) (sum += image.data[4 * i] - image.data[4 * i + 2]), n++;
      }
      return sum / n;
    };
    const third = (bottom - top) / 3;
    const [upper, lower] = [redness(top, top + third), redness(bottom - third, bottom + 1)];
    console.log(`pressure colour, red − blue: top third ${upper.toFixed(1)}, bottom third ${lower.toFixed(1)}`);
    expect(lower - upper).toBeGreaterThan(60);
  });

  it('the occupied-voxel overlay and the density slice draw over the view, and only when asked for', async () => {
    const [without, withGrid, withSlice] = await render({ width: W, height: H, steps: 50, settings: { view: 'spheres', showTank: false } }, [
      { grid: false, slice: false },
      { grid: true },
      { grid: false, slice: true },
    ]);
    expect(without.passLabels).not.toContain('grid');
    expect(without.passLabels).not.toContain('density slice');
    expect(withGrid.passLabels.at(-1)).toBe('grid');
    expect(withSlice.passLabels.at(-1)).toBe('density slice');
    const changed = (a: Image, b: Image) => {
      let n = 0;
      for (let i = 0; i < a.data.length; i += 4) if (Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]) > 30) n++;
      return n;
    };
    const [plain, grid, slice] = [without, withGrid, withSlice].map(imageOf);
    // The slice's colours: the density varies over it (the free surface reads low), so several.
    const slicePixels = [...Array(W * H).keys()].filter((i) => Math.abs(slice.data[4 * i] - plain.data[4 * i]) + Math.abs(slice.data[4 * i + 2] - plain.data[4 * i + 2]) > 30);
    const counts = { grid: changed(plain, grid), slice: changed(plain, slice), sliceColours: chromaticities(slice, slicePixels) };
    console.log('overlays:', JSON.stringify(counts));
    expect(counts.grid).toBeGreaterThan(1000);
    expect(counts.slice).toBeGreaterThan(1000);
    expect(counts.sliceColours).toBeGreaterThan(4);
  });
});
