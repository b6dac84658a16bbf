import { structLayout } from '../gpu/struct-layout.ts';

/** Host layout of `struct RenderParams` in shaders/render-common.wgsl. */
export const RENDER_PARAMS = structLayout('RenderParams', [
  ['view', 'mat4x4f'],
  ['projection', 'mat4x4f'],
  ['inverseProjection', 'mat4x4f'],
  ['viewProjection', 'mat4x4f'],
  ['lightDirection', 'vec3f'],
  ['particleRadius', 'f32'],
  ['thicknessScale', 'f32'],
  ['absorption', 'f32'],
  ['neighbourStride', 'f32'],
  ['stiffness', 'f32'],
  ['backgroundTop', 'vec3f'],
  ['depthThreshold', 'f32'],
  ['backgroundBottom', 'vec3f'],
  ['flowStep', 'f32'],
  ['particleColor', 'vec3f'],
  ['colorRange', 'f32'],
  ['gbufferSize', 'vec2f'],
  ['outputSize', 'vec2f'],
  ['restDensity', 'f32'],
  ['cullToFluid', 'u32'],
  ['flowSize', 'vec2f'],
  ['domainMin', 'vec3f'],
  ['voxelSize', 'f32'],
  ['domainMax', 'vec3f'],
  ['particleCount', 'f32'],
  ['inverseView', 'mat4x4f'],
  ['lightViewProjection', 'mat4x4f'],
  ['worldLight', 'vec3f'],
  ['restPressure', 'f32'],
]);

/** Host layout of `struct GridView` in shaders/grid.wgsl (the occupied-voxel overlay). */
export const GRID_VIEW = structLayout('GridView', [
  ['origin', 'vec3f'],
  ['cellSize', 'f32'],
  ['dims', 'vec3u'],
  ['fullCount', 'f32'],
]);

/** Host layout of `struct DensitySlice` in shaders/density-slice.wgsl. */
export const DENSITY_SLICE = structLayout('DensitySlice', [
  ['origin', 'vec3f'],
  ['cellSize', 'f32'],
  ['dims', 'vec3u'],
  ['h', 'f32'],
  ['lo', 'vec2f'],
  ['hi', 'vec2f'],
  ['z', 'f32'],
  ['kernelScale', 'f32'],
  ['cubic', 'u32'],
  ['reach', 'i32'],
  ['range', 'f32'],
]);

/** The values RENDER_PARAMS packs, one per field. */
export type RenderParamValues = Parameters<typeof RENDER_PARAMS.pack>[0];

/** Every uniform struct of the renderer with the shader file that declares it (checked by tests). */
export const RENDER_UNIFORM_STRUCTS = [
  { layout: RENDER_PARAMS, shader: 'render-common.wgsl' },
  { layout: GRID_VIEW, shader: 'grid.wgsl' },
  { layout: DENSITY_SLICE, shader: 'density-slice.wgsl' },
] as const;
