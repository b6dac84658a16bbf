// Fragment culling (the slides' "fragment culling using OBB"): the screen rectangle of the fluid's
// bounding box, found on the GPU every frame without a readback.
//   resetBounds:  one thread, empty box
//   reduceBounds: each thread takes CHUNK particles, then two atomics per axis (no barriers)
//   screenRect:   one thread projects the box's 8 corners (grown by the sphere radius and a margin
//                 for the smoothing) and writes the rectangle and the indirect dispatch size of the
//                 8×8 screen passes. A box that reaches behind the camera covers the whole screen.

override CHUNK: u32 = 64u;
override WORKGROUP_SIZE: u32 = 64u;
const TILE: u32 = 8u;

@group(0) @binding(1) var<storage, read> positions: array<vec4f>;
@group(0) @binding(2) var<storage, read_write> bounds: array<atomic<u32>, 6>;
@group(0) @binding(3) var<storage, read_write> rect: ScreenRect;
// tiles: the 8×8 dispatch over the rectangle on the G-buffer (0-2) and on the flow's grid (3-5).
@group(0) @binding(4) var<storage, read_write> tiles: array<u32, 6>;

// Floats as u32 whose unsigned order is the floats' order (flip all bits of negatives, the sign bit
// of positives), so atomicMin/atomicMax work on them.
fn orderedBits(f: f32) -> u32 {
  let b = bitcast<u32>(f);
  return select(b | 0x80000000u, ~b, (b & 0x80000000u) != 0u);
}

fn fromOrderedBits(u: u32) -> f32 {
  return bitcast<f32>(select(~u, u & 0x7fffffffu, (u & 0x80000000u) != 0u));
}

@compute @workgroup_size(1)
fn resetBounds() {
  for (var a = 0u; a < 3u; a++) {
    atomicStore(&bounds[a], 0xffffffffu);
    atomicStore(&bounds[a + 3u], 0u);
  }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn reduceBounds(@builtin(global_invocation_id) gid: vec3u) {
  let begin = gid.x * CHUNK;
  let count = arrayLength(&positions);
  if (begin >= count) { return; }
  var lo = vec3f(3.0e38);
  var hi = vec3f(-3.0e38);
  for (var i = begin; i < min(begin + CHUNK, count); i++) {
    let p = positions[i].xyz;
    lo = min(lo, p);
    hi = max(hi, p);
  }
  for (var a = 0u; a < 3u; a++) {
    atomicMin(&bounds[a], orderedBits(lo[a]));
    atomicMax(&bounds[a + 3u], orderedBits(hi[a]));
  }
}

@compute @workgroup_size(1)
fn screenRect() {
  let full = vec4f(0.0, 0.0, render.gbufferSize);
  let grow = vec3f(render.particleRadius * 2.0);
  let lo = vec3f(fromOrderedBits(atomicLoad(&bounds[0])), fromOrderedBits(atomicLoad(&bounds[1])), fromOrderedBits(atomicLoad(&bounds[2]))) - grow;
  let hi = vec3f(fromOrderedBits(atomicLoad(&bounds[3])), fromOrderedBits(atomicLoad(&bounds[4])), fromOrderedBits(atomicLoad(&bounds[5]))) + grow;
  var minPixel = vec2f(3.0e38);
  var maxPixel = vec2f(-3.0e38);
  var depths = vec2f(3.0e38, 0.0);
  var behind = false;
  for (var c = 0u; c < 8u; c++) {
    let corner = select(lo, hi, vec3<bool>((c & 1u) != 0u, (c & 2u) != 0u, (c & 4u) != 0u));
    let clip = render.viewProjection * vec4f(corner, 1.0);
    if (clip.w <= 1e-6) { behind = true; }
    let ndc = clip.xy / clip.w;
    let pixel = vec2f(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5) * render.gbufferSize;
    minPixel = min(minPixel, pixel);
    maxPixel = max(maxPixel, pixel);
    let viewDepth = -(render.view * vec4f(corner, 1.0)).z;
    depths = vec2f(min(depths.x, viewDepth), max(depths.y, viewDepth));
  }
  rect.depthRange = vec2f(max(depths.x, 0.0), depths.y);
  var area = full;
  if (render.cullToFluid != 0u && !behind) {
    // A margin of 2 pixels keeps a ring of background inside the rectangle, so the curvature flow
    // never reads pixels the rectangle did not write this frame.
    let margin = vec2f(2.0);
    area = vec4f(clamp(minPixel - margin, vec2f(0.0), render.gbufferSize), clamp(maxPixel + margin, vec2f(0.0), render.gbufferSize));
  }
  let origin = vec2u(floor(area.xy));
  let end = vec2u(ceil(area.zw));
  let size = select(vec2u(0u), end - origin, end > origin);
  rect.origin = origin;
  rect.size = size;
  tiles[0] = (size.x + TILE - 1u) / TILE;
  tiles[1] = (size.y + TILE - 1u) / TILE;
  tiles[2] = 1u;
  // On a coarser flow grid, the rectangle scaled and grown by one flow pixel: that ring's G-buffer
  // footprint lies outside the fluid's rectangle, so it is background there as well.
  var flowOrigin = origin;
  var flowSize = size;
  if (any(render.flowSize < render.gbufferSize)) {
    let f = render.flowSize / render.gbufferSize;
    let lo = max(floor(vec2f(origin) * f) - 1.0, vec2f(0.0));
    let hi = min(ceil(vec2f(origin + size) * f) + 1.0, render.flowSize);
    flowOrigin = vec2u(lo);
    flowSize = select(vec2u(0u), vec2u(hi - lo), hi > lo);
  }
  rect.flowOrigin = flowOrigin;
  rect.flowSize = flowSize;
  tiles[3] = (flowSize.x + TILE - 1u) / TILE;
  tiles[4] = (flowSize.y + TILE - 1u) / TILE;
  tiles[5] = 1u;
}
