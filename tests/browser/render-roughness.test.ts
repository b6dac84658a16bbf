import { describe, expect, it } from 'vitest';
import { OrbitCamera, type OrbitPose } from '../../src/render/camera.ts';
import { surfaceRoughness, type SurfaceRoughness } from '../../src/render/roughness.ts';
import { SCENES } from '../../src/scenes/catalog.ts';
import { usePage } from './harness/page.ts';
import { floatsOf, writePng } from './harness/render.ts';
import type { SceneRenderRequest, SceneRenderResult } from './fixtures/render.ts';

const a = 0.05715;
const W = 480, H = 320;
/** Looking down at the hydrostatic tank's top face (a × a/2 at y ≈ 2a) from above and in front. */
const POSE: OrbitPose = { target: [a / 2, 1.9 * a, a / 4], distance: 2.2 * a, yaw: 0.5, pitch: 0.85, fov: 0.8 };
/**
 * The top face less 3 particle spacings at each wall: a smoothing that follows the particles'
 * size rounds the rim over a width proportional to the spacing, which is not roughness.
 */
const topFace = (spacing: number) => ({ above: 1.75 * a, extent: SCENES.hydrostatic.domain, margin: 3 * spacing });
const COUNTS = [4096, 65536];
/**
 * The mean tilt at 4,096 particles, scale 1, above which the beads are back: with them (30 flow
 * steps on the G-buffer whatever the particles' size) it measured 5.2°, smoothed 1.1°
 * (bench/results/roughness-*.md).
 */
const ROUGHNESS_BOUND_DEGREES = 3;
const SCALES = [1, 0.5];

/** The settled hydrostatic tank's top-face roughness at each resolution scale. */
async function measure(run: <T>(m: string, e: string, ...args: unknown[]) => Promise<T>, particles: number): Promise<SurfaceRoughness[]> {
  const request: SceneRenderRequest = {
    scene: 'hydrostatic',
    values: { particles },
    // The same simulated time at every count (~0.01 s): the acoustic time step is ∝ h ∝ N^(-1/3).
    steps: Math.round(50 * Math.cbrt(particles / 4096)),
    width: W,
    height: H,
    pose: POSE,
    frames: SCALES.map((scale) => ({ values: { scale } })),
  };
  const result = await run<SceneRenderResult>('/tests/browser/fixtures/render.ts', 'renderScene', request);
  const camera = new OrbitCamera(POSE).matrices(W / H);
  // For a look at what was measured (tests/browser/__output__ is not committed).
  result.frames.forEach((f, k) =>
    writePng(new URL(`./__output__/roughness-${particles}-scale-${SCALES[k]}.png`, import.meta.url).pathname, { width: W, height: H, data: new Uint8Array(Buffer.from(f.rgba, 'base64')) }),
  );
  return result.frames.map((f) =>
    surfaceRoughness({ depth: floatsOf(f.smoothDepth), width: f.gbufferWidth, height: f.gbufferHeight, view: camera.view, inverseProjection: camera.inverseProjection }, topFace(result.spacing)),
  );
}

describe('surface roughness of the settled hydrostatic tank (its top is flat)', () => {
  const page = usePage();

  it('is low and the same at 4,096 and 65,536 particles, at scale 1 and 0.5', async () => {
    const values: { particles: number; scale: number; r: SurfaceRoughness }[] = [];
    for (const particles of COUNTS) (await measure(page().run, particles)).forEach((r, k) => values.push({ particles, scale: SCALES[k], r }));
    for (const v of values)
      console.log(`roughness: ${v.particles} particles, scale ${v.scale}: tilt ${v.r.meanTiltDegrees.toFixed(2)}°, neighbours ${v.r.meanNeighbourDegrees.toFixed(3)}° over ${v.r.pixels} pixels`);
    const tilts = values.map((v) => v.r.meanTiltDegrees);
    // The measured part covers ~1,800 G-buffer pixels at 4,096 particles, scale 1, and a quarter of that at 0.5.
    for (const v of values) expect(v.r.pixels).toBeGreaterThan(300 * v.scale * v.scale);
    expect(tilts[0]).toBeLessThan(ROUGHNESS_BOUND_DEGREES);
    // Smoothing that follows the particles' size on screen gives the same tilt at every count and scale.
    expect(Math.max(...tilts) / Math.min(...tilts)).toBeLessThan(1.25);
    // 65,536 particles stepped ~130 times on a CPU rasteriser take minutes under load.
  }, 600_000);
});
