import { describe, expect, it } from 'vitest';
import { vec3 } from 'gl-matrix';
import { OrbitCamera, framingPose } from '../../src/render/camera.ts';
import { SCENES } from '../../src/scenes/catalog.ts';
import { buildScene, sceneDefaults } from '../../src/scenes/setup.ts';
import { pushSpeedCap } from '../../src/physics/timestep.ts';
import { SOLVERS } from '../../src/physics/solvers.ts';
import { HOLD_MS, clampIntoTank, grabDepth, holdDelayMs, pointerRay, pushInteraction, pushRadius, rayAtViewDepth, rayBoxInterval, viewDepth } from '../../src/app/push-geometry.ts';

/** The dam break as the page frames it, 16:9, and the ray through the column's front face centre. */
function damBreakView() {
  const setup = buildScene('dam-break', sceneDefaults('dam-break'));
  const { domain, camera: c } = SCENES['dam-break'];
  const camera = new OrbitCamera(framingPose(domain.min, domain.max, c.yaw, c.pitch)).matrices(16 / 9);
  const a = 0.05715;
  const target = vec3.fromValues(a / 2, a, a / 2); // the column's front face, halfway up
  const clip = vec3.transformMat4(vec3.create(), target, camera.viewProjection);
  return { p: setup.params, camera, ray: pointerRay(camera, clip[0], clip[1]), target, a };
}

describe('where the pointer pushes', () => {
  it('the ray through a pixel passes through the point drawn there', () => {
    const { camera, ray, target } = damBreakView();
    const t = vec3.dot(vec3.subtract(vec3.create(), target, ray.origin), ray.direction);
    const closest = vec3.scaleAndAdd(vec3.create(), ray.origin, ray.direction, t);
    expect(vec3.distance(closest, target)).toBeLessThan(1e-6);
    // At the point's own view depth the ray gives the point back.
    expect(vec3.distance(rayAtViewDepth(camera, ray, viewDepth(camera, target)), target)).toBeLessThan(1e-6);
  });

  it('with the fluid surface under the cursor, the push centre lies inside the thin tank, within the radius of the column', () => {
    const { p, camera, ray, target, a } = damBreakView();
    const depth = grabDepth(camera, ray, p, viewDepth(camera, target));
    const point = clampIntoTank(rayAtViewDepth(camera, ray, depth), p);
    for (let k = 0; k < 3; k++) {
      expect(point[k]).toBeGreaterThan(p.domain.min[k]);
      expect(point[k]).toBeLessThan(p.domain.max[k]);
    }
    // The tank is a/2 deep: the push sphere (radius 0.12 · 5a = 0.6a) reaches through it.
    expect(pushRadius(p)).toBeGreaterThan(a / 2);
    expect(vec3.distance(vec3.fromValues(...point), target)).toBeLessThan(pushRadius(p) / 2);
  });

  it('without a surface depth, the grab is the middle of the ray inside the tank', () => {
    const { p, camera, ray } = damBreakView();
    const inside = rayBoxInterval(ray, p.domain)!;
    expect(inside).not.toBeNull();
    const mid = vec3.scaleAndAdd(vec3.create(), ray.origin, ray.direction, (inside[0] + inside[1]) / 2);
    expect(grabDepth(camera, ray, p, null)).toBeCloseTo(viewDepth(camera, mid), 9);
  });

  it('a point outside the tank is clamped to where particle centres can be', () => {
    const { p } = damBreakView();
    const inset = p.particleSpacing / 2;
    const clamped = clampIntoTank(vec3.fromValues(-1, 0.05, 1), p);
    [inset, 0.05, p.domain.max[2] - inset].forEach((expected, k) => expect(clamped[k]).toBeCloseTo(expected, 7)); // float32 vec3
  });
});

describe('how hard the pointer pushes', () => {
  const { p } = damBreakView();
  const at = (x: number, wallMs: number) => ({ point: [x, 0.05, 0.01] as [number, number, number], wallMs });

  it('the velocity is the displacement per simulated second that passed, whatever the frame rate', () => {
    // 1 mm in 100 ms of wall time: at real time 1 cm/s; at 1 % of real time (a slow device) 1 m/s.
    for (const [perWallSecond, expected] of [[1, 0.01], [0.01, 1]]) {
      const push = pushInteraction(at(0.101, 1100), at(0.1, 1000), { perWallSecond, perFrame: 1e-3, dt: 2e-4 }, p);
      expect(push.velocity[0]).toBeCloseTo(expected, 9);
      expect(push.velocity[1]).toBe(0);
    }
  });

  it('the speed is capped at c/10, and the strength keeps strength·dt ≤ 0.7', () => {
    const fast = pushInteraction(at(0.2, 1001), at(0.1, 1000), { perWallSecond: 1, perFrame: 1e-4, dt: 2e-4 }, p);
    expect(Math.hypot(...fast.velocity)).toBeCloseTo(pushSpeedCap(p), 9);
    expect(fast.strength * 2e-4).toBeCloseTo(0.7, 9);
    const slow = pushInteraction(at(0.1, 1000), null, { perWallSecond: 1, perFrame: 0.01, dt: 2e-4 }, p);
    expect(slow.velocity).toEqual([0, 0, 0]);
    expect(slow.strength).toBeCloseTo(70, 9);
  });

  it('the same gesture pushes as hard whichever solver runs (DFSPH and PBF have no speed of sound to cap with)', () => {
    const speeds = SOLVERS.map((solver) => {
      const params = buildScene('dam-break', sceneDefaults('dam-break', solver)).params;
      return Math.hypot(...pushInteraction(at(0.2, 1001), at(0.1, 1000), { perWallSecond: 1, perFrame: 1e-4, dt: 2e-4 }, params).velocity);
    });
    expect(speeds[0]).toBeGreaterThan(1); // √200/10 ≈ 1.41 m/s at the dam break's k
    for (const speed of speeds) expect(speed).toBeCloseTo(speeds[0], 9);
  });

  it('a still cursor holds the fluid after 150 ms, or after two frames where a frame is longer', () => {
    expect(holdDelayMs({ perWallSecond: 1, perFrame: 1 / 60, dt: 2e-4 })).toBe(HOLD_MS); // 60 fps
    expect(holdDelayMs({ perWallSecond: 0.03, perFrame: 0.01, dt: 5e-3 })).toBeCloseTo(2 * (1000 * 0.01) / 0.03, 9); // 3 fps: 667 ms
    expect(holdDelayMs({ perWallSecond: 0, perFrame: 0, dt: 2e-4 })).toBe(HOLD_MS); // paused
  });

  it('paused (no simulated time passes): no velocity, no division by zero', () => {
    const push = pushInteraction(at(0.2, 1100), at(0.1, 1000), { perWallSecond: 0, perFrame: 0, dt: 2e-4 }, p);
    expect(push.velocity).toEqual([0, 0, 0]);
    expect(Number.isFinite(push.strength)).toBe(true);
  });
});
