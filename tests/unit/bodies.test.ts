import { describe, expect, it } from 'vitest';
import { LocalGrid, conjugate, inertiaOf, outsideBodies, prepareBodies, rotate, sampleLayers, sampleSurface, signedDistance, spin, type BodyShape } from '../../src/physics/bodies.ts';
import { boundaryDensity, restingState, stepBodies } from '../../src/reference/bodies.ts';
import { kernelCoefficients, poly6, cubicSpline } from '../../src/physics/kernels.ts';
import type { Vec3 } from '../../src/physics/vec.ts';

const SHAPES: BodyShape[] = [
  { kind: 'box', halfExtents: [0.02, 0.01, 0.015] },
  { kind: 'ball', radius: 0.012 },
  { kind: 'cylinder', radius: 0.01, halfHeight: 0.015 },
];

describe('bodies (float64)', () => {
  it('samples each shape on its surface, no hole wider than the spacing', () => {
    const spacing = 0.002;
    for (const shape of SHAPES) {
      const points = sampleSurface(shape, spacing);
      const n = points.length / 3;
      let worstOff = 0, worstGap = 0;
      for (let i = 0; i < n; i++) {
        const p: Vec3 = [points[3 * i], points[3 * i + 1], points[3 * i + 2]];
        worstOff = Math.max(worstOff, Math.abs(signedDistance(shape, p)));
        let nearest = Infinity;
        for (let j = 0; j < n; j++) if (j !== i) nearest = Math.min(nearest, Math.hypot(points[3 * j] - p[0], points[3 * j + 1] - p[1], points[3 * j + 2] - p[2]));
        worstGap = Math.max(worstGap, nearest);
      }
      // On the surface to float64 rounding; each point's nearest neighbour within 1.2 spacings
      // (the Fibonacci spiral's spacing varies by ~10 % around its mean).
      expect(worstOff, shape.kind).toBeLessThan(1e-12);
      expect(worstGap, shape.kind).toBeLessThan(1.2 * spacing);
    }
  });

  it('a body voxel grid finds exactly the points within h (against brute force)', () => {
    const points = sampleLayers(SHAPES[2], 0.002, 0.004);
    const grid = new LocalGrid(points, 0.004);
    const n = points.length / 3;
    for (const q of [[0, 0, 0], [0.011, 0.003, 0], [0.004, 0.0165, -0.002], [0.02, 0.02, 0.02]] as Vec3[]) {
      const found = new Set<number>();
      grid.forEachNear(q[0], q[1], q[2], (k) => {
        if (Math.hypot(points[3 * k] - q[0], points[3 * k + 1] - q[1], points[3 * k + 2] - q[2]) < 0.004) found.add(k);
      });
      let brute = 0;
      for (let k = 0; k < n; k++) if (Math.hypot(points[3 * k] - q[0], points[3 * k + 1] - q[1], points[3 * k + 2] - q[2]) < 0.004) brute++;
      expect(found.size).toBe(brute);
    }
  });

  // The calibration's point (boundaryStrength): a fluid lattice whose first layer lies s/2 in front
  // of a body's flat face sums to ρ0 there, as at the tank's ghost walls. Here on a real sampled box
  // (its faces' nodes a little closer than 0.75 s), at the middle of its largest face: within 2 %.
  for (const [name, kernel] of [['poly6', poly6], ['cubic', cubicSpline]] as const)
    it(`the first fluid layer in front of a face sums to ρ0 (${name})`, () => {
      const s = 0.002, h = 2 * s, c = kernelCoefficients(h);
      const w = (r2: number) => kernel(r2, c);
      let lattice = 0;
      for (let i = -3; i <= 3; i++) for (let j = -3; j <= 3; j++) for (let k = -3; k <= 3; k++) lattice += w((i * i + j * j + k * k) * s * s);
      const mass = 1000 / lattice;
      const box: BodyShape = { kind: 'box', halfExtents: [0.02, 0.01, 0.02] };
      const [body] = prepareBodies([{ label: 'box', shape: box, position: [0, 0, 0], density: 'fixed' }], s, h, w);
      // A fluid particle s/2 above the top face's middle, with the half lattice above it.
      const x: Vec3 = [0, 0.01 + s / 2, 0];
      let fluid = 0;
      for (let i = -3; i <= 3; i++) for (let j = 0; j <= 3; j++) for (let k = -3; k <= 3; k++) fluid += mass * w((i * i + j * j + k * k) * s * s);
      const boundary = boundaryDensity(x, [body], [restingState(body)], h, 1000, w);
      expect(Math.abs(fluid + boundary - 1000) / 1000).toBeLessThan(0.02);
      expect(body.volumes.length).toBeGreaterThan(0);
    });

  it('inertia: a solid box, ball and cylinder', () => {
    expect(inertiaOf({ kind: 'box', halfExtents: [0.5, 1, 1.5] }, 6)).toEqual([6.5, 5, 2.5]);
    expect(inertiaOf({ kind: 'ball', radius: 2 }, 5)[0]).toBeCloseTo(8, 12);
    const [side, axial] = inertiaOf({ kind: 'cylinder', radius: 1, halfHeight: 1 }, 12);
    expect(axial).toBeCloseTo(6, 12);
    expect(side).toBeCloseTo(7, 12);
  });

  it('rotations: a quarter turn about y, and spin integrating ω', () => {
    const q = [0, Math.SQRT1_2, 0, Math.SQRT1_2] as const;
    const v = rotate(q, [1, 0, 0]);
    expect(v[0]).toBeCloseTo(0, 12);
    expect(v[2]).toBeCloseTo(-1, 12);
    expect(rotate(conjugate(q), v)[0]).toBeCloseTo(1, 12);
    let turning: readonly [number, number, number, number] = [0, 0, 0, 1];
    for (let i = 0; i < 1000; i++) turning = spin(turning, [0, Math.PI / 2, 0], 1e-3);
    // A quarter turn in 1 s, to the integrator's O(dt) error.
    const u = rotate(turning, [1, 0, 0]);
    expect(Math.abs(u[2] + 1)).toBeLessThan(1e-3);
  });

  it('a box dropped into the empty tank falls as g t and comes to rest on the floor', () => {
    const [body] = prepareBodies([{ label: 'box', shape: { kind: 'box', halfExtents: [0.01, 0.01, 0.01] }, position: [0.05, 0.05, 0.05], density: 500 }], 0.002, 0.004, (r2) => poly6(r2, kernelCoefficients(0.004)));
    const states = [restingState(body)];
    const domain = { min: [0, 0, 0] as Vec3, max: [0.1, 0.1, 0.1] as Vec3 };
    const none = [{ force: [0, 0, 0] as Vec3, torque: [0, 0, 0] as Vec3 }];
    for (let i = 0; i < 50; i++) stepBodies([body], states, none, 1e-3, [0, -9.81, 0], domain);
    expect(states[0].velocity[1]).toBeCloseTo(-9.81 * 0.05, 9);
    for (let i = 0; i < 2000; i++) stepBodies([body], states, none, 1e-3, [0, -9.81, 0], domain);
    expect(Math.abs(states[0].position[1] - 0.01)).toBeLessThan(1e-4);
    expect(Math.hypot(...states[0].velocity)).toBeLessThan(0.02);
  });

  it('the fill leaves out the fluid within half a spacing of a body', () => {
    const positions = new Float32Array([0, 0, 0, 0.0105, 0, 0, 0.012, 0, 0, 0.03, 0, 0]);
    const kept = outsideBodies(positions, [{ label: 'ball', shape: { kind: 'ball', radius: 0.01 }, position: [0, 0, 0], density: 'fixed' }], 0.001);
    expect(Array.from(kept)).toEqual([Math.fround(0.012), 0, 0, Math.fround(0.03), 0, 0]);
  });
});
