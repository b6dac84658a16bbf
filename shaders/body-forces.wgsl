// The fluid's force on each boundary particle b (Akinci et al. 2012, eq. 10 and 13): the reverse of
// what b did to each fluid neighbour i this step, gathered per boundary particle (WGSL has no float
// atomics to scatter with):
//   F_b = Σ_i m Ψ_b c_i ∇W(x_i − x_b)  −  Σ_i m (μ/ρ_i) V_b (v_b − v_i) ∇²W_visc(r_ib)
// with c_i the pressure coefficient of the solver (the acceleration it gave i from b was
// −Ψ_b c_i ∇W_ib): WCSPH (p_i + p_b)/(2ρ_i²) with p_b carried on along gravity (boundaryPressure,
// common.wgsl; spiky gradient), DFSPH the stiffness the step's two solves
// applied, (S_div + S_dens)/dt (cubic), PBF the position correction's pressure p_i/ρ0²
// (p_i = −ρ0 Σλ_i/dt², spiky). The friction is WCSPH's and DFSPH's (PBF smooths with XSPH).
// One thread per boundary particle, over the fluid's grid of this step; body-integrate.wgsl sums them.

override SOLVER: u32 = 0u;        // 0 WCSPH, 1 DFSPH, 2 PBF
override FRICTION: bool = true;
override BODIES: bool = true;     // always: the pass exists only with bodies

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> packedPositions: array<vec4f>;   // sorted (x, 1/ρ)
@group(0) @binding(2) var<storage, read> packedVelocities: array<vec4f>;  // sorted (v, p/(2ρ))
@group(0) @binding(3) var<storage, read> cellStart: array<u32>;
@group(0) @binding(4) var<storage, read_write> state: StepState;
@group(0) @binding(5) var<storage, read> pressureWords: array<f32>;       // the solver's (see coefficientOf)
@group(0) @binding(6) var<storage, read_write> forces: array<vec4f>;      // per boundary particle [N]

// d = x_j − x_b.
fn coefficientOf(j: u32, d: vec3f) -> f32 {
  if (SOLVER == 1u) { return (pressureWords[2u * j] + pressureWords[2u * j + 1u]) / state.dt; }
  if (SOLVER == 2u) { return pressureWords[4u * j + 3u] / (params.restDensity * params.restDensity); }
  let invRho = packedPositions[j].w;
  let p = 2.0 * pressureWords[4u * j + 3u] / invRho;
  return 0.5 * (p + boundaryPressure(p, 1.0 / invRho, d)) * invRho * invRho;
}

// ∇W(r⃗)/r⃗ of the solver's pressure kernel at r².
fn gradientFactor(r2: f32) -> f32 {
  if (SOLVER == 1u) { return cubicGradScale() * cubicPairFactor(r2); }
  let invR = inverseSqrt(r2);
  let w = 1.0 - r2 * invR * params.invH;
  return params.spikyGradScaled * w * w * invR;
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let t = threadIndex(gid, workgroups);
  let count = bodyTable.header.x;
  if (count == 0u) { return; }
  let last = bodyTable.bodies[count - 1u];
  if (t >= last.firstParticle + last.particleCount) { return; }
  var k = 0u;
  while (t >= bodyTable.bodies[k].firstParticle + bodyTable.bodies[k].particleCount) { k++; }
  let body = bodyTable.bodies[k];
  let b = boundaryTexel(t);
  let arm = rotateByQuat(body.orientation, b.xyz);
  let xb = body.position + arm;
  let vb = body.velocity + cross(body.angularVelocity, arm);
  let search = rowSearch(xb);
  let c = search.cell;
  let dims = vec3i(params.gridDims);
  let R = SEARCH_RADIUS;
  var pressure = vec3f(0.0);
  var friction = vec3f(0.0);
  for (var z = max(c.z - R, 0); z <= min(c.z + R, dims.z - 1); z++) {
    let dz2 = slabDistance2(search.q.z, z);
    for (var y = max(c.y - R, 0); y <= min(c.y + R, dims.y - 1); y++) {
      let range = rowRange(search, y, z, dz2);
      for (var j = range.x; j < range.y; j++) {
        let pj = packedPositions[j];
        let d = pj.xyz - xb;
        let r2 = dot(d, d);
        if (r2 >= params.h2 || r2 == 0.0) { continue; }
        pressure += (coefficientOf(j, d) * gradientFactor(r2)) * d;
        if (FRICTION) {
          let w = 1.0 - sqrt(r2) * params.invH;
          friction += (pj.w * params.viscLaplacianScaled * w) * (vb - packedVelocities[j].xyz);
        }
      }
    }
  }
  let psi = params.restDensity * b.w;
  let f = params.mass * psi * pressure - params.mass * params.kinematicViscosity * psi * friction;
  forces[t] = vec4f(f, 0.0);
}
