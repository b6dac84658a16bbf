// The ghost-wall terms of a pass compiled without them (GHOST_WALLS = false): no wall table is
// declared or bound, so a scene with plain reflecting walls carries neither its buffer nor its code.

struct GhostTerms {
  density: f32,
  force: vec3f,
}

fn ghostTerms(p: vec3f, xMin: f32) -> GhostTerms {
  return GhostTerms(0.0, vec3f(0.0));
}
