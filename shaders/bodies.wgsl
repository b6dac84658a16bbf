// Rigid bodies in the water (src/physics/bodies.ts; Akinci et al. 2012): the body table and each
// body's boundary particles, after body-shapes.wgsl (the table's layout, rotations, the shapes'
// distance). Included (with its bind group 2) only in the variants compiled with BODIES, with body-loop.wgsl (the boundary neighbours of the
// fluid's loops) and body-contact.wgsl (the fluid's last-resort contact); the others include their
// stubs, body-loop-off.wgsl and body-contact-off.wgsl.

@group(2) @binding(0) var<uniform> bodyTable: BodyTable;
// Each boundary particle (body-frame xyz, volume V_b) in voxel order, body after body; then each
// body's voxel starts (texels of its particles, as exact floats), four to a texel.
@group(2) @binding(1) var boundaryParticles: texture_2d<f32>;

const BOUNDARY_ROW: u32 = 1024u;  // texels per row of boundaryParticles (BOUNDARY_TEXTURE_WIDTH)

fn boundaryTexel(t: u32) -> vec4f {
  return textureLoad(boundaryParticles, vec2u(t % BOUNDARY_ROW, t / BOUNDARY_ROW), 0);
}

fn boundaryCellStart(word: u32) -> u32 {
  return u32(boundaryTexel(bodyTable.header.y + word / 4u)[word % 4u]);
}

