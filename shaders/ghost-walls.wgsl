// Ghost walls (src/physics/walls.ts): the density D(d) and pressure gradient F(d) of a ghost
// lattice behind a wall at distance d, tabulated over [d0, h] (d0 = s/2; 0 with DFSPH) in 64 samples, and the
// quadrant terms Q(d1, d2) that inclusion–exclusion subtracts where two walls meet (64 × 64, row
// d1). Closer than d0, D is held at D(d0) and the force is zero. Included (with its bind group 1)
// only in the variants compiled with GHOST_WALLS; the others include ghost-walls-off.wgsl.

// Host layout: WALL_TABLE in src/sim/uniforms.ts, reflected from this declaration.
struct WallTable {
  range: vec4f,                         // x: d0 [m], y: 1/(h − d0) [1/m]
  density: array<vec4f, 16>,            // D [1/m³], four samples to an element
  force: array<vec4f, 16>,              // F [1/m⁴]
  quadrantDensity: array<vec4f, 1024>,  // Q_D(d1, d2) [1/m³]
  quadrantForce: array<vec4f, 1024>,    // Q_F(d1, d2) along the first wall's normal [1/m⁴]
}

@group(1) @binding(0) var<uniform> walls: WallTable;

const WALL_SAMPLES: u32 = 64u;

// Table lookups by index (WGSL passes arrays by value, so no generic "table" parameter).
fn density1(i: u32) -> f32 { return walls.density[i / 4u][i % 4u]; }
fn force1(i: u32) -> f32 { return walls.force[i / 4u][i % 4u]; }
fn densityQ(i: u32) -> f32 { return walls.quadrantDensity[i / 4u][i % 4u]; }
fn forceQ(i: u32) -> f32 { return walls.quadrantForce[i / 4u][i % 4u]; }

// Position of d in the table: the sample below and the fraction to the next.
fn tablePosition(d: f32) -> vec2f {
  let x = clamp((d - walls.range.x) * walls.range.y, 0.0, 1.0) * f32(WALL_SAMPLES - 1u);
  let i = min(floor(x), f32(WALL_SAMPLES - 2u));
  return vec2f(i, x - i);
}

// 1 where the ghosts push (d ≥ d0), else 0.
fn pushes(d: f32) -> f32 {
  return select(0.0, 1.0, d >= walls.range.x);
}

// (D(d), F(d)), zero beyond h.
fn wallSample(d: f32) -> vec2f {
  if (d >= params.h) { return vec2f(0.0); }
  let t = tablePosition(d);
  let i = u32(t.x);
  return vec2f(mix(density1(i), density1(i + 1u), t.y), mix(force1(i), force1(i + 1u), t.y) * pushes(d));
}

// (Q_D(d1, d2), Q_F(d1, d2), Q_F(d2, d1)), bilinear, zero when either wall is beyond h.
fn quadrantSample(d1: f32, d2: f32) -> vec3f {
  if (d1 >= params.h || d2 >= params.h) { return vec3f(0.0); }
  let a = tablePosition(d1);
  let b = tablePosition(d2);
  let i = u32(a.x);
  let j = u32(b.x);
  let n = WALL_SAMPLES;
  let w = vec4f((1.0 - a.y) * (1.0 - b.y), (1.0 - a.y) * b.y, a.y * (1.0 - b.y), a.y * b.y);
  let qd = vec4f(densityQ(i * n + j), densityQ(i * n + j + 1u), densityQ((i + 1u) * n + j), densityQ((i + 1u) * n + j + 1u));
  let qf1 = vec4f(forceQ(i * n + j), forceQ(i * n + j + 1u), forceQ((i + 1u) * n + j), forceQ((i + 1u) * n + j + 1u));
  // Q_F(d2, d1): the same samples read transposed.
  let qf2 = vec4f(forceQ(j * n + i), forceQ((j + 1u) * n + i), forceQ(j * n + i + 1u), forceQ((j + 1u) * n + i + 1u));
  return vec3f(dot(qd, w), dot(qf1, w) * pushes(d1), dot(qf2, w) * pushes(d2));
}

// The ghosts' density sum (multiply by m) and pressure-gradient sum (multiply by −m p_i/ρ_i²)
// for a particle at p, with the x = min wall at xMin: six walls, minus the twelve edges' quadrants.
struct GhostTerms {
  density: f32,
  force: vec3f,
}

fn ghostTerms(p: vec3f, xMin: f32) -> GhostTerms {
  let low = vec3f(xMin, params.domainMin.y, params.domainMin.z);
  let dLow = p - low;
  let dHigh = params.domainMax - p;
  // A tank at least 2h wide along an axis has at most one of its two walls there within h of a
  // particle, the nearer: three wall samples and three edges instead of six and twelve. The same
  // sum (the others are zero beyond h), at a quarter of the table reads, which dominate this
  // function's cost. The condition is uniform: every invocation takes the same branch.
  if (all(params.domainMax - low >= vec3f(2.0 * params.h))) {
    let upper = dHigh < dLow;
    let d = select(dLow, dHigh, upper);
    let inward = select(vec3f(1.0), vec3f(-1.0), upper);
    var out = GhostTerms(0.0, vec3f(0.0));
    for (var a = 0u; a < 3u; a++) {
      let w = wallSample(d[a]);
      out.density += w.x;
      out.force[a] += inward[a] * w.y;
    }
    for (var a = 0u; a < 2u; a++) {
      for (var b = a + 1u; b < 3u; b++) {
        let q = quadrantSample(d[a], d[b]);
        out.density -= q.x;
        out.force[a] -= q.y * inward[a];
        out.force[b] -= q.z * inward[b];
      }
    }
    return out;
  }
  return everyWallTerms(dLow, dHigh);
}

// ghostTerms for a tank narrower than 2h along some axis: all six walls and twelve edges.
fn everyWallTerms(dLow: vec3f, dHigh: vec3f) -> GhostTerms {
  var out = GhostTerms(0.0, vec3f(0.0));
  for (var a = 0u; a < 3u; a++) {
    let lo = wallSample(dLow[a]);
    let hi = wallSample(dHigh[a]);
    out.density += lo.x + hi.x;
    out.force[a] += lo.y - hi.y;  // inward normal +1 at the low wall, −1 at the high one
  }
  for (var a = 0u; a < 2u; a++) {
    for (var b = a + 1u; b < 3u; b++) {
      for (var s = 0u; s < 4u; s++) {
        let upperA = (s & 1u) != 0u;
        let upperB = (s & 2u) != 0u;
        let da = select(dLow[a], dHigh[a], upperA);
        let db = select(dLow[b], dHigh[b], upperB);
        let q = quadrantSample(da, db);
        out.density -= q.x;
        out.force[a] -= q.y * select(1.0, -1.0, upperA);
        out.force[b] -= q.z * select(1.0, -1.0, upperB);
      }
    }
  }
  return out;
}
