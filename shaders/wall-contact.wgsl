// Shared by the passes that move particles (forces, dfsph-integrate), which declare `state` and
// the PISTON override. The box walls of src/reference/sph.ts (applyWalls), axis by axis (which
// handles edges and corners): a centre closer than s/2 to a face is put back at s/2 and its normal
// velocity relative to the wall reflected with restitution e. The piston is where it will be at the
// end of this step. Particles that got further than h out of the box are counted (an exploding run
// shows there first).

struct WallContact {
  x: vec3f,
  v: vec3f,
}

fn wallContact(x: vec3f, v: vec3f, dt: f32) -> WallContact {
  var low = params.domainMin + vec3f(params.wallInset);
  let high = params.domainMax - vec3f(params.wallInset);
  var wallVelocity = vec3f(0.0);
  if (PISTON) {
    let t = state.pistonTime + dt;
    low.x = pistonPosition(t) + params.wallInset;
    wallVelocity.x = pistonVelocity(t);
  }
  let below = x < low;
  let above = x > high;
  var out = select(v, wallVelocity - params.restitution * (v - wallVelocity), below & (v < wallVelocity));
  out = select(out, -params.restitution * out, above & (out > vec3f(0.0)));
  let inside = clamp(x, low, high);
  if (any(abs(x - inside) > vec3f(params.h))) { atomicAdd(&state.escaped, 1u); }
  return WallContact(inside, out);
}
