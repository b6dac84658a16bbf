// The bodies' step (one workgroup): each body's force and torque about its centre summed from its
// boundary particles' (body-forces.wgsl) — per thread, then a workgroup tree — then thread 0 moves
// every body that is not fixed (semi-implicit Euler on linear and angular momentum, the
// orientation turned by ω: src/reference/bodies.ts is the float64 twin):
//   v ← v + dt (F/M + g),  L ← L + dt τ,  ω = R I⁻¹ Rᵀ L,  x ← x + dt v,  q ← q + dt/2 (ω, 0) q
// (and pulled by the grab's spring where the user's push reaches it), and resolves contact with the tank's
// walls and the other bodies by impulses at contact points (the box's corners, edge and face
// centres; the cylinder's rims; the ball's nearest point): the
// normal velocity into the contact is removed (no bounce), Coulomb friction up to μ of that, and
// the deepest overlap pushed out. The new table is written to `bodyStates`, which the host copies
// into the uniform the fluid's passes read (the fluid of the next step sees the bodies moved).

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read_write> state: StepState;
@group(0) @binding(2) var<storage, read> forces: array<vec4f>;
@group(0) @binding(3) var<storage, read_write> bodyStates: BodyTable;

override BODIES: bool = true;     // always: the pass exists only with bodies

const FRICTION_COEFFICIENT: f32 = 0.4;
const CONTACT_ITERATIONS: u32 = 4u;
// The grab's spring [rad/s]: 3 Hz, critically damped; a body follows the cursor within about a third of a second.
const GRAB_OMEGA: f32 = 6.2831853 * 3.0;

var<workgroup> partialForce: array<vec3f, WORKGROUP_SIZE>;
var<workgroup> partialTorque: array<vec3f, WORKGROUP_SIZE>;
var<workgroup> totalForce: array<vec3f, 8>;
var<workgroup> totalTorque: array<vec3f, 8>;

// The world inverse inertia applied to w: R I⁻¹ Rᵀ w.
fn inverseInertiaWorld(body: Body, w: vec3f) -> vec3f {
  let conj = vec4f(-body.orientation.xyz, body.orientation.w);
  return rotateByQuat(body.orientation, body.inverseInertia * rotateByQuat(conj, w));
}

fn spinQuat(q: vec4f, omega: vec3f, dt: f32) -> vec4f {
  let a = 0.5 * dt * omega;
  let next = q + vec4f(a * q.w + cross(a, q.xyz), -dot(a, q.xyz));
  return normalize(next);
}

// Body-frame contact point i of a box (the 3 × 3 × 3 lattice of its surface: 26) or a cylinder
// (three rings of 12 and the caps' centres: 38).
fn contactPointCount(body: Body) -> u32 {
  if (body.shape == 0u) { return 26u; }
  if (body.shape == 2u) { return 38u; }
  return 0u;
}

fn contactPoint(body: Body, i: u32) -> vec3f {
  if (body.shape == 0u) {
    let n = select(i, i + 1u, i >= 13u);  // skip the centre (13)
    return body.size * (vec3f(f32(n % 3u), f32((n / 3u) % 3u), f32(n / 9u)) - vec3f(1.0));
  }
  if (i >= 36u) { return vec3f(0.0, select(-body.size.y, body.size.y, i == 37u), 0.0); }
  let phi = 6.2831853 * f32(i % 12u) / 12.0;
  let y = body.size.y * (f32(i / 12u) - 1.0);
  return vec3f(body.size.x * cos(phi), y, body.size.x * sin(phi));
}

// The impulse that stops body a's point p (world) moving into n (which points out of what it
// touches, towards a), with friction; body b is what it touches (none: a wall). Returns whether it acted.
fn resolveContact(bodies: ptr<function, array<Body, 8>>, a: u32, b: u32, p: vec3f, n: vec3f) -> bool {
  let A = (*bodies)[a];
  let rA = p - A.position;
  var vRel = A.velocity + cross(A.angularVelocity, rA);
  var kSum = A.inverseMass + dot(n, cross(inverseInertiaWorld(A, cross(rA, n)), rA));
  var rB = vec3f(0.0);
  if (b < 8u) {
    let B = (*bodies)[b];
    rB = p - B.position;
    vRel -= B.velocity + cross(B.angularVelocity, rB);
    kSum += B.inverseMass + dot(n, cross(inverseInertiaWorld(B, cross(rB, n)), rB));
  }
  let vn = dot(vRel, n);
  if (vn >= 0.0 || kSum <= 0.0) { return false; }
  let j = -vn / kSum;
  var impulse = j * n;
  let tangent = vRel - vn * n;
  let slip = length(tangent);
  if (slip > 1e-6) { impulse -= min(slip / kSum, FRICTION_COEFFICIENT * j) * (tangent / slip); }
  (*bodies)[a].velocity += A.inverseMass * impulse;
  (*bodies)[a].angularMomentum += cross(rA, impulse);
  (*bodies)[a].angularVelocity = inverseInertiaWorld((*bodies)[a], (*bodies)[a].angularMomentum);
  if (b < 8u) {
    let B = (*bodies)[b];
    (*bodies)[b].velocity -= B.inverseMass * impulse;
    (*bodies)[b].angularMomentum -= cross(rB, impulse);
    (*bodies)[b].angularVelocity = inverseInertiaWorld((*bodies)[b], (*bodies)[b].angularMomentum);
  }
  return true;
}

// The overlap of body a with the walls (the deepest point outside the tank along each axis) and
// with body b, resolved by impulses, then pushed out.
fn wallContacts(bodies: ptr<function, array<Body, 8>>, a: u32) {
  var push = vec3f(0.0);
  let A = (*bodies)[a];
  let points = select(contactPointCount(A), 6u, A.shape == 1u);
  for (var i = 0u; i < points; i++) {
    var p: vec3f;
    if (A.shape == 1u) {
      var axis = vec3f(0.0);
      axis[i % 3u] = select(1.0, -1.0, i >= 3u);
      p = A.position + A.size.x * axis;
    } else {
      p = A.position + rotateByQuat(A.orientation, contactPoint(A, i));
    }
    let below = params.domainMin - p;
    let above = p - params.domainMax;
    for (var axis = 0u; axis < 3u; axis++) {
      var n = vec3f(0.0);
      if (below[axis] > 0.0) {
        n[axis] = 1.0;
        push[axis] = max(push[axis], below[axis]);
      } else if (above[axis] > 0.0) {
        n[axis] = -1.0;
        push[axis] = min(push[axis], -above[axis]);
      } else { continue; }
      if (resolveContact(bodies, a, 8u, p, n)) { (*bodies)[a].contacts += 1u; }
    }
  }
  (*bodies)[a].position += push;
}

fn bodyContacts(bodies: ptr<function, array<Body, 8>>, a: u32, b: u32) {
  let A = (*bodies)[a];
  let B = (*bodies)[b];
  // Beyond the sum of their bounding spheres they cannot touch.
  if (length(A.position - B.position) > length(A.size) + length(B.size)) { return; }
  var deepest = 0.0;
  var deepestNormal = vec3f(0.0);
  let points = select(contactPointCount(A), 1u, A.shape == 1u);
  for (var i = 0u; i < points; i++) {
    var p: vec3f;
    if (A.shape == 1u) {
      // The ball's point nearest to b: its centre moved towards b by its radius.
      let local = toBodyFrame(B, A.position);
      p = A.position - A.size.x * rotateByQuat(B.orientation, shapeNormal(B, local));
    } else {
      p = A.position + rotateByQuat(A.orientation, contactPoint(A, i));
    }
    let local = toBodyFrame(B, p);
    let d = shapeDistance(B, local);
    if (d >= 0.0) { continue; }
    let n = rotateByQuat(B.orientation, shapeNormal(B, local));
    if (resolveContact(bodies, a, b, p, n)) { (*bodies)[a].contacts += 1u; }
    if (-d > deepest) {
      deepest = -d;
      deepestNormal = n;
    }
  }
  // Pushed apart by the deepest overlap, shared by their inverse masses.
  let wA = A.inverseMass;
  let wB = B.inverseMass;
  if (deepest > 0.0 && wA + wB > 0.0) {
    (*bodies)[a].position += deepestNormal * (deepest * wA / (wA + wB));
    (*bodies)[b].position -= deepestNormal * (deepest * wB / (wA + wB));
  }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(local_invocation_index) lid: u32) {
  let count = bodyTable.header.x;
  for (var k = 0u; k < count; k++) {
    let body = bodyTable.bodies[k];
    var f = vec3f(0.0);
    var torque = vec3f(0.0);
    for (var t = body.firstParticle + lid; t < body.firstParticle + body.particleCount; t += WORKGROUP_SIZE) {
      let fb = forces[t].xyz;
      f += fb;
      torque += cross(rotateByQuat(body.orientation, boundaryTexel(t).xyz), fb);
    }
    partialForce[lid] = f;
    partialTorque[lid] = torque;
    workgroupBarrier();
    for (var s = WORKGROUP_SIZE / 2u; s > 0u; s >>= 1u) {
      if (lid < s) {
        partialForce[lid] += partialForce[lid + s];
        partialTorque[lid] += partialTorque[lid + s];
      }
      workgroupBarrier();
    }
    if (lid == 0u) {
      totalForce[k] = partialForce[0];
      totalTorque[k] = partialTorque[0];
    }
    workgroupBarrier();
  }
  if (lid != 0u) { return; }
  let dt = state.dt;
  var bodies = bodyTable.bodies;
  for (var k = 0u; k < count; k++) {
    // The momentum the fluid's put-backs gave it this step (body-contact.wgsl), taken and cleared.
    var impulse = vec3f(0.0);
    var angularImpulse = vec3f(0.0);
    for (var a = 0u; a < 3u; a++) {
      impulse[a] = f32(atomicExchange(&state.bodyImpulses[6u * k + a], 0)) * IMPULSE_QUANTUM * params.mass;
      angularImpulse[a] = f32(atomicExchange(&state.bodyImpulses[6u * k + 3u + a], 0)) * ANGULAR_QUANTUM * params.mass;
    }
    bodies[k].force = totalForce[k];
    bodies[k].torque = totalTorque[k];
    bodies[k].contacts = 0u;
    if (bodies[k].inverseMass == 0.0) { continue; }
    bodies[k].velocity += dt * (totalForce[k] * bodies[k].inverseMass + params.gravity) + impulse * bodies[k].inverseMass;
    bodies[k].angularMomentum += dt * totalTorque[k] + angularImpulse;
    // The user's push grabs a body whose surface lies within its radius of the cursor: a critically
    // damped spring, a = ω² (x_c − x_a) + 2ω (v_c − v_a), pulls the body's point nearest the cursor
    // (x_a, moving at v_a = v + ω_b × r) onto it, capped at 5 g, and acts at that point, so a plank
    // held by its end swings. Explicit steps hold it while ω dt < 2 (ω dt ≈ 0.1 at dt = 5 ms).
    if (params.interactionStrength > 0.0) {
      let local = toBodyFrame(bodies[k], params.interactionPoint);
      let reach = shapeDistance(bodies[k], local);
      if (reach < params.interactionRadius) {
        let nearest = local - max(reach, 0.0) * shapeNormal(bodies[k], local);
        let arm = rotateByQuat(bodies[k].orientation, nearest);
        let pointVelocity = bodies[k].velocity + cross(bodies[k].angularVelocity, arm);
        let pull = GRAB_OMEGA * GRAB_OMEGA * (params.interactionPoint - bodies[k].position - arm) + 2.0 * GRAB_OMEGA * (params.interactionVelocity - pointVelocity);
        let cap = 5.0 * max(length(params.gravity), 9.81);
        let a = pull * min(1.0, cap / max(length(pull), 1e-9));
        bodies[k].velocity += dt * a;
        bodies[k].angularMomentum += dt * cross(arm, a / bodies[k].inverseMass);
      }
    }
    bodies[k].angularVelocity = inverseInertiaWorld(bodies[k], bodies[k].angularMomentum);
    bodies[k].position += dt * bodies[k].velocity;
    bodies[k].orientation = spinQuat(bodies[k].orientation, bodies[k].angularVelocity, dt);
    bodies[k].angularVelocity = inverseInertiaWorld(bodies[k], bodies[k].angularMomentum);
  }
  for (var iteration = 0u; iteration < CONTACT_ITERATIONS; iteration++) {
    for (var a = 0u; a < count; a++) {
      if (bodies[a].inverseMass == 0.0) { continue; }
      wallContacts(&bodies, a);
      for (var b = 0u; b < count; b++) {
        if (b != a) { bodyContacts(&bodies, a, b); }
      }
    }
  }
  bodyStates.header = bodyTable.header;
  bodyStates.bodies = bodies;
}
