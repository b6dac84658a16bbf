// End of a step: advance the GPU-side clock that moves the piston (kept modulo its period, so a
// float32 phase stays exact however long the simulation runs).

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read_write> state: StepState;

@compute @workgroup_size(1)
fn main() {
  let period = 6.283185307 / params.pistonOmega;
  var t = state.pistonTime + params.dt;
  if (t >= period) { t -= period; }
  state.pistonTime = t;
}
