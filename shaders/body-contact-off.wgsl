// The fluid's contact with bodies in a pass compiled without bodies: none.

fn bodyContact(x: vec3f, v: vec3f) -> WallContact {
  return WallContact(x, v);
}

fn bodyProjection(x: vec3f, dt: f32) -> vec3f {
  return x;
}
