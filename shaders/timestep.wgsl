// End of a step: advance the GPU-side clock and, with ADAPTIVE, choose the next dt from parallel
// max-reductions (src/physics/timestep.ts has the same formula and the factors' sources):
//   dt = min(λc h/(c + |v|max), λν h²/ν, λf √(h/|a|max)),  within [MIN_DT, maxDt]
//   reducePartials: each thread reduces CHUNK particles (|v| from velocity.xyz, |a| from .w; DFSPH's
//                   |a| is that of the external accelerations, gravity and the push, from the state:
//                   src/physics/timestep.ts, DFSPH_FORCE_FACTOR — velocity.w keeps its non-pressure
//                   terms' for the acceleration colour);
//   advance:        one thread reduces the partials, writes the next dt, advances the time.
// Nothing is read back for this: the next step reads dt from StepState.

override ADAPTIVE: bool = false;
override PISTON: bool = false;
override DFSPH: bool = false;
override PBF: bool = false;
override CHUNK: u32 = 256u;

// λc, λν, λf and the floor of dt: set from src/physics/timestep.ts (the one definition).
override CFL_FACTOR: f32;
override PBF_CFL_FACTOR: f32;     // λc of PBF's CFL guard (src/physics/pbf.ts)
override VISCOUS_FACTOR: f32;
override FORCE_FACTOR: f32;
override DFSPH_FORCE_FACTOR: f32;  // λf of DFSPH (forceFactor in src/physics/timestep.ts)
override PBF_FORCE_FACTOR: f32;    // … and of PBF
override MIN_DT: f32;

struct StepPartial {
  maxSpeed: f32,
  maxAcceleration: f32,
  nonFinite: u32,
  _pad: u32,
}

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> velocities: array<vec4f>;
@group(0) @binding(2) var<storage, read_write> partials: array<StepPartial>;
@group(0) @binding(3) var<storage, read_write> state: StepState;
@group(0) @binding(4) var<storage, read> positions: array<vec4f>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn reducePartials(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let t = threadIndex(gid, workgroups);
  let begin = t * CHUNK;
  if (begin >= params.particleCount) { return; }
  var out = StepPartial(0.0, 0.0, 0u, 0u);
  for (var i = begin; i < min(begin + CHUNK, params.particleCount); i++) {
    let v = velocities[i];
    let speed = length(v.xyz);
    if (!finite(speed) || !finite(v.w)) {
      out.nonFinite += 1u;
      continue;
    }
    out.maxSpeed = max(out.maxSpeed, speed);
    var a = v.w;
    if (DFSPH) { a = length(params.gravity + pushAcceleration(positions[i].xyz, v.xyz)); }
    out.maxAcceleration = max(out.maxAcceleration, a);
  }
  partials[t] = out;
}

@compute @workgroup_size(1)
fn advance() {
  let dt = state.dt;
  // Kahan summation keeps the clock exact to ~1e-7 relative however many steps are added.
  let y = dt - state.timeCompensation;
  let t = state.time + y;
  state.timeCompensation = (t - state.time) - y;
  state.time = t;
  state.steps += 1u;
  if (PISTON) {
    let period = 6.283185307 / params.pistonOmega;
    var phase = state.pistonTime + dt;
    if (phase >= period) { phase -= period; }
    state.pistonTime = phase;
  }
  if (ADAPTIVE) {
    var maxSpeed = 0.0;
    var maxAcceleration = 0.0;
    var nonFinite = 0u;
    let entries = (params.particleCount + CHUNK - 1u) / CHUNK;
    for (var e = 0u; e < entries; e++) {
      let p = partials[e];
      maxSpeed = max(maxSpeed, p.maxSpeed);
      maxAcceleration = max(maxAcceleration, p.maxAcceleration);
      nonFinite += p.nonFinite;
    }
    state.nonFinite = max(state.nonFinite, nonFinite);
    if (nonFinite > 0u) { return; } // keep the last dt: NaN must not become the step
    var next = select(CFL_FACTOR, PBF_CFL_FACTOR, PBF) * params.h / (params.soundSpeed + maxSpeed);
    var limit = 0u;
    if (params.kinematicViscosity > 0.0) {
      let viscous = VISCOUS_FACTOR * params.h2 / params.kinematicViscosity;
      if (viscous < next) { next = viscous; limit = 1u; }
    }
    if (maxAcceleration > 0.0) {
      let force = select(select(FORCE_FACTOR, DFSPH_FORCE_FACTOR, DFSPH), PBF_FORCE_FACTOR, PBF) * sqrt(params.h / maxAcceleration);
      if (force < next) { next = force; limit = 2u; }
    }
    if (params.maxDt < next) { next = params.maxDt; limit = 3u; }
    if (next < MIN_DT) { next = MIN_DT; limit = 4u; }
    state.dt = next;
    state.limitedBy = limit;
  }
}
