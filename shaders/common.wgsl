// Shared by the SPH passes: the parameter struct, the kernels, the grid mapping (after dispatch.wgsl).
// Each pass file declares `@group(0) @binding(0) var<uniform> params: SimParams;` itself; the
// functions below read it (WGSL module-scope names may be used before their declaration).

// Host layout: SIM_PARAMS in src/sim/uniforms.ts (reflected from this declaration).
struct SimParams {
  gridOrigin: vec3f,
  cellSize: f32,
  gridDims: vec3u,
  cellCount: u32,
  domainMin: vec3f,
  particleCount: u32,
  domainMax: vec3f,
  h: f32,
  gravity: vec3f,
  h2: f32,
  invH: f32,
  mass: f32,
  restDensity: f32,
  stiffness: f32,
  restPressure: f32,
  maxDt: f32,               // fixed stepping: every step's dt; adaptive: the largest dt allowed
  restitution: f32,
  // The kernels in terms of q = r/h, which keeps float32 away from h⁹ ≈ 1e-20 (see kernelsForGpu).
  poly6Scaled: f32,         // 315 / (64 π h³):   W(r)   = poly6Scaled · (1 − q²)³
  spikyGradScaled: f32,     // −45 / (π h⁴):      ∇W(r⃗)  = spikyGradScaled · (1 − q)² · r⃗/r
  viscLaplacianScaled: f32, // 45 / (π h⁵):       ∇²W(r) = viscLaplacianScaled · (1 − q)
  minPressure: f32,         // 0 when negative pressure is clamped, else −FLT_MAX
  // The user's push (src/reference/push.ts is its float64 form): particles within interactionRadius of the point are
  // pulled towards the cursor's velocity, a = strength · (1 − r/R)² · (u − v).
  interactionPoint: vec3f,
  interactionRadius: f32,
  interactionVelocity: vec3f,
  interactionStrength: f32,
  // Piston wave maker on the x = min wall: x_w(t) = min + A (1 − cos ωt)/2.
  pistonAmplitude: f32,
  pistonOmega: f32,
  soundSpeed: f32,          // c = √k, of the equation of state (adaptive dt)
  kinematicViscosity: f32,  // ν = μ/ρ0 (adaptive dt)
  wallInset: f32,           // walls keep particle centres this far from the tank's faces (s/2)
  neighbourStride: u32,     // u32s per particle in the neighbour list: a count, then up to stride − 1 indices
  cubicScaled: f32,         // 8 / (π h³):        W(r)   = cubicScaled · cubicShape(q)   (DFSPH)
}

// Simulation state that lives on the GPU between steps (written by the step's own passes, read
// back asynchronously by the host; never waited for inside a step). Host layout: STEP_STATE.
struct StepState {
  dt: f32,                 // the dt of the next step
  time: f32,               // simulated time [s], a compensated (Kahan) sum of the steps' dt
  timeCompensation: f32,
  pistonTime: f32,         // time modulo the piston's period [s]
  steps: u32,
  escaped: atomic<u32>,    // particles found more than h outside the box and put back
  nonFinite: u32,          // set when a step produced a NaN or Inf speed or acceleration
  limitedBy: u32,          // which limit set dt: 0 sound, 1 viscosity, 2 force, 3 maximum, 4 minimum
  // DFSPH (shaders/dfsph-check.wgsl): corrections each solve applied in the last step, the mean
  // error it ended at, the corrections summed over all steps, and the steps whose solve the
  // iteration limit stopped above its tolerance (zero with WCSPH).
  divergenceIterations: u32,
  densityIterations: u32,
  divergenceError: f32,
  densityError: f32,
  divergenceIterationsTotal: u32,
  densityIterationsTotal: u32,
  divergenceUnconverged: u32,
  densityUnconverged: u32,
  insideBodies: atomic<u32>, // fluid centres a step left inside a body and put back (body-contact.wgsl)
  // The momentum those put-backs took from the fluid, per body (linear xyz, angular xyz; 8 bodies),
  // in fixed point for the atomics (body-contact.wgsl), handed to the bodies by body-integrate.wgsl.
  bodyImpulses: array<atomic<i32>, 48>,
}

// Position and velocity of the x = min wall at time t (the piston; PISTON passes only).
fn pistonPosition(t: f32) -> f32 {
  return params.domainMin.x + params.pistonAmplitude * 0.5 * (1.0 - cos(params.pistonOmega * t));
}

fn pistonVelocity(t: f32) -> f32 {
  return params.pistonAmplitude * 0.5 * params.pistonOmega * sin(params.pistonOmega * t);
}

// The user's push at a particle at x moving with v (src/reference/push.ts):
// a = strength · (1 − r/R)² · (u − v) within R of the point, else 0.
fn pushAcceleration(x: vec3f, v: vec3f) -> vec3f {
  let toPoint = length(x - params.interactionPoint);
  let falloff = max(1.0 - toPoint / params.interactionRadius, 0.0);
  return params.interactionStrength * falloff * falloff * (params.interactionVelocity - v);
}

fn cellCoords(p: vec3f) -> vec3i {
  let c = vec3i(floor((p - params.gridOrigin) / params.cellSize));
  return clamp(c, vec3i(0), vec3i(params.gridDims) - vec3i(1));
}

fn cellIndex(c: vec3i) -> u32 {
  let d = params.gridDims;
  return u32(c.x) + d.x * (u32(c.y) + d.y * u32(c.z));
}

// Voxels searched on each side of a particle's own: the grid's voxels per h (CELLS_PER_H in
// src/sim/constants.ts). With voxels of h/2, the 5 voxels x−2 .. x+2 of a row are contiguous.
override SEARCH_RADIUS: i32 = 1;


// Finite unless all exponent bits are set (±Inf, NaN). A bit test, because a compiler may assume
// float arithmetic has no NaN and fold x == x to true.
fn finite(x: f32) -> bool {
  return (bitcast<u32>(x) & 0x7f800000u) != 0x7f800000u;
}

// Equation of state p = p0 + k(ρ − ρ0) (Harada et al. 2007), floored at minPressure.
fn pressureOf(rho: f32) -> f32 {
  return max(params.restPressure + params.stiffness * (rho - params.restDensity), params.minPressure);
}

// WCSPH's pressure of a body's boundary particle b seen by fluid particle i (d = x_i − x_b):
// particle i's carried on along gravity, p_b = max(p_i + 2ρ_i g·(x_b − x_i), p_min)
// (force-terms.wgsl says why; body-forces.wgsl uses the same).
fn boundaryPressure(pI: f32, rhoI: f32, d: vec3f) -> f32 {
  return max(pI - 2.0 * rhoI * dot(params.gravity, d), params.minPressure);
}

// poly6Shape and cubicShape, the kernels' shapes in q = r/h: shaders/kernel-shapes.wgsl, compiled
// after this file (and shared with the render's density slice).

// ∇W_cubic(r⃗) = cubicGradScale() · cubicPairFactor(r2) · r⃗ for 0 < r2 < h²: the factor is
// 6 · cubicScaled / h = 48/(π h⁴), the pair factor (3q² − 2q)/r for q ≤ 1/2, −(1 − q)²/r beyond.
fn cubicGradScale() -> f32 {
  return 6.0 * params.cubicScaled * params.invH;
}

fn cubicPairFactor(r2: f32) -> f32 {
  let invR = inverseSqrt(r2);
  let q = r2 * invR * params.invH;
  if (q <= 0.5) { return (3.0 * q - 2.0) * q * invR; }
  let w = 1.0 - q;
  return -w * w * invR;
}
