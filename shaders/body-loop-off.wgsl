// The boundary loop of a pass compiled without bodies (BODIES = false): no body table is declared
// or bound, so a scene without bodies carries neither their data nor their code.

struct BoundaryNeighbour {
  d: vec3f,
  r2: f32,
  v: vec3f,
  volume: f32,
}

fn forEachBoundaryNeighbour(sums: ptr<function, BoundarySums>, me: Particle, x: vec3f) {}
