/**
 * Float64 twin of the bodies' GPU passes (shaders/body-loop.wgsl, body-forces.wgsl,
 * body-integrate.wgsl): the boundary particles' density at a fluid particle, the fluid's force and
 * torque on each body, and the bodies' step (integration and contact). The same formulas in
 * float64, in the same order, for the GPU-against-reference tests.
 */
import { conjugate, rotate, signedDistance, spin, halfExtentsOf, type BoundaryBody, type Quat } from '../physics/bodies.ts';
import type { Vec3 } from '../physics/vec.ts';

/** A body's pose and motion (the GPU's Body fields that change). */
export interface BodyState {
  position: Vec3;
  orientation: Quat;
  velocity: Vec3;
  angularMomentum: Vec3;
}

export function restingState(body: BoundaryBody): BodyState {
  return { position: body.spec.position, orientation: body.spec.orientation ?? [0, 0, 0, 1], velocity: [0, 0, 0], angularMomentum: [0, 0, 0] };
}

const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/** ω = R I⁻¹ Rᵀ L (a fixed body does not turn). */
export function angularVelocity(body: BoundaryBody, state: BodyState): Vec3 {
  if (!Number.isFinite(body.mass)) return [0, 0, 0];
  const local = rotate(conjugate(state.orientation), state.angularMomentum);
  return rotate(state.orientation, [local[0] / body.inertia[0], local[1] / body.inertia[1], local[2] / body.inertia[2]]);
}

/** Each boundary particle within h of x: its world offset x − x_b, r², velocity and volume (body-loop.wgsl). */
export function forEachBoundaryNeighbour(x: Vec3, bodies: readonly BoundaryBody[], states: readonly BodyState[], h: number, visit: (d: Vec3, r2: number, v: Vec3, volume: number) => void): void {
  bodies.forEach((body, k) => {
    const s = states[k];
    const local = rotate(conjugate(s.orientation), sub(x, s.position));
    const omega = angularVelocity(body, s);
    body.grid.forEachNear(local[0], local[1], local[2], (b) => {
      const p: Vec3 = [body.points[3 * b], body.points[3 * b + 1], body.points[3 * b + 2]];
      const dl = sub(local, p);
      const r2 = dot(dl, dl);
      if (r2 >= h * h) return;
      visit(rotate(s.orientation, dl), r2, add(s.velocity, cross(omega, rotate(s.orientation, p))), body.volumes[b]);
    });
  });
}

/** Σ_b ρ0 V_b W(|x − x_b|): the bodies' part of a fluid particle's density (density.wgsl). */
export function boundaryDensity(x: Vec3, bodies: readonly BoundaryBody[], states: readonly BodyState[], h: number, restDensity: number, kernel: (r2: number) => number): number {
  let sum = 0;
  forEachBoundaryNeighbour(x, bodies, states, h, (_d, r2, _v, volume) => (sum += volume * kernel(r2)));
  return restDensity * sum;
}

/** What body-forces.wgsl reads of each fluid particle. */
export interface FluidForOnBodies {
  readonly position: Float64Array; // xyz
  readonly velocity: Float64Array; // xyz
  readonly density: Float64Array;
  /** The solver's pressure coefficient of fluid particle i at the offset d = x_i − x_b (body-forces.wgsl, coefficientOf). */
  readonly coefficient: (i: number, d: Vec3) => number;
}

/**
 * The fluid's force and torque about its centre on each body (body-forces.wgsl summed as
 * body-integrate.wgsl sums it): F_b = Σ_i m Ψ_b c_i ∇W(x_i − x_b) − Σ_i m ν Ψ_b/ρ_i (v_b − v_i) ∇²W.
 */
export function bodyForces(
  fluid: FluidForOnBodies,
  bodies: readonly BoundaryBody[],
  states: readonly BodyState[],
  c: { h: number; mass: number; restDensity: number; kinematicViscosity: number; gradient: (r: number) => number; viscLaplacian: (r: number) => number; friction: boolean },
): { force: Vec3; torque: Vec3 }[] {
  const n = fluid.density.length;
  return bodies.map((body, k) => {
    const s = states[k];
    const omega = angularVelocity(body, s);
    let force: Vec3 = [0, 0, 0];
    let torque: Vec3 = [0, 0, 0];
    for (let b = 0; b < body.volumes.length; b++) {
      const arm = rotate(s.orientation, [body.points[3 * b], body.points[3 * b + 1], body.points[3 * b + 2]]);
      const xb = add(s.position, arm);
      const vb = add(s.velocity, cross(omega, arm));
      let pressure: Vec3 = [0, 0, 0];
      let friction: Vec3 = [0, 0, 0];
      for (let i = 0; i < n; i++) {
        const d: Vec3 = [fluid.position[3 * i] - xb[0], fluid.position[3 * i + 1] - xb[1], fluid.position[3 * i + 2] - xb[2]];
        const r2 = dot(d, d);
        if (r2 >= c.h * c.h || r2 === 0) continue;
        const r = Math.sqrt(r2);
        pressure = add(pressure, scale(d, fluid.coefficient(i, d) * c.gradient(r)));
        if (c.friction) friction = add(friction, scale(sub(vb, [fluid.velocity[3 * i], fluid.velocity[3 * i + 1], fluid.velocity[3 * i + 2]]), c.viscLaplacian(r) / fluid.density[i]));
      }
      const psi = c.restDensity * body.volumes[b];
      const f = sub(scale(pressure, c.mass * psi), scale(friction, c.mass * c.kinematicViscosity * psi));
      force = add(force, f);
      torque = add(torque, cross(arm, f));
    }
    return { force, torque };
  });
}

/** Contact points of body-integrate.wgsl in the body's frame (a ball's are found per contact). */
function contactPoints(body: BoundaryBody): Vec3[] {
  const e = halfExtentsOf(body.spec.shape);
  if (body.spec.shape.kind === 'box') {
    const out: Vec3[] = [];
    for (let n = 0; n < 27; n++) if (n !== 13) out.push([e[0] * ((n % 3) - 1), e[1] * (Math.floor(n / 3) % 3 - 1), e[2] * (Math.floor(n / 9) - 1)]);
    return out;
  }
  if (body.spec.shape.kind === 'cylinder') {
    const out: Vec3[] = [];
    for (let i = 0; i < 36; i++) {
      const phi = (2 * Math.PI * (i % 12)) / 12;
      out.push([e[0] * Math.cos(phi), e[1] * (Math.floor(i / 12) - 1), e[0] * Math.sin(phi)]);
    }
    out.push([0, -e[1], 0], [0, e[1], 0]);
    return out;
  }
  return [];
}

/**
 * The bodies' step of body-integrate.wgsl in float64: semi-implicit Euler on momentum and angular
 * momentum under the fluid's force and torque and gravity, then contact with the tank's walls
 * (impulses at the contact points, the deepest overlap pushed out). Body–body contact is the
 * GPU's alone (its tests check that bodies stay apart).
 */
export function stepBodies(bodies: readonly BoundaryBody[], states: BodyState[], loads: readonly { force: Vec3; torque: Vec3 }[], dt: number, gravity: Vec3, domain: { min: Vec3; max: Vec3 }): void {
  bodies.forEach((body, k) => {
    if (!Number.isFinite(body.mass)) return;
    const s = states[k];
    s.velocity = add(s.velocity, scale(add(scale(loads[k].force, 1 / body.mass), gravity), dt));
    s.angularMomentum = add(s.angularMomentum, scale(loads[k].torque, dt));
    s.position = add(s.position, scale(s.velocity, dt));
    s.orientation = spin(s.orientation, angularVelocity(body, s), dt);
  });
  for (let iteration = 0; iteration < 4; iteration++)
    bodies.forEach((body, k) => {
      if (!Number.isFinite(body.mass)) return;
      const s = states[k];
      const ball = body.spec.shape.kind === 'ball';
      const radius = ball && body.spec.shape.kind === 'ball' ? body.spec.shape.radius : 0;
      const points = ball ? [0, 1, 2, 3, 4, 5].map((i): Vec3 => { const a: [number, number, number] = [0, 0, 0]; a[i % 3] = i >= 3 ? -radius : radius; return add(s.position, a); }) : contactPoints(body).map((p) => add(s.position, rotate(s.orientation, p)));
      const push: [number, number, number] = [0, 0, 0];
      for (const p of points)
        for (let axis = 0; axis < 3; axis++) {
          const below = domain.min[axis] - p[axis];
          const above = p[axis] - domain.max[axis];
          const n: [number, number, number] = [0, 0, 0];
          if (below > 0) {
            n[axis] = 1;
            push[axis] = Math.max(push[axis], below);
          } else if (above > 0) {
            n[axis] = -1;
            push[axis] = Math.min(push[axis], -above);
          } else continue;
          wallImpulse(body, s, p, n);
        }
      s.position = add(s.position, push);
    });
}

const FRICTION_COEFFICIENT = 0.4;

function wallImpulse(body: BoundaryBody, s: BodyState, p: Vec3, n: Vec3): void {
  const r = sub(p, s.position);
  const inverseInertia = (w: Vec3): Vec3 => {
    const local = rotate(conjugate(s.orientation), w);
    return rotate(s.orientation, [local[0] / body.inertia[0], local[1] / body.inertia[1], local[2] / body.inertia[2]]);
  };
  const omega = inverseInertia(s.angularMomentum);
  const vRel = add(s.velocity, cross(omega, r));
  const kSum = 1 / body.mass + dot(n, cross(inverseInertia(cross(r, n)), r));
  const vn = dot(vRel, n);
  if (vn >= 0 || kSum <= 0) return;
  const j = -vn / kSum;
  let impulse = scale(n, j);
  const tangent = sub(vRel, scale(n, vn));
  const slip = Math.hypot(...tangent);
  if (slip > 1e-6) impulse = sub(impulse, scale(tangent, Math.min(slip / kSum, FRICTION_COEFFICIENT * j) / slip));
  s.velocity = add(s.velocity, scale(impulse, 1 / body.mass));
  s.angularMomentum = add(s.angularMomentum, cross(r, impulse));
}

/** Whether x lies deeper than `margin` inside any body (the count body-contact.wgsl keeps has margin 0). */
export function insideAnyBody(x: Vec3, bodies: readonly BoundaryBody[], states: readonly BodyState[], margin = 0): boolean {
  return bodies.some((body, k) => signedDistance(body.spec.shape, rotate(conjugate(states[k].orientation), sub(x, states[k].position))) < -margin);
}
