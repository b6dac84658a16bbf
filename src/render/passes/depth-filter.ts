import { cachedBindGroupLayout } from '../../gpu/pipeline-cache.ts';
import { bindGroupByName } from '../../gpu/wgsl-bindings.ts';
import { renderShaderSource } from '../shaders.ts';

/**
 * The bindings every compute pass over a depth texture shares (curvature flow, its resampling,
 * the narrow-range filter): 0 render params, 1 depth in, 2 depth out (r32float storage), 3 the
 * fluid's screen rectangle, and optionally 4 the raw depth.
 */
export function depthFilterLayout(device: GPUDevice, label: string, withRawDepth = false): GPUBindGroupLayout {
  const C = GPUShaderStage.COMPUTE;
  return cachedBindGroupLayout(device, {
    label,
    entries: [
      { binding: 0, visibility: C, buffer: { type: 'uniform' } },
      { binding: 1, visibility: C, texture: { sampleType: 'unfilterable-float' } },
      { binding: 2, visibility: C, storageTexture: { access: 'write-only', format: 'r32float' } },
      { binding: 3, visibility: C, buffer: { type: 'read-only-storage' } },
      ...(withRawDepth ? [{ binding: 4, visibility: C, texture: { sampleType: 'unfilterable-float' as const } }] : []),
    ],
  });
}

/** A bind group of depthFilterLayout for the pass `shader`: `from` → `to` (and the raw depth where it reads it). */
export function depthFilterGroup(
  device: GPUDevice,
  layout: GPUBindGroupLayout,
  shader: 'curvature-flow' | 'flow-resample' | 'narrow-range',
  resources: { uniforms: GPUBuffer; rect: GPUBuffer; from: GPUTexture; to: GPUTexture; rawDepth?: GPUTexture },
): GPUBindGroup {
  const { uniforms, rect, from, to, rawDepth } = resources;
  return bindGroupByName(device, { label: `${shader} ${from.label} → ${to.label}`, layout, code: renderShaderSource(shader) }, {
    render: uniforms,
    depthIn: from,
    depthOut: to,
    rect,
    ...(rawDepth ? { rawDepth } : {}),
  });
}
