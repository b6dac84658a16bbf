// The inspector: one particle's view of the last step, for a student to read off (src/sim/passes/
// inspect.ts). Run after the step, on what the step read — the sorted, packed state of its start —
// through the force pass's own formulas (force-terms.wgsl), so the values are the step's, not a
// second estimate. One thread per sorted slot; the one holding the inspected id writes:
// its slot, voxel, density, pressure, each term's acceleration, and its neighbours within h (the
// slots the density pass listed, and their ids).
//
// DFSPH: its pressure acceleration is not a pair sum of the state but what both solves did to the
// velocity over the step: (v_end − v_start)/dt − the non-pressure terms (v_start as the reorder
// copied it, before the divergence solve corrected it in the packed copy).

@group(0) @binding(4) var<storage, read> currentVelocities: array<vec4f>;  // after the step, sorted
@group(0) @binding(5) var<storage, read> sortedIds: array<u32>;
@group(0) @binding(9) var<storage, read_write> inspection: Inspection;
@group(0) @binding(10) var<storage, read_write> inspectedNeighbours: array<vec2u>;  // (slot, id)
@group(0) @binding(11) var<storage, read> startVelocities: array<vec4f>;  // the step's start, sorted

// PBF: the sorted velocities are the predicted ones, v* = v + dt (g + push).
override PBF: bool = false;

const NOT_FOUND: u32 = 0xffffffffu;

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount || sortedIds[i] != inspection.id) { return; }
  let terms = accelerationsOf(i);
  let dt = state.dt;
  var out: Inspection;
  out.id = inspection.id;
  out.slot = i;
  out.voxel = cellCoords(terms.x);
  out.searchRadius = SEARCH_RADIUS;
  out.gridOrigin = params.gridOrigin;
  out.cellSize = params.cellSize;
  out.position = terms.x;
  out.h = params.h;
  out.velocity = terms.v;
  out.density = terms.rho;
  out.pressure = terms.p;
  out.dt = dt;
  out.solver = select(select(1u, 0u, PRESSURE), 2u, PBF);
  var pressure = terms.pressure;
  if (!PRESSURE) {
    // PBF's step starts from the predicted velocity, which has the external terms in it already.
    let nonPressure = select(params.gravity + pairTermTotal(terms.pairTerms) + terms.push, vec3f(0.0), PBF);
    pressure = (currentVelocities[i].xyz - startVelocities[i].xyz) / dt - nonPressure;
  }
  // In ACCELERATION_TERMS' order (src/physics/pair-terms): pressure, the pair terms, gravity, the push.
  out.accelerations[0] = vec4f(pressure, 0.0);
  var pairTermAccelerations = pairTermList(terms.pairTerms);
  for (var k = 0u; k < PAIR_TERM_COUNT; k++) { out.accelerations[1u + k] = vec4f(pairTermAccelerations[k], 0.0); }
  out.accelerations[PAIR_TERM_COUNT + 1u] = vec4f(params.gravity, 0.0);
  out.accelerations[PAIR_TERM_COUNT + 2u] = vec4f(terms.push, 0.0);
  // The list holds the slots within h (itself left out); past its capacity it overflowed and the
  // loops walked the grid instead: the inspector then shows the count, not the set.
  let base = i * params.neighbourStride;
  let capacity = params.neighbourStride - 2u;
  out.listed = neighbourList[base];
  out.recorded = min(out.listed, capacity);
  for (var k = 0u; k < out.recorded; k++) {
    let j = neighbourList[base + 1u + k];
    inspectedNeighbours[k] = vec2u(j, sortedIds[j]);
  }
  inspection = out;
}
