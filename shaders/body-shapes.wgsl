// Rigid bodies' shared declarations (src/physics/bodies.ts): the body table's layout, rotations and
// the shapes' signed distance. Compiled before bodies.wgsl in the simulation's passes with bodies,
// and before the bodies' render pass (shaders/bodies-render.wgsl), which reads the same table.

// Host layout: BODY in src/sim/uniforms.ts, reflected from this declaration.
struct Body {
  position: vec3f,          // centre of mass, world [m]
  shape: u32,               // 0 box, 1 ball, 2 cylinder (SHAPE_IDS)
  orientation: vec4f,       // unit quaternion (x, y, z, w), body frame → world
  velocity: vec3f,          // [m/s]
  inverseMass: f32,         // [1/kg]; 0: fixed in place
  angularVelocity: vec3f,   // world [rad/s]
  firstParticle: u32,       // texel of its first boundary particle
  angularMomentum: vec3f,   // world [kg m²/s]
  particleCount: u32,
  size: vec3f,              // box: half extents; ball: (r, r, r); cylinder: (r, half height, r) [m]
  firstCell: u32,           // word of its first voxel start (after the particles, four to a texel)
  inverseInertia: vec3f,    // principal, body frame [1/(kg m²)]
  cellSize: f32,            // its voxels (of h), body frame [m]
  gridOrigin: vec3f,
  contacts: u32,            // contact points that touched a wall or a body in the last step
  gridDims: vec3u,
  mass: f32,                // [kg]; 0 when fixed
  force: vec3f,             // the fluid's force on it in the last step [N]
  volume: f32,              // [m³]
  torque: vec3f,            // … and torque about its centre [N m]
}

struct BodyTable {
  header: vec4u,            // x: bodies, y: texel of the voxel starts
  bodies: array<Body, 8>,   // MAX_BODIES
}

// The fixed-point units of StepState.bodyImpulses (body-contact.wgsl adds, body-integrate.wgsl
// takes): a particle's momentum change m Δv in units of m × IMPULSE_QUANTUM [m/s], its moment about
// the body's centre in units of m × ANGULAR_QUANTUM [m²/s]; 10 m/s at 0.1 m is 1e6 units of each.
const IMPULSE_QUANTUM: f32 = 1e-5;
const ANGULAR_QUANTUM: f32 = 1e-8;

// q v q⁻¹ for a unit quaternion q.
fn rotateByQuat(q: vec4f, v: vec3f) -> vec3f {
  let t = 2.0 * cross(q.xyz, v);
  return v + q.w * t + cross(q.xyz, t);
}

fn toBodyFrame(body: Body, x: vec3f) -> vec3f {
  return rotateByQuat(vec4f(-body.orientation.xyz, body.orientation.w), x - body.position);
}

// Signed distance from the body's surface to a body-frame point (negative inside).
fn shapeDistance(body: Body, p: vec3f) -> f32 {
  if (body.shape == 1u) { return length(p) - body.size.x; }
  if (body.shape == 2u) {
    let e = vec2f(length(p.xz) - body.size.x, abs(p.y) - body.size.y);
    return length(max(e, vec2f(0.0))) + min(max(e.x, e.y), 0.0);
  }
  let q = abs(p) - body.size;
  return length(max(q, vec3f(0.0))) + min(max(q.x, max(q.y, q.z)), 0.0);
}

// The outward normal there (body frame): the distance's gradient, exact for each shape (a box
// inside: the face nearest; outside: towards the nearest point; a point on a ridge takes one side).
fn shapeNormal(body: Body, p: vec3f) -> vec3f {
  let sides = select(vec3f(-1.0), vec3f(1.0), p >= vec3f(0.0));
  if (body.shape == 1u) {
    let l = length(p);
    return select(vec3f(0.0, 1.0, 0.0), p / l, l > 0.0);
  }
  if (body.shape == 2u) {
    let radial = length(p.xz);
    let out = select(vec2f(1.0, 0.0), p.xz / radial, radial > 0.0);
    let e = vec2f(radial - body.size.x, abs(p.y) - body.size.y);
    if (e.x > 0.0 && e.y > 0.0) { return normalize(vec3f(e.x * out.x, e.y * sides.y, e.x * out.y)); }
    if (e.x > e.y) { return vec3f(out.x, 0.0, out.y); }
    return vec3f(0.0, sides.y, 0.0);
  }
  let q = abs(p) - body.size;
  if (any(q > vec3f(0.0))) { return normalize(max(q, vec3f(0.0)) * sides); }
  if (q.x >= q.y && q.x >= q.z) { return vec3f(sides.x, 0.0, 0.0); }
  if (q.y >= q.z) { return vec3f(0.0, sides.y, 0.0); }
  return vec3f(0.0, 0.0, sides.z);
}

