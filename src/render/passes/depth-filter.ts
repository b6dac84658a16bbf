import { cachedBindGroupLayout } from '../../gpu/pipeline-cache.ts';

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

/** A bind group of depthFilterLayout: `from` → `to` (and the raw depth where the layout has it). */
export function depthFilterGroup(
  device: GPUDevice,
  layout: GPUBindGroupLayout,
  label: string,
  resources: { uniforms: GPUBuffer; rect: GPUBuffer; from: GPUTexture; to: GPUTexture; rawDepth?: GPUTexture },
): GPUBindGroup {
  return device.createBindGroup({
    label: `${label} ${resources.from.label} → ${resources.to.label}`,
    layout,
    entries: [
      { binding: 0, resource: { buffer: resources.uniforms } },
      { binding: 1, resource: resources.from.createView() },
      { binding: 2, resource: resources.to.createView() },
      { binding: 3, resource: { buffer: resources.rect } },
      ...(resources.rawDepth ? [{ binding: 4, resource: resources.rawDepth.createView() }] : []),
    ],
  });
}
