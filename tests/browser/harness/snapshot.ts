import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import pixelmatch from 'pixelmatch';
import { decodePng, type Image } from './png.ts';
import { writePng } from './render.ts';

/**
 * Screenshot comparison against reference PNGs in tests/browser/__snapshots__/.
 *
 * - `UPDATE_SNAPSHOTS=1 npm test` (re)writes the references instead of comparing; look at each one
 *   before committing it.
 * - A pixel differs when pixelmatch's perceptual colour distance exceeds PIXEL_THRESHOLD; the test
 *   fails when more than `maxDiffFraction` of the pixels differ. Rendering is deterministic on one
 *   machine (seeded, fixed steps, stable sort), but SwiftShader's JIT may round differently on
 *   another CPU, and the flow amplifies that over hundreds of steps: the tolerance absorbs a few
 *   edge pixels, not a different picture.
 * - A failure writes the actual image and a diff into tests/browser/__output__/ and names them.
 */
const SNAPSHOTS = fileURLToPath(new URL('../__snapshots__/', import.meta.url));
const OUTPUT = fileURLToPath(new URL('../__output__/', import.meta.url));
const PIXEL_THRESHOLD = 0.1;

export interface SnapshotOutcome {
  readonly updated: boolean;
  readonly diffPixels: number;
  readonly diffFraction: number;
  readonly message: string;
}

export function compareWithSnapshot(name: string, actual: Image, maxDiffFraction = 0.005): SnapshotOutcome {
  const reference = `${SNAPSHOTS}${name}.png`;
  if (process.env.UPDATE_SNAPSHOTS === '1') {
    writePng(reference, actual);
    return { updated: true, diffPixels: 0, diffFraction: 0, message: `updated ${reference}` };
  }
  if (!existsSync(reference))
    return { updated: false, diffPixels: Infinity, diffFraction: 1, message: `no reference image ${reference}: run UPDATE_SNAPSHOTS=1 npm test and look at it` };
  const expected = decodePng(readFileSync(reference));
  if (expected.width !== actual.width || expected.height !== actual.height)
    return { updated: false, diffPixels: Infinity, diffFraction: 1, message: `size ${actual.width}×${actual.height} differs from the reference's ${expected.width}×${expected.height}` };
  const diff = new Uint8Array(actual.data.length);
  const diffPixels = pixelmatch(expected.data, actual.data, diff, actual.width, actual.height, { threshold: PIXEL_THRESHOLD });
  const diffFraction = diffPixels / (actual.width * actual.height);
  let message = `${name}: ${diffPixels} pixels (${(100 * diffFraction).toFixed(3)} %) differ from ${reference}`;
  if (diffFraction > maxDiffFraction) {
    mkdirSync(OUTPUT, { recursive: true });
    writePng(`${OUTPUT}${name}.actual.png`, actual);
    writePng(`${OUTPUT}${name}.diff.png`, { width: actual.width, height: actual.height, data: diff });
    message += `; wrote ${OUTPUT}${name}.actual.png and ${OUTPUT}${name}.diff.png`;
  }
  return { updated: false, diffPixels, diffFraction, message };
}
