// The inspector's overlay, drawn over the finished image (src/render/passes/inspector.ts), from
// the inspection the simulation's inspect pass wrote (shaders/inspect.wgsl) — no readback:
//   vsMarker   discs on the listed neighbours (amber), instances 0 … recorded − 1, and on the
//              inspected particle (red), the last instance (one more than the list holds); the
//              rest degenerate;
//   vsLines    a line list: three great circles of the support sphere (radius h), the particle's
//              voxel and the block of voxels searched, and one arrow per acceleration term.
// Drawn without depth, lines over markers: the particles inside the water are what it shows.

@group(1) @binding(0) var<storage, read> inspection: Inspection;
@group(1) @binding(1) var<storage, read> inspectedNeighbours: array<vec2u>;  // (slot, id)
@group(1) @binding(2) var<storage, read> positions: array<vec4f>;            // current, sorted

const NOT_FOUND: u32 = 0xffffffffu;
const HIDDEN = vec4f(2.0, 2.0, 2.0, 1.0);  // outside the clip volume

struct MarkerOut {
  @builtin(position) clip: vec4f,
  @location(0) corner: vec2f,
  @location(1) @interpolate(flat) color: vec3f,
}

@vertex
fn vsMarker(@builtin(vertex_index) vertex: u32, @builtin(instance_index) instance: u32) -> MarkerOut {
  var out: MarkerOut;
  let corner = vec2f(f32(vertex & 1u), f32(vertex >> 1u)) * 2.0 - 1.0;
  out.corner = corner;
  out.clip = HIDDEN;
  if (inspection.slot == NOT_FOUND) { return out; }
  // The particle is the last instance, drawn over its neighbours.
  let particle = instance == arrayLength(&inspectedNeighbours);
  if (!particle && instance >= inspection.recorded) { return out; }
  var slot = inspection.slot;
  var radius = 0.8 * render.particleRadius;
  out.color = vec3f(1.0, 0.2, 0.15);
  if (!particle) {
    slot = inspectedNeighbours[instance].x;
    radius = 0.45 * render.particleRadius;
    out.color = vec3f(1.0, 0.72, 0.1);
  }
  let center = (render.view * vec4f(positions[slot].xyz, 1.0)).xyz;
  out.clip = render.projection * vec4f(center + vec3f(corner * radius, 0.0), 1.0);
  return out;
}

@fragment
fn fsMarker(in: MarkerOut) -> @location(0) vec4f {
  let r2 = dot(in.corner, in.corner);
  if (r2 > 1.0) { discard; }
  // A filled disc with a dark rim, so it reads on light and dark water alike.
  let rim = smoothstep(0.55, 0.75, r2);
  return vec4f(mix(in.color, vec3f(0.05), rim), 0.9);
}

// The line list's layout: segments [0, CIRCLES) the circles, then two boxes of 12 edges, then
// ARROWS arrows of 3 segments (shaft and two barbs). The host sets both counts (INSPECTOR_LINES).
override CIRCLE_SEGMENTS: u32;
override ARROWS: u32;
override GRAVITY_ARROW: u32;  // which of the arrows is gravity's
const PI: f32 = 3.14159265;

struct LineOut {
  @builtin(position) clip: vec4f,
  @location(0) @interpolate(flat) color: vec4f,
}

// boxEdge: render-common.wgsl.

// Arrow a's acceleration, in the order of INSPECTOR_TERMS (src/render/inspector-terms.ts).
fn arrowTerm(a: u32) -> vec3f {
  return inspection.accelerations[a].xyz;
}

// arrowColor(a): prepended from INSPECTOR_TERMS (src/render/inspector-terms.ts), the panel's colours.

// One h of arrow per |g| (per 9.81 m/s² without gravity), at most ARROW_CAP h long:
// the panel gives the values, the arrows their directions and rough sizes.
fn arrowScale() -> f32 {
  let g = length(inspection.accelerations[GRAVITY_ARROW].xyz);
  return inspection.h / select(9.81, g, g > 0.0);
}

const ARROW_CAP: f32 = 4.0;

@vertex
fn vsLines(@builtin(vertex_index) vertex: u32) -> LineOut {
  var out: LineOut;
  out.clip = HIDDEN;
  if (inspection.slot == NOT_FOUND) { return out; }
  let segment = vertex / 2u;
  let end = vertex % 2u;
  let x = positions[inspection.slot].xyz;
  let h = inspection.h;
  let CIRCLES = 3u * CIRCLE_SEGMENTS;
  let BOXES = CIRCLES + 24u;
  var world = x;
  if (segment < CIRCLES) {
    // Great circle c in the plane normal to axis c.
    let c = segment / CIRCLE_SEGMENTS;
    let t = 2.0 * PI * f32(segment % CIRCLE_SEGMENTS + end) / f32(CIRCLE_SEGMENTS);
    let u = vec2f(cos(t), sin(t)) * h;
    var offset = vec3f(0.0, u.x, u.y);
    if (c == 1u) { offset = vec3f(u.x, 0.0, u.y); }
    if (c == 2u) { offset = vec3f(u.x, u.y, 0.0); }
    world = x + offset;
    out.color = vec4f(1.0, 1.0, 1.0, 0.85);
  } else if (segment < BOXES) {
    let e = segment - CIRCLES;
    let voxelLo = inspection.gridOrigin + vec3f(inspection.voxel) * inspection.cellSize;
    if (e < 12u) {
      world = boxEdge(voxelLo, voxelLo + vec3f(inspection.cellSize), e, end);
      out.color = vec4f(1.0, 0.8, 0.2, 0.95);
    } else {
      let r = f32(inspection.searchRadius) * inspection.cellSize;
      world = boxEdge(voxelLo - vec3f(r), voxelLo + vec3f(inspection.cellSize + r), e - 12u, end);
      out.color = vec4f(1.0, 0.8, 0.2, 0.4);
    }
  } else {
    let k = segment - BOXES;
    let a = k / 3u;
    if (a >= ARROWS) { return out; }
    let term = arrowTerm(a);
    let size = length(term);
    if (size == 0.0) { return out; }
    let arrowLength = min(size * arrowScale(), ARROW_CAP * h);
    // In view space, so that the barbs lie in the screen's plane.
    let base = (render.view * vec4f(x, 1.0)).xyz;
    let dir = normalize((render.view * vec4f(term, 0.0)).xyz);
    let tip = base + dir * arrowLength;
    var side = cross(dir, vec3f(0.0, 0.0, 1.0));
    side = select(vec3f(1.0, 0.0, 0.0), normalize(side), dot(side, side) > 1e-6);
    let barb = 0.25 * arrowLength;
    var p = select(base, tip, end == 1u);
    if (k % 3u == 1u) { p = select(tip, tip - dir * barb + side * 0.5 * barb, end == 1u); }
    if (k % 3u == 2u) { p = select(tip, tip - dir * barb - side * 0.5 * barb, end == 1u); }
    out.clip = render.projection * vec4f(p, 1.0);
    out.color = vec4f(arrowColor(a), 1.0);
    return out;
  }
  out.clip = render.viewProjection * vec4f(world, 1.0);
  return out;
}

@fragment
fn fsLines(in: LineOut) -> @location(0) vec4f {
  return in.color;
}
