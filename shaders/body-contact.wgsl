// After bodies.wgsl and wall-contact.wgsl, in the passes that move fluid particles (wallContact calls it).

// The last resort of the no-penetration condition (the boundary particles' pressure is the first):
// a fluid centre that a step left inside a body is put back on its surface, its velocity into the
// body relative to the body's surface removed, and counted (StepState.insideBodies). The momentum
// the fluid loses so goes to the body: m Δv and (x − c) × m Δv are added, in fixed point (WGSL has
// no float atomics, and these few impulses arrive from any particle), to the body's slots of
// StepState.bodyImpulses, which body-integrate.wgsl applies and clears. Without it a splash that
// reaches a body's surface would carry momentum out of the system (2.6 % over 0.5 s, measured).
// (IMPULSE_QUANTUM and ANGULAR_QUANTUM: body-shapes.wgsl.)

fn addImpulse(slot: u32, value: f32, quantum: f32) {
  // Clamped well inside i32: a wild particle cannot wrap a body's sum.
  atomicAdd(&state.bodyImpulses[slot], i32(clamp(round(value / quantum), -1e8, 1e8)));
}

// Body k takes the velocity change −dv of a fluid particle at x (per unit mass).
fn giveToBody(k: u32, x: vec3f, dv: vec3f) {
  let arm = cross(x - bodyTable.bodies[k].position, dv);
  for (var a = 0u; a < 3u; a++) {
    addImpulse(6u * k + a, dv[a], IMPULSE_QUANTUM);
    addImpulse(6u * k + 3u + a, arm[a], ANGULAR_QUANTUM);
  }
}

// PBF's form (pbf-correct.wgsl): the position put back on the surface; the velocity that follows
// from the positions gains the push over dt, which the body gives.
fn bodyProjection(x: vec3f, dt: f32) -> vec3f {
  var out = x;
  for (var k = 0u; k < bodyTable.header.x; k++) {
    let body = bodyTable.bodies[k];
    let local = toBodyFrame(body, out);
    let d = shapeDistance(body, local);
    if (d >= 0.0) { continue; }
    atomicAdd(&state.insideBodies, 1u);
    let n = rotateByQuat(body.orientation, shapeNormal(body, local));
    out -= d * n;
    giveToBody(k, out, (d / dt) * n);
  }
  return out;
}

fn bodyContact(x: vec3f, v: vec3f) -> WallContact {
  var out = WallContact(x, v);
  for (var k = 0u; k < bodyTable.header.x; k++) {
    let body = bodyTable.bodies[k];
    let local = toBodyFrame(body, out.x);
    let d = shapeDistance(body, local);
    if (d >= 0.0) { continue; }
    atomicAdd(&state.insideBodies, 1u);
    let n = rotateByQuat(body.orientation, shapeNormal(body, local));
    out.x -= d * n;
    let surface = body.velocity + cross(body.angularVelocity, out.x - body.position);
    let into = dot(out.v - surface, n);
    if (into < 0.0) {
      out.v -= into * n;
      // The body takes what the fluid particle gained: −Δv = into · n, per unit mass.
      giveToBody(k, out.x, into * n);
    }
  }
  return out;
}
