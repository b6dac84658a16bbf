// One particle's values from the last step: written by the simulation's inspect pass
// (shaders/inspect.wgsl; the host writes `id` and reads the rest back) and drawn by the renderer's
// inspector overlay (shaders/inspector.wgsl). Compiled before both; the host's layout, INSPECTION
// in src/sim/uniforms.ts, is reflected from this declaration.
struct Inspection {
  id: u32,                      // written by the host: the particle to inspect
  slot: u32,                    // its index after the sort (NOT_FOUND until the pass finds it)
  listed: u32,                  // neighbours within h the density pass found (> capacity: the list overflowed)
  recorded: u32,                // of those, how many inspectedNeighbours holds
  voxel: vec3i,                 // the grid voxel it was sorted into
  searchRadius: i32,            // voxels searched on each side
  gridOrigin: vec3f,
  cellSize: f32,
  position: vec3f,              // at the step's start [m]
  h: f32,
  velocity: vec3f,              // at the step's start [m/s]
  density: f32,                 // [kg/m³]
  pressure: f32,                // the equation of state's p [Pa] (WCSPH)
  dt: f32,                      // the next step's dt [s]
  solver: u32,                  // 0 WCSPH, 1 DFSPH, 2 PBF
  // Each term's acceleration [m/s²] (xyz), in the order of ACCELERATION_TERMS (src/physics/
  // pair-terms): pressure, the pair terms, gravity, the push; room for 8.
  accelerations: array<vec4f, 8>,
}
