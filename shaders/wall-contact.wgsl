// Shared by the passes that move particles (forces, dfsph-integrate, pbf-correct) and DFSPH's error pass, which
// declare `state` and the PISTON override. The box walls of src/reference/sph.ts (applyWalls), axis by axis (which
// handles edges and corners): a centre closer than s/2 to a face is put back at s/2 and its normal
// velocity relative to the wall reflected with restitution e. The piston is where it will be at the
// end of this step. Particles that got further than h out of the box are counted (an exploding run
// shows there first).

struct WallContact {
  x: vec3f,
  v: vec3f,
}

// The box the walls keep centres in at the end of a step of dt, and the walls' velocity.
struct WallBox {
  low: vec3f,
  high: vec3f,
  wallVelocity: vec3f,
}

fn wallBox(dt: f32) -> WallBox {
  var box = WallBox(params.domainMin + vec3f(params.wallInset), params.domainMax - vec3f(params.wallInset), vec3f(0.0));
  if (PISTON) {
    let t = state.pistonTime + dt;
    box.low.x = pistonPosition(t) + params.wallInset;
    box.wallVelocity.x = pistonVelocity(t);
  }
  return box;
}

// The velocity a step of dt moves a centre at x with, once the walls have put it back in the box:
// v, or where x + dt v leaves the box the velocity that reaches its face. DFSPH's density rate uses
// it (dfsph-error.wgsl), so that the solve predicts the density the clamped positions will have.
// The piston's advance is a velocity too: a face that overtakes x in the step pushes it.
fn wallClampedVelocity(x: vec3f, v: vec3f, dt: f32) -> vec3f {
  let box = wallBox(dt);
  return clamp(v, (box.low - x) / dt, (box.high - x) / dt);
}

fn wallContact(x: vec3f, v: vec3f, dt: f32) -> WallContact {
  let box = wallBox(dt);
  let low = box.low;
  let high = box.high;
  let wallVelocity = box.wallVelocity;
  let below = x < low;
  let above = x > high;
  var out = select(v, wallVelocity - params.restitution * (v - wallVelocity), below & (v < wallVelocity));
  out = select(out, -params.restitution * out, above & (out > vec3f(0.0)));
  let inside = clamp(x, low, high);
  if (any(abs(x - inside) > vec3f(params.h))) { atomicAdd(&state.escaped, 1u); }
  // Bodies in the water (body-contact.wgsl; a stub without them).
  return bodyContact(inside, out);
}
