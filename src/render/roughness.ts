import { mat4, vec3, vec4 } from 'gl-matrix';
import type { Box } from '../physics/vec.ts';

/** A depth buffer (linear view depth [m], 0 = no fluid) with the camera that rendered it. */
export interface DepthImage {
  readonly depth: Float32Array;
  readonly width: number;
  readonly height: number;
  readonly view: mat4;
  readonly inverseProjection: mat4;
}

/** A flat, horizontal face to measure: its height and the part of its extent (x, z) to use. */
export interface FlatFace {
  /** Pixels whose surface lies above this height [m] belong to the face. */
  readonly above: number;
  /** The face's extent in x and z [m] (the y range is ignored). */
  readonly extent: Box;
  /** Width left out at each side [m] (walls, and the rounded rim any smoothing leaves there). */
  readonly margin: number;
}

export interface SurfaceRoughness {
  /** Mean angle between a pixel's normal and the face's normal (+y) [degrees]. */
  readonly meanTiltDegrees: number;
  /** Mean angle between the normals of horizontally and vertically adjacent pixels [degrees]. */
  readonly meanNeighbourDegrees: number;
  /** Pixels measured. */
  readonly pixels: number;
}

/** View-space position of pixel (x, y)'s centre at linear depth z (as viewPosition in render-common.wgsl). */
function viewPosition(image: DepthImage, x: number, y: number, z: number): vec3 {
  const ndc = vec4.fromValues(((x + 0.5) / image.width) * 2 - 1, 1 - ((y + 0.5) / image.height) * 2, 1, 1);
  const h = vec4.transformMat4(vec4.create(), ndc, image.inverseProjection);
  const ray = vec3.fromValues(h[0] / h[3], h[1] / h[3], h[2] / h[3]);
  return vec3.scale(ray, ray, z / -ray[2]);
}

/**
 * Roughness of a flat horizontal face in a depth buffer: the world-space normal of each pixel,
 * from central differences of its neighbours' positions, against the face's normal.
 *
 * The tilt (angle to +y) is a property of the surface's shape: a bumpy surface scaled on screen
 * keeps its tilts. The angle between adjacent pixels' normals falls as the same bumps span more
 * pixels, so it is reported for reference only and not compared across resolutions.
 */
export function surfaceRoughness(image: DepthImage, face: FlatFace): SurfaceRoughness {
  const { width, height, depth } = image;
  const toWorld = mat4.invert(mat4.create(), image.view);
  if (!toWorld) throw new Error('the view matrix is singular');
  const { min, max } = face.extent;
  const lo = min.map((m) => m + face.margin);
  const hi = max.map((m) => m - face.margin);
  const normals = new Array<vec3 | null>(width * height).fill(null);
  const at = (x: number, y: number) => depth[y * width + x];
  for (let y = 1; y < height - 1; y++)
    for (let x = 1; x < width - 1; x++) {
      const z = at(x, y);
      if (!(z > 0 && at(x - 1, y) > 0 && at(x + 1, y) > 0 && at(x, y - 1) > 0 && at(x, y + 1) > 0)) continue;
      const centre = vec3.transformMat4(vec3.create(), viewPosition(image, x, y, z), toWorld);
      if (centre[1] < face.above || centre[0] < lo[0] || centre[0] > hi[0] || centre[2] < lo[2] || centre[2] > hi[2]) continue;
      const dx = vec3.subtract(vec3.create(), viewPosition(image, x + 1, y, at(x + 1, y)), viewPosition(image, x - 1, y, at(x - 1, y)));
      const dy = vec3.subtract(vec3.create(), viewPosition(image, x, y + 1, at(x, y + 1)), viewPosition(image, x, y - 1, at(x, y - 1)));
      const n = vec3.cross(vec3.create(), dy, dx);
      if (vec3.length(n) === 0) continue;
      // To world space (a direction: the inverse view's rotation only), facing up.
      const world = vec3.fromValues(
        toWorld[0] * n[0] + toWorld[4] * n[1] + toWorld[8] * n[2],
        toWorld[1] * n[0] + toWorld[5] * n[1] + toWorld[9] * n[2],
        toWorld[2] * n[0] + toWorld[6] * n[1] + toWorld[10] * n[2],
      );
      vec3.normalize(world, world);
      if (world[1] < 0) vec3.negate(world, world);
      normals[y * width + x] = world;
    }
  const degrees = (cos: number) => (Math.acos(Math.min(1, Math.max(-1, cos))) * 180) / Math.PI;
  let tilt = 0, pixels = 0, neighbour = 0, pairs = 0;
  normals.forEach((n, i) => {
    if (!n) return;
    tilt += degrees(n[1]);
    pixels++;
    for (const j of [i + 1, i + width]) {
      const m = normals[j];
      if (!m) continue;
      neighbour += degrees(vec3.dot(n, m));
      pairs++;
    }
  });
  if (pixels === 0) throw new Error('no pixel of the face is in view');
  return { meanTiltDegrees: tilt / pixels, meanNeighbourDegrees: pairs > 0 ? neighbour / pairs : 0, pixels };
}
